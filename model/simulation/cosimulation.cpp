#include "simulation/cosimulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "dynamics/center_of_mass.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/kinematics.hpp"
#include "multibody/urdf_loader.hpp"

namespace vh {
namespace {

PlantSimulatorOptions integrationOptions(const CoSimulationSettings& settings) {
  PlantSimulatorOptions options;
  options.integrator.rtol = settings.rtol;
  options.integrator.atol = settings.atol;
  options.integrator.max_steps = settings.max_steps;
  // A restart at every control instant, whether the torques moved or not: CVODE's history
  // then begins at the period's start, which is what lets a restored snapshot replay its
  // period exactly (and in the closed loop the torques jump at every instant anyway).
  options.reinit_each_advance = true;
  return options;
}

}  // namespace

CoSimulation::CoSimulation(const CoSimulationSettings& settings)
    : settings_(settings),
      plant_(loadUrdfModel(settings.urdf_path), settings.plant),
      loop_(plant_, settings.control, integrationOptions(settings)),
      kinematics_(plant_.model),
      parameters_(settings.control) {
  const Model& model = plant_.model;
  lhand_frame_ = model.frameId("lhand");
  rhand_frame_ = model.frameId("rhand");
  root_frame_ = model.frameId(model.body_names[0]);
  forwardKinematics(model, kinematics_, loop_.initialState().head(model.nq));
  updateFramePlacements(model, kinematics_);
  shoulder_height_ = kinematics_.oMf[model.frameId("l_shoulder_flex_link")].p.z();
  mass_ = model.total_mass;
  reset();
}

void CoSimulation::reset() {
  loop_.reset();
  parameters_ = settings_.control;
  loop_.setControllerParameters(parameters_);
  inputs_ = CoSimulationInputs();
  inputs_.targets = initialTargets();
  inputs_.constraint_enabled = settings_.control.constraint_enabled;
  control_stale_ = true;
  outputs_stale_ = true;
}

void CoSimulation::setInputs(const CoSimulationInputs& inputs) {
  if (inputs == inputs_) return;
  // The interaction wrenches reach the controller only with feedforward: without it, changing
  // them recomputes nothing at a control instant.
  if (!inputs.sameTaskInputs(inputs_) ||
      (parameters_.interaction_feedforward && inputs.interaction != inputs_.interaction))
    control_stale_ = true;
  inputs_ = inputs;
  outputs_stale_ = true;
}

void CoSimulation::setControllerParameters(const ControllerParameters& parameters) {
  parameters_ = parameters;
  parameters_.period = settings_.control.period;
  parameters_.posture_frequency = settings_.control.posture_frequency;
  parameters_.task_levels = settings_.control.task_levels;
  control_stale_ = true;
  outputs_stale_ = true;
}

void CoSimulation::ensureControl() {
  const bool period_over = loop_.periodIndex() < 0 || loop_.time() >= loop_.periodEnd();
  const bool recompute = control_stale_ && loop_.time() == loop_.periodStart();
  if (!period_over && !recompute) return;
  loop_.setControllerParameters(parameters_);
  loop_.control(inputs_.targets, inputs_.constraint_enabled);
  control_stale_ = false;
  outputs_stale_ = true;
}

IntegrationStatus CoSimulation::advanceTo(double t_end) {
  IntegrationStatus status;
  status.t_reached = time();
  // Control instants are snapped to within `snap`, so the loop may already be up to that far
  // past a t_end the caller computed (a step ending just before a control instant).
  const double snap = 1e-9 * loop_.period();
  if (!std::isfinite(t_end) || t_end < time() - snap) {
    status.ok = false;
    status.message =
        "cannot advance from t = " + std::to_string(time()) + " to t = " + std::to_string(t_end);
    return status;
  }
  // Held from here to t_end: the plant feels them from the step's start.
  loop_.setInteraction(inputs_.interaction);
  while (time() < t_end - snap) {
    ensureControl();
    const double end = loop_.periodEnd();
    const double stop = end - t_end <= snap ? end : t_end;
    status = loop_.advanceTo(stop);
    outputs_stale_ = true;
    if (!status.ok) return status;
  }
  status.t_reached = time();
  return status;
}

const ControllerOutput& CoSimulation::control() {
  ensureControl();
  return loop_.lastControl();
}

const CoSimulationOutputs& CoSimulation::outputs() {
  ensureControl();
  if (outputs_stale_) updateOutputs();
  return outputs_;
}

void CoSimulation::updateOutputs() {
  const Model& model = plant_.model;
  PlantSimulator& simulator = loop_.plant();
  const PlantData& data = simulator.evaluated();
  const StateLayout& layout = plant_.layout;
  const Eigen::VectorXd& y = loop_.state();
  outputs_.q = data.q_unit;
  outputs_.v = y.segment(layout.v, layout.nv);
  centerOfMass(model, kinematics_, outputs_.q, outputs_.v);
  outputs_.com = kinematics_.com;
  outputs_.com_velocity = kinematics_.vcom;
  updateFramePlacements(model, kinematics_);
  outputs_.lhand = kinematics_.oMf[lhand_frame_].p;
  outputs_.rhand = kinematics_.oMf[rhand_frame_].p;
  const auto frameMotion = [&](int frame, FrameMotion& motion) {
    const Vector6 velocity = frameVelocity(model, kinematics_, frame);
    motion.position = kinematics_.oMf[frame].p;
    motion.velocity = velocity.head<3>();
    motion.rotation = log3(kinematics_.oMf[frame].R);
    motion.angular_velocity = velocity.tail<3>();
  };
  frameMotion(lhand_frame_, outputs_.lhand_motion);
  frameMotion(rhand_frame_, outputs_.rhand_motion);
  frameMotion(root_frame_, outputs_.pelvis_motion);
  outputs_.port_work = y[layout.work + kExternalWork];
  outputs_.com_distance = (outputs_.com - inputs_.targets.com).norm();
  outputs_.com_in_domain = outputs_.com_distance <= parameters_.domain_radius;
  outputs_.kinetic_energy = kineticEnergy(model, kinematics_, outputs_.q, outputs_.v);
  outputs_.balance_error = simulator.energyBalanceError();
  for (int j = 0; j < kSoleContactCount; ++j)
    outputs_.normal_force[j] = data.contacts[j].normal_force;
  const BalanceStatus& balance = simulator.balance();
  outputs_.slip_max = balance.slip_max;
  outputs_.body_load = balance.body_load;
  outputs_.body_contacts = balance.body_contacts;
  outputs_.depth_max = deepestContact(plant_, data);
  outputs_.fallen = balance.fallen;
  outputs_.fall_time = balance.fall_time;
  outputs_stale_ = false;
}

template <class Archive, class Self>
void CoSimulation::visitMemory(Archive& a, Self& self) {
  a("inputs.com", self.inputs_.targets.com);
  a("inputs.lhand", self.inputs_.targets.lhand);
  a("inputs.rhand", self.inputs_.targets.rhand);
  a("inputs.lhand_rotation", self.inputs_.targets.lhand_rotation);
  a("inputs.rhand_rotation", self.inputs_.targets.rhand_rotation);
  a("inputs.constraint_enabled", self.inputs_.constraint_enabled);
  a("inputs.interaction.lhand", self.inputs_.interaction.lhand);
  a("inputs.interaction.rhand", self.inputs_.interaction.rhand);
  a("inputs.interaction.pelvis_force", self.inputs_.interaction.pelvis_force);
  a("control_stale", self.control_stale_);
  visitControllerParameters(a, self.parameters_);
}

void CoSimulation::save(SnapshotWriter& archive) const {
  archive("model.nq", plant_.model.nq);
  archive("model.nv", plant_.model.nv);
  visitMemory(archive, *this);
  loop_.save(archive);
}

void CoSimulation::restore(SnapshotReader& archive) {
  int nq = 0, nv = 0;
  archive("model.nq", nq);
  archive("model.nv", nv);
  if (nq != plant_.model.nq || nv != plant_.model.nv)
    throw SnapshotError("the state is of a body with nq " + std::to_string(nq) + ", nv " +
                        std::to_string(nv) + "; this instance's has nq " +
                        std::to_string(plant_.model.nq) + ", nv " +
                        std::to_string(plant_.model.nv));
  visitMemory(archive, *this);
  loop_.restore(archive);
  outputs_stale_ = true;
}

}  // namespace vh
