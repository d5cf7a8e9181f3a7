// The body's co-simulation instance on the shared FMI core (fmu/core/component.hpp, which has the
// state machine, logging and FMU states): the variables' values, initialization and steps. It
// sees no FMI type, and the physics is in CoSimulation.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fmu/core/component.hpp"
#include "fmu/variable_table.hpp"

namespace vh::fmu {

class Instance final : public Component {
 public:
  // Builds the simulation with the default settings (the URDF in resources). Throws what
  // CoSimulation throws; the glue's instantiate logs it and returns NULL.
  Instance(std::string name, std::string resource_directory, Logger logger, bool logging_on,
           const Dialect& dialect);

  Status setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                         bool stop_time_defined, double stop_time) override;
  Status exitInitializationMode() override;
  Status reset() override;

  Status getReal(const ValueReference vr[], size_t n, double value[], size_t n_values) override;
  Status getInteger(const ValueReference vr[], size_t n, int value[], size_t n_values) override;
  Status getBoolean(const ValueReference vr[], size_t n, int value[], size_t n_values) override {
    return getBooleans(vr, n, value, n_values);
  }
  Status getBoolean(const ValueReference vr[], size_t n, bool value[], size_t n_values) override {
    return getBooleans(vr, n, value, n_values);
  }
  Status getString(const ValueReference vr[], size_t n, const char* value[],
                   size_t n_values) override;
  Status setReal(const ValueReference vr[], size_t n, const double value[],
                 size_t n_values) override;
  Status setInteger(const ValueReference vr[], size_t n, const int value[],
                    size_t n_values) override;
  Status setBoolean(const ValueReference vr[], size_t n, const int value[],
                    size_t n_values) override {
    return setBooleans(vr, n, value, n_values);
  }
  Status setBoolean(const ValueReference vr[], size_t n, const bool value[],
                    size_t n_values) override {
    return setBooleans(vr, n, value, n_values);
  }
  Status setString(const ValueReference vr[], size_t n, const char* const value[],
                   size_t n_values) override;

  Status doStep(double communication_point, double step_size) override;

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
  std::vector<std::uint8_t> saveState() override;
  void restoreState(const std::uint8_t* bytes, size_t size) override;
  std::string stateToken() const override { return interfaceGuid(); }
  // Boolean is int in FMI 2.0 and bool in FMI 3.0.
  template <class B>
  Status getBooleans(const ValueReference vr[], size_t n, B value[], size_t n_values);
  template <class B>
  Status setBooleans(const ValueReference vr[], size_t n, const B value[], size_t n_values);

  std::string resource_directory_;
  FmuValues values_;
  FmuValues defaults_;
  std::vector<bool> assigned_;  // per variable: set by the master since instantiation / reset
  std::unique_ptr<CoSimulation> simulation_;
  std::vector<std::string> string_buffers_;  // what GetString last returned
};

}  // namespace vh::fmu
