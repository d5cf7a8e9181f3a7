#include "simulation/closed_loop.hpp"

#include <cmath>

#include "plant/standing_posture.hpp"

namespace vh {
namespace {

Eigen::VectorXd initialStandingState(PlantSimulator& simulator) {
  const Plant& plant = simulator.plant();
  return standingState(plant, simulator.data(), standingPosture(plant.model));
}

}  // namespace

ClosedLoop::ClosedLoop(const Plant& plant, const ControllerParameters& control,
                       const PlantSimulatorOptions& integration)
    : simulator_(plant, integration),
      initial_state_(initialStandingState(simulator_)),
      controller_(plant, control, initial_state_),
      control_data_(controller_),
      output_(plant.model.nActuated()),
      inputs_(plant) {
  reset();
}

void ClosedLoop::reset() {
  simulator_.reset(0.0, initial_state_);
  // Seed the warm start and the fallback's "last feasible" contact forces with the standing
  // solution (all targets at the initial pose), so that a QP failure in the very first period
  // still falls back to forces that carry the weight.
  control_data_.y.setZero();
  control_data_.y_feasible.setZero();
  computeControl(controller_, control_data_, initial_state_, controller_.initial_targets, true,
                 output_);
}

const ControllerOutput& ClosedLoop::control(const ControllerTargets& targets,
                                            bool constraint_enabled) {
  computeControl(controller_, control_data_, simulator_.state(), targets, constraint_enabled,
                 output_);
  inputs_.tau = output_.tau;
  return output_;
}

IntegrationStatus ClosedLoop::advance() {
  // The next control instant from the count of periods, so that the instants do not drift.
  const double period = controller_.params.period;
  const double next = (std::round(simulator_.time() / period) + 1.0) * period;
  return simulator_.advance(next, inputs_);
}

}  // namespace vh
