#include "simulation/plant_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "dynamics/center_of_mass.hpp"
#include "dynamics/crba.hpp"

namespace vh {

namespace {

// Absolute tolerances per component from the scalar atol (in metres and radians). Velocities
// and energies live on a scale 1 / (10 ms) larger than positions, so their atol is 100 atol.
// Each rotational coordinate's tolerance is then scaled by sqrt(I_ref / M_ii), at most 10 times,
// M_ii its diagonal entry of the mass matrix (neutral configuration): errors count alike where
// they carry alike kinetic energy (1/2 M_ii dv^2), so the 0.2 g m^2 toes and the light wrists no
// longer decide CVODE's steps while the hips and the trunk are held tighter. The cap keeps the
// work integrals accurate where large torques drive light joints (Plant.EnergyBalanceWith-
// RandomJointTorques: 5 N m on a toe; uncapped, its velocity error made 0.3 J of balance error).
// On S1 at rtol 1e-4: 10.6 -> 6.5 CVODE steps per control period, the CoM within 2.3e-5 m of a
// run at 1e-10 either way (tests/benchmarks/whole_loop.py). Root translation and the quaternion
// keep atol.
constexpr double kReferenceInertia = 1.0;  // kg m^2, about a hip's or a shoulder's M_ii
constexpr double kMaxScale = 10.0;

PlantSimulatorOptions withComponentTolerances(const Plant& plant, PlantSimulatorOptions options) {
  if (options.integrator.atol_vector.size() != 0) return options;
  const StateLayout& s = plant.layout;
  Eigen::VectorXd atol = Eigen::VectorXd::Constant(s.size, options.integrator.atol);
  atol.segment(s.v, s.nv) *= 100.0;
  atol.segment(s.work, kWorkTermCount) *= 100.0;
  Data dyn(plant.model);
  const Eigen::MatrixXd& M = crba(plant.model, dyn, plant.model.neutralConfiguration());
  for (int i = 3; i < s.nv; ++i) {  // root rotation and joints
    const double scale =
        M(i, i) > 0.0 ? std::min(kMaxScale, std::sqrt(kReferenceInertia / M(i, i))) : 1.0;
    atol[s.v + i] *= scale;
    if (i >= Model::kRootNv) atol[s.q + Model::kRootNq + i - Model::kRootNv] *= scale;
  }
  options.integrator.atol_vector = atol;
  return options;
}

}  // namespace

PlantSimulator::PlantSimulator(const Plant& plant, const PlantSimulatorOptions& options)
    : plant_(plant),
      options_(withComponentTolerances(plant, options)),
      data_(plant),
      inputs_(plant),
      ode_(plant, data_, inputs_, options.linear_solver),
      integrator_(ode_, options_.integrator),
      y_(Eigen::VectorXd::Zero(plant.layout.size)) {}

void PlantSimulator::reset(double t0, const Eigen::Ref<const Eigen::VectorXd>& y0) {
  ode_.beginPeriod();
  y_ = y0;
  integrator_.reset(t0, y_);
  initial_energy_ = plantEnergies(plant_, data_, y_).total();
  monitor_.reset();
  evaluate();
}

void PlantSimulator::hold(const PlantInputs& inputs, double initial_step) {
  ode_.beginPeriod();
  // A jump in the inputs is a discontinuity of f: CVODE's BDF history across it fails the error
  // test down to the minimum step (measured: tests/benchmarks/plant_benchmark.cpp), so CVODE
  // restarts there; while the inputs stay the same it continues with its history.
  // Changes at rounding level (a feedforward recomputed at a state at rest) are not jumps.
  const auto changed = [](const auto& a, const auto& b) {
    return (a - b).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + b.cwiseAbs().maxCoeff());
  };
  const bool jump = changed(inputs.tau, inputs_.tau) ||
                    changed(inputs.servo_reference, inputs_.servo_reference) ||
                    changed(inputs.servo_stiffness, inputs_.servo_stiffness) ||
                    changed(inputs.servo_damping, inputs_.servo_damping) ||
                    inputs.interaction != inputs_.interaction;
  if (options_.reinit_each_advance || (jump && !options_.continue_through_jumps)) {
    restartAt(integrator_.time(), y_, inputs, initial_step);
  } else {
    copyInputs(inputs);
  }
}

void PlantSimulator::restartAt(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                               const PlantInputs& inputs, double initial_step) {
  ode_.beginPeriod();
  copyInputs(inputs);
  y_ = y;
  evaluated_ = false;
  // 0: CVODE's estimate. At a control instant (the torques jump) a hint from the last step
  // measured no faster; where only a partner's wrench changed the caller may give one.
  integrator_.setInitialStep(initial_step);
  integrator_.reset(t, y_);
}

void PlantSimulator::copyInputs(const PlantInputs& inputs) {
  inputs_.tau = inputs.tau;
  inputs_.servo_reference = inputs.servo_reference;
  inputs_.servo_stiffness = inputs.servo_stiffness;
  inputs_.servo_damping = inputs.servo_damping;
  inputs_.interaction = inputs.interaction;
}

IntegrationStatus PlantSimulator::integrate(double t_out, double t_stop) {
  const IntegrationStatus status = integrator_.advance(t_out, t_stop, y_);
  evaluated_ = false;  // the right-hand sides used the workspace
  return status;
}

PlantData& PlantSimulator::evaluate() {
  evaluateContacts(plant_, data_, y_);
  centerOfMass(plant_.model, data_.dyn, data_.q_unit);
  evaluated_ = true;
  return data_;
}

const PlantData& PlantSimulator::evaluated() {
  if (!evaluated_) evaluate();
  return data_;
}

const BalanceStatus& PlantSimulator::sampleBalance() {
  evaluated();
  return monitor_.update(plant_, data_, y_, time());
}

double PlantSimulator::energyBalanceError() {
  const PlantEnergies e = energies();
  return e.total() - initial_energy_ - e.externalWork();
}

}  // namespace vh
