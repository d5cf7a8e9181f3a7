// How a run is computed: the control loop (what it does once fallen, its period, the posture
// task) and the solvers (CVODE's tolerances and step budget, the QP engine).
#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addRunParameters(Builder& b) {
  b.add("control.relax_when_fallen", VariableType::kBoolean, Causality::kParameter,
        Variability::kTunable,
        "Once fallen, stop balancing and reaching: the joints are only damped, and the body "
        "comes to rest (qp.status 3)")
      .boolean = [](F& f, int) -> bool& { return f.settings.control.relax_when_fallen; };
  b.parameter(
      "control.period", Variability::kFixed, "s", 1e-3, false, 0.05,
      [](F& f, int) -> double& { return f.settings.control.period; },
      "Control period: torques are held between control instants (ROBIO 2011: 0.01); 1 ms (a 1 kHz "
      "servo) to 50 ms (slower than human reflexes), which bounds the controller's work per "
      "simulated second");
  b.parameter(
      "posture.frequency", Variability::kFixed, "rad/s", 0.0, false, 20.0,
      [](F& f, int) -> double& { return f.settings.control.posture_frequency; },
      "Natural frequency of the weak joint posture task; at most 20 rad/s: a weak task, inside "
      "what the control period tracks");
  b.parameter(
      "solver.rtol", Variability::kFixed, "1", 1e-10, false, 1e-2,
      [](F& f, int) -> double& { return f.settings.rtol; },
      "CVODE relative tolerance (fmi2SetupExperiment's tolerance, if given, replaces it); the "
      "default keeps S1's CoM within 3e-5 m of a run at 1e-10; 1e-10 to 1e-2 (a tolerance from "
      "fmi2SetupExperiment outside it is clamped to it, with a warning)");
  b.parameter(
      "solver.atol", Variability::kFixed, "1", 1e-12, false, 1e-3,
      [](F& f, int) -> double& { return f.settings.atol; },
      "CVODE absolute tolerance of positions in m and rad (velocities: 100 times it; joint "
      "coordinates scaled by sqrt(1 kg m^2 / their inertia)); 1e-12 to 1e-3");
  {
    Variable& steps = b.add(
        "solver.max_steps", VariableType::kInteger, Causality::kParameter, Variability::kFixed,
        "CVODE steps allowed per control period (200 to 20000): a period that needs more is "
        "discarded (fmi2Discard) instead of running on, which bounds the work of any fmi2DoStep "
        "(standing needs 2-6 steps per period after the first ones, a landing over 400)");
    steps.min = 200;
    steps.max = 20000;
    steps.integer = [](F& f) -> int& { return f.settings.max_steps; };
  }
  {
    Variable& solver = b.add(
        "qp.solver", VariableType::kInteger, Causality::kParameter, Variability::kFixed,
        "QP engine of the controller: 1 = dual active set (DAQP, the default; hot-started from "
        "the last period's working set), 2 = SQP (NLopt's SLSQP; about 30 times slower)");
    solver.min = static_cast<int>(QpEngine::kActiveSet);
    solver.max = static_cast<int>(QpEngine::kSlsqp);
    solver.integer = [](F& f) -> int& { return f.qp_solver; };
  }
}

}  // namespace vh::fmu::table
