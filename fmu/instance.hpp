// One co-simulation instance, the core both FMI layers (fmu/fmi2/, fmu/fmi3/) serve: the state
// machine, the variables' values, logging, FMU states. It sees no FMI type, and the physics is
// in CoSimulation.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fmu/variable_table.hpp"

namespace vh::fmu {

// The states of the co-simulation state machine, as bits for masks. FMI 2.0's (section 4.2.4);
// FMI 3.0's co-simulation without event mode has the same ones (Step Mode is kStepComplete).
enum Phase : unsigned {
  kInstantiated = 1u << 0,
  kInitialization = 1u << 1,
  kStepComplete = 1u << 2,
  kStepFailed = 1u << 3,
  kTerminated = 1u << 4,
  kError = 1u << 5,
};

enum class LogCategory { kError, kWarning, kEvents, kAll };

// Version-neutral statuses: FMI 2.0 and 3.0 give OK..Fatal the same numbers, and each glue file
// maps them (static_asserts there).
enum class Status { kOK = 0, kWarning = 1, kDiscard = 2, kError = 3, kFatal = 4 };

// fmi2ValueReference and fmi3ValueReference are both 32-bit unsigned.
using ValueReference = std::uint32_t;

// The calls the core names in its messages; each glue file says what they are called in its
// version (fmi2GetReal, fmi3GetFloat64, ...).
enum class Call {
  kSetDebugLogging,
  kSetupExperiment,
  kEnterInitializationMode,
  kExitInitializationMode,
  kTerminate,
  kReset,
  kGetReal,
  kGetInteger,
  kGetBoolean,
  kGetString,
  kSetReal,
  kSetInteger,
  kSetBoolean,
  kSetString,
  kGetFMUstate,
  kSetFMUstate,
  kFreeFMUstate,
  kSerializedFMUstateSize,
  kSerializeFMUstate,
  kDeSerializeFMUstate,
  kDoStep,
  kCount
};

// What differs between the FMI versions for the core: the names of the calls, and whether an
// array variable (q, v, tau, contact.fn) is one value reference holding all its elements
// (FMI 3.0) or each element is a scalar of its own (FMI 2.0).
struct Dialect {
  const char* const* call_names;  // kCount names, indexed by Call
  const char* const* type_names;  // the names of VariableType's Real, Integer, Boolean, String
  bool arrays;
};

// The master's logger: status, category, message (already formatted; no '%' directives).
using Logger = std::function<void(Status, const char* category, const char* message)>;

class Instance {
 public:
  // Builds the simulation with the default settings (the URDF in resources). Throws what
  // CoSimulation throws; the glue's instantiate logs it and returns NULL.
  Instance(std::string name, std::string resource_directory, Logger logger, bool logging_on,
           const Dialect& dialect);

  Status setDebugLogging(bool logging_on, size_t count, const char* const categories[]);
  Status setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                         bool stop_time_defined, double stop_time);
  Status enterInitializationMode();
  Status exitInitializationMode();
  Status terminate();
  Status reset();

  // n_values counts the values (FMI 3.0's nValues: an array reference holds all its elements);
  // with scalars only (FMI 2.0) it is n.
  Status getReal(const ValueReference vr[], size_t n, double value[], size_t n_values);
  Status getInteger(const ValueReference vr[], size_t n, int value[], size_t n_values);
  // Boolean is int in FMI 2.0 and bool in FMI 3.0.
  template <class B>
  Status getBoolean(const ValueReference vr[], size_t n, B value[], size_t n_values);
  Status getString(const ValueReference vr[], size_t n, const char* value[], size_t n_values);
  Status setReal(const ValueReference vr[], size_t n, const double value[], size_t n_values);
  Status setInteger(const ValueReference vr[], size_t n, const int value[], size_t n_values);
  template <class B>
  Status setBoolean(const ValueReference vr[], size_t n, const B value[], size_t n_values);
  Status setString(const ValueReference vr[], size_t n, const char* const value[], size_t n_values);

  Status getState(void** state);
  Status setState(void* state);
  Status freeState(void** state);
  Status serializedStateSize(void* state, size_t* size);
  Status serializeState(void* state, std::uint8_t bytes[], size_t size);
  Status deserializeState(const std::uint8_t bytes[], size_t size, void** state);

  Status doStep(double communication_point, double step_size);
  // What a step left, for the status queries (FMI 2.0) and fmi3DoStep's out arguments.
  unsigned phase() const { return phase_; }
  double lastSuccessfulTime() const { return last_successful_time_; }
  bool terminated() const { return terminated_; }  // the FMU cannot continue
  // Every function this FMU does not provide.
  Status unsupported(const char* function, const char* why);

  // Logs through the master's callback if the category is on (errors and warnings are on unless
  // switched off by SetDebugLogging). The message is formatted here, whole.
  void log(Status status, LogCategory category, const std::string& message) const;
  // Logs and returns Status::kError (the instance stays in its state: the call changed nothing).
  Status refuse(const std::string& message) const;
  // Checks the call is allowed in the current state; logs "illegal call" if not.
  bool allowed(const char* function, unsigned phases) const;
  const char* name(Call call) const { return dialect_.call_names[static_cast<int>(call)]; }

 private:
  // The simulation for the current parameter values: rebuilt if a fixed one changed since it
  // was built, then given the tunable parameters and inputs. Throws ModelError & co.
  void ensureSimulation();
  // The settings the current parameter values ask for.
  CoSimulationSettings wantedSettings() const;
  // Outputs and calculated parameters need a simulation at the current time.
  bool readable(const Variable& v, const char* function);
  // The variable's name in this dialect ("q" for q[1] with arrays).
  std::string label(const Variable& v) const;
  // The variable at vr (a valid one): with arrays, vr may be time's.
  const Variable& variableAt(ValueReference vr) const;
  // How many values the reference carries: 1, or with arrays the array's length (0 inside it).
  size_t width(ValueReference vr) const;
  // With arrays: every reference names a variable of that type and n_values is their count.
  bool countMatches(const char* function, const ValueReference vr[], size_t n, VariableType type,
                    size_t n_values) const;
  double numberNow(const Variable& v);
  template <class T>
  Status getNumbers(Call call, VariableType type, const ValueReference vr[], size_t n, T value[],
                    size_t n_values);
  // `value`: the text of a value being set, for the message (empty when getting).
  const Variable* lookup(ValueReference vr, VariableType type, const char* function,
                         const std::string& value = "") const;
  // `value` is the text of the value the master tried to set, for the message.
  Status checkSettable(const Variable& v, const char* function, const std::string& value) const;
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
  Logger logger_;
  Dialect dialect_;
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
  bool terminated_ = false;          // the FMU cannot continue (fmi2Terminated, fmi3DoStep's
                                     // terminateSimulation), after a failed step
  std::vector<std::string> string_buffers_;  // what GetString last returned
};

}  // namespace vh::fmu
