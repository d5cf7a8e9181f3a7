// Plant speed: simulated seconds per wall second for the standing body under a posture PD
// updated every 10 ms, with CVODE's counters per simulated second. Compares the analytic
// approximate Jacobian with CVODE's difference quotients, and continuing through the torque
// updates (stop time) with re-initialising CVODE at each of them.
//
//   vh_plant_benchmark [URDF] [--seconds S]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "control/joint_posture.hpp"
#include "multibody/urdf_loader.hpp"
#include "plant/standing_posture.hpp"
#include "simulation/plant_simulator.hpp"

namespace {

struct Result {
  double wall = 0.0;
  vh::IntegratorStats stats;
  bool ok = true;
  std::string message;
};

Result runStanding(const vh::Plant& plant, const Eigen::VectorXd& y0, const vh::PlantSimulatorOptions& options,
                   double seconds) {
  const double period = 0.01;
  vh::PlantSimulator sim(plant, options);
  sim.reset(0.0, y0);
  const int n = plant.model.nActuated();
  const vh::StateLayout& s = plant.layout;
  const vh::JointPostureGains gains =
      vh::postureGainsFromInertia(plant.model, sim.data().dyn, y0.head(plant.model.nq), 20.0, 1.0);
  Eigen::VectorXd feedforward(n), pd(n);
  vh::staticHoldingTorques(plant, sim.data(), y0, feedforward);
  const Eigen::VectorXd reference = y0.segment(vh::Model::kRootNq, n);
  vh::PlantInputs inputs(plant);
  Result result;
  const auto start = std::chrono::steady_clock::now();
  const int periods = static_cast<int>(seconds / period + 0.5);
  for (int k = 1; k <= periods; ++k) {
    vh::jointPostureTorque(gains, reference, sim.state().segment(s.q, s.nq), sim.state().segment(s.v, s.nv), pd);
    inputs.tau = feedforward + pd;
    const vh::IntegrationStatus status = sim.advance(k * period, inputs);
    if (!status.ok) {
      result.ok = false;
      result.message = status.message;
      break;
    }
  }
  result.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.stats = sim.stats();
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf = VH_DEFAULT_URDF;
  double seconds = 10.0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--seconds") == 0 && i + 1 < argc)
      seconds = std::stod(argv[++i]);
    else
      urdf = argv[i];
  }
  try {
    const vh::Plant plant(vh::loadUrdfModel(urdf), vh::PlantParameters());
    vh::PlantData data(plant);
    const Eigen::VectorXd y0 = vh::standingState(plant, data, vh::standingPosture(plant.model));
    std::printf("standing body, posture PD at 10 ms, %.1f s simulated, rtol 1e-6 atol 1e-8\n", seconds);
    std::printf("%-34s %9s %9s %10s %10s %9s %7s\n", "variant", "wall (s)", "x real", "steps/s", "rhs/s",
                "jac/s", "order");
    for (const bool analytic : {true, false}) {
      for (const bool reinit : {false, true}) {
        vh::PlantSimulatorOptions options;
        options.analytic_jacobian = analytic;
        options.reinit_each_advance = reinit;
        const double run = analytic ? seconds : std::min(seconds, 1.0);  // difference quotients are slow
        const Result r = runStanding(plant, y0, options, run);
        const std::string name = std::string(analytic ? "analytic Jacobian" : "difference quotients") +
                                 (reinit ? ", reinit" : ", continue");
        std::printf("%-34s %9.3f %9.1f %10.0f %10.0f %9.1f %7d%s%s\n", name.c_str(), r.wall, run / r.wall,
                    r.stats.steps / run, r.stats.rhs_evaluations / run, r.stats.jacobian_evaluations / run,
                    r.stats.last_order, r.ok ? "" : "  FAILED: ", r.message.c_str());
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vh_plant_benchmark: %s\n", e.what());
    return 1;
  }
}
