// The controlled virtual human: the plant integrated by CVODE, the controller every period.
#pragma once

#include <string>

#include "control/controller.hpp"
#include "simulation/plant_simulator.hpp"

namespace vh {

class ClosedLoop {
 public:
  // Starts at rest in static equilibrium in the standing posture, targets at the initial pose.
  ClosedLoop(const Plant& plant, const ControllerParameters& control,
             const PlantSimulatorOptions& integration);

  // Back to t = 0 in the initial state (CVODE re-initialised, warm starts cleared).
  void reset();
  // The controller at the current state: torques for the period that starts now.
  const ControllerOutput& control(const ControllerTargets& targets, bool constraint_enabled);
  // The plant to the next control instant with those torques held.
  IntegrationStatus advance();
  // Both: one control period.
  IntegrationStatus step(const ControllerTargets& targets, bool constraint_enabled) {
    control(targets, constraint_enabled);
    return advance();
  }

  double time() const { return simulator_.time(); }
  const Eigen::VectorXd& state() const { return simulator_.state(); }
  const Eigen::VectorXd& initialState() const { return initial_state_; }
  const Controller& controller() const { return controller_; }
  const ControllerOutput& lastControl() const { return output_; }
  const ControllerData& controlData() const { return control_data_; }
  PlantSimulator& plant() { return simulator_; }
  double period() const { return controller_.params.period; }

 private:
  PlantSimulator simulator_;
  Eigen::VectorXd initial_state_;
  Controller controller_;
  ControllerData control_data_;
  ControllerOutput output_;
  PlantInputs inputs_;
};

}  // namespace vh
