// The Box FMU's instance on the shared FMI core (fmu/core/component.hpp: state machine, logging,
// FMU states): its Real variables' values and checks, initialization in equilibrium in the
// hands, and steps. The physics is vh::box::BoxSimulation (model/partners/box/).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fmu/box/box_variables.hpp"
#include "fmu/core/component.hpp"

namespace vh::fmu::box {

class BoxInstance final : public Component {
 public:
  BoxInstance(std::string name, Logger logger, bool logging_on, const Dialect& dialect);

  Status setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                         bool stop_time_defined, double stop_time) override;
  Status exitInitializationMode() override;
  Status reset() override;

  Status getReal(const ValueReference vr[], size_t n, double value[], size_t n_values) override;
  Status getInteger(const ValueReference vr[], size_t n, int[], size_t n_values) override {
    return noneOfType(Call::kGetInteger, 1, vr, n, n_values);
  }
  Status getBoolean(const ValueReference vr[], size_t n, int[], size_t n_values) override {
    return noneOfType(Call::kGetBoolean, 2, vr, n, n_values);
  }
  Status getBoolean(const ValueReference vr[], size_t n, bool[], size_t n_values) override {
    return noneOfType(Call::kGetBoolean, 2, vr, n, n_values);
  }
  Status getString(const ValueReference vr[], size_t n, const char*[], size_t n_values) override {
    return noneOfType(Call::kGetString, 3, vr, n, n_values);
  }
  Status setReal(const ValueReference vr[], size_t n, const double value[],
                 size_t n_values) override;
  Status setInteger(const ValueReference vr[], size_t n, const int[], size_t n_values) override {
    return noneOfType(Call::kSetInteger, 1, vr, n, n_values);
  }
  Status setBoolean(const ValueReference vr[], size_t n, const int[], size_t n_values) override {
    return noneOfType(Call::kSetBoolean, 2, vr, n, n_values);
  }
  Status setBoolean(const ValueReference vr[], size_t n, const bool[], size_t n_values) override {
    return noneOfType(Call::kSetBoolean, 2, vr, n, n_values);
  }
  Status setString(const ValueReference vr[], size_t n, const char* const[],
                   size_t n_values) override {
    return noneOfType(Call::kSetString, 3, vr, n, n_values);
  }
  Status doStep(double communication_point, double step_size) override;

 private:
  std::vector<std::uint8_t> saveState() override;
  void restoreState(const std::uint8_t* bytes, size_t size) override;
  std::string stateToken() const override { return interfaceGuid(); }
  template <class Archive>
  void visitState(Archive& a, long long& phase, bool& running);

  // The box has Real variables only: a call of another type names an unknown reference or a Real
  // variable, and is refused (with no reference it does nothing). type: the dialect's type index.
  Status noneOfType(Call call, int type, const ValueReference vr[], size_t n,
                    size_t n_values) const;
  // The variable at vr, or refused: unknown, or not of type Real. `value` for the message.
  const BoxVariable* lookup(ValueReference vr, const char* function,
                            const std::string& value) const;
  // FMI 3.0: nValues must be the references' count (no arrays).
  bool countMatches(const char* function, size_t n, size_t n_values) const;
  // The simulation the outputs read: built from the current values in initialization mode.
  const vh::box::BoxSimulation* simulationNow();
  // A simulation at rest in the hands for the current values (ExitInitializationMode's).
  vh::box::BoxSimulation startedSimulation() const;

  std::vector<double> values_;  // by value reference (outputs unused)
  std::optional<vh::box::BoxSimulation> simulation_;
};

}  // namespace vh::fmu::box
