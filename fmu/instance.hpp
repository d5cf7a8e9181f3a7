// One FMI 2.0 co-simulation instance: the state machine, the variables' values, logging, FMU
// states. Glue only: the physics is in CoSimulation, which never sees an FMI type.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "fmu/fmi2/fmi2_abi.h"
#include "fmu/variable_table.hpp"

namespace vh::fmu {

// The states of FMI 2.0's co-simulation state machine (section 4.2.4), as bits for masks.
enum Phase : unsigned {
  kInstantiated = 1u << 0,
  kInitialization = 1u << 1,
  kStepComplete = 1u << 2,
  kStepFailed = 1u << 3,
  kTerminated = 1u << 4,
  kError = 1u << 5,
};

enum class LogCategory { kError, kWarning, kEvents, kAll };

class Instance {
 public:
  // Builds the simulation with the default settings (the URDF in resources). Throws what
  // CoSimulation throws; fmi2Instantiate logs it and returns NULL.
  Instance(std::string name, std::string resource_directory, const fmi2CallbackFunctions& callbacks,
           bool logging_on);

  fmi2Status setDebugLogging(bool logging_on, size_t count, const fmi2String categories[]);
  fmi2Status setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                             bool stop_time_defined, double stop_time);
  fmi2Status enterInitializationMode();
  fmi2Status exitInitializationMode();
  fmi2Status terminate();
  fmi2Status reset();

  fmi2Status getReal(const fmi2ValueReference vr[], size_t n, fmi2Real value[]);
  fmi2Status getInteger(const fmi2ValueReference vr[], size_t n, fmi2Integer value[]);
  fmi2Status getBoolean(const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]);
  fmi2Status getString(const fmi2ValueReference vr[], size_t n, fmi2String value[]);
  fmi2Status setReal(const fmi2ValueReference vr[], size_t n, const fmi2Real value[]);
  fmi2Status setInteger(const fmi2ValueReference vr[], size_t n, const fmi2Integer value[]);
  fmi2Status setBoolean(const fmi2ValueReference vr[], size_t n, const fmi2Boolean value[]);
  fmi2Status setString(const fmi2ValueReference vr[], size_t n, const fmi2String value[]);

  fmi2Status getState(fmi2FMUstate* state);
  fmi2Status setState(fmi2FMUstate state);
  fmi2Status freeState(fmi2FMUstate* state);
  fmi2Status serializedStateSize(fmi2FMUstate state, size_t* size);
  fmi2Status serializeState(fmi2FMUstate state, fmi2Byte bytes[], size_t size);
  fmi2Status deserializeState(const fmi2Byte bytes[], size_t size, fmi2FMUstate* state);

  fmi2Status doStep(double communication_point, double step_size);
  fmi2Status getStatus(int kind, fmi2Status* value);
  fmi2Status getRealStatus(int kind, fmi2Real* value);
  fmi2Status getBooleanStatus(int kind, fmi2Boolean* value);
  fmi2Status getIntegerStatus(int kind, fmi2Integer* value);
  fmi2Status getStringStatus(int kind, fmi2String* value);
  // Every function this FMU does not provide.
  fmi2Status unsupported(const char* function, const char* why);
  // A status query of a kind this FMU does not provide: fmi2Discard, logged as a warning.
  fmi2Status notProvided(const char* function, int kind, const char* provided);

  // Logs through the master's callback if the category is on (errors and warnings are on unless
  // switched off by fmi2SetDebugLogging). The message is formatted here: the callback gets no
  // variable arguments (fmpy cannot expand them), and '%' is doubled for C loggers.
  void log(fmi2Status status, LogCategory category, const std::string& message) const;
  // Logs and returns fmi2Error (the instance stays in its state: the call changed nothing).
  fmi2Status refuse(const std::string& message) const;
  // Checks the call is allowed in the current state; logs "illegal call" if not.
  bool allowed(const char* function, unsigned phases) const;

 private:
  // The simulation for the current parameter values: rebuilt if a fixed one changed since it
  // was built, then given the tunable parameters and inputs. Throws ModelError & co.
  void ensureSimulation();
  // The settings the current parameter values ask for.
  CoSimulationSettings wantedSettings() const;
  // Outputs and calculated parameters need a simulation at the current time.
  bool readable(const Variable& v, const char* function);
  // `value`: the text of a value being set, for the message (empty when getting).
  const Variable* lookup(fmi2ValueReference vr, VariableType type, const char* function,
                         const std::string& value = "") const;
  // `value` is the text of the value the master tried to set, for the message.
  fmi2Status checkSettable(const Variable& v, const char* function, const std::string& value) const;
  void applyToSimulation(const Variable& v);
  // From the start (t = 0) with the current values: reset and restored states before stepping.
  void startSimulationOver();
  template <class Archive>
  void visitState(Archive& archive, long long& phase, bool& running);
  std::vector<std::uint8_t> saveState();
  void restoreState(const std::uint8_t* bytes, size_t size);
  double time() const;

  std::string name_;
  std::string resource_directory_;
  fmi2CallbackFunctions callbacks_;
  bool category_on_[4] = {true, true, false, false};
  unsigned phase_ = kInstantiated;
  FmuValues values_;
  FmuValues defaults_;
  std::vector<bool> assigned_;  // per variable: set by the master since instantiation / reset
  std::unique_ptr<CoSimulation> simulation_;
  double start_time_ = 0.0;
  bool stop_time_defined_ = false;
  double stop_time_ = 0.0;
  double last_successful_time_ = 0.0;
  double communication_time_ = 0.0;  // the FMU's time: startTime, then each step's end
  bool terminated_ = false;  // the FMU cannot continue (fmi2Terminated), after a failed step
  std::vector<std::string> string_buffers_;  // what fmi2GetString last returned
};

}  // namespace vh::fmu
