#include "simulation/plant_simulator.hpp"

#include "dynamics/center_of_mass.hpp"

namespace vh {

PlantSimulator::PlantSimulator(const Plant& plant, const PlantSimulatorOptions& options)
    : plant_(plant),
      options_(options),
      data_(plant),
      inputs_(plant),
      ode_(plant, data_, inputs_, options.analytic_jacobian),
      integrator_(ode_, options.integrator),
      y_(Eigen::VectorXd::Zero(plant.layout.size)) {}

void PlantSimulator::reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0) {
  y_ = y0;
  integrator_.reset(t0, y_);
  initial_energy_ = plantEnergies(plant_, data_, y_).total();
  monitor_.reset(plant_, y_);
  evaluate();
}

IntegrationStatus PlantSimulator::advance(double t_next, const PlantInputs& inputs) {
  // A jump in the inputs is a discontinuity of f: CVODE's BDF history across it fails the error
  // test down to the minimum step (measured: tests/benchmarks/plant_benchmark.cpp), so CVODE
  // restarts there; while the inputs stay the same it continues with its history.
  const bool jump = inputs.tau != inputs_.tau || inputs.servo_reference != inputs_.servo_reference ||
                    inputs.servo_stiffness != inputs_.servo_stiffness ||
                    inputs.servo_damping != inputs_.servo_damping || inputs.root_force != inputs_.root_force;
  inputs_.tau = inputs.tau;
  inputs_.servo_reference = inputs.servo_reference;
  inputs_.servo_stiffness = inputs.servo_stiffness;
  inputs_.servo_damping = inputs.servo_damping;
  inputs_.root_force = inputs.root_force;
  if (options_.reinit_each_advance || (jump && !options_.continue_through_jumps))
    integrator_.reset(integrator_.time(), y_);
  const IntegrationStatus status = integrator_.advance(t_next, y_);
  evaluate();
  return status;
}

PlantData& PlantSimulator::evaluate() {
  evaluateContacts(plant_, data_, y_);
  centerOfMass(plant_.model, data_.dyn, data_.q_unit);
  monitor_.update(plant_, data_, y_);
  return data_;
}

double PlantSimulator::energyBalanceError() {
  const PlantEnergies e = energies();
  return e.total() - initial_energy_ - e.externalWork();
}

}  // namespace vh
