#include "simulation/closed_loop.hpp"

#include <cmath>

#include "plant/standing_posture.hpp"

namespace vh {
namespace {

Eigen::VectorXd initialStandingState(PlantSimulator& simulator, StartPose pose) {
  const Plant& plant = simulator.plant();
  return standingState(plant, simulator.data(), standingPosture(plant.model, pose));
}

}  // namespace

ClosedLoop::ClosedLoop(const Plant& plant, const ControllerParameters& control,
                       const PlantSimulatorOptions& integration, StartPose pose)
    : simulator_(plant, integration),
      initial_state_(initialStandingState(simulator_, pose)),
      controller_(plant, control, initial_state_),
      control_data_(controller_),
      output_(plant.model.nActuated()),
      inputs_(plant),
      period_start_state_(initial_state_),
      hold_start_state_(initial_state_),
      warm_start_(Eigen::VectorXd::Zero(QpLayout::kSize)),
      warm_start_feasible_(Eigen::VectorXd::Zero(QpLayout::kSize)),
      warm_working_set_(Eigen::VectorXi::Zero(control_data_.qp.workingSet().size())) {
  reset();
}

void ClosedLoop::reset() {
  simulator_.reset(0.0, initial_state_);
  period_index_ = -1;
  period_start_state_ = initial_state_;
  inputs_.interaction = InteractionWrenches();
  hold_start_time_ = 0.0;
  hold_start_state_ = initial_state_;
  hold_start_step_ = 0.0;
  // Seed the warm start and the fallback's "last feasible" contact forces with the standing
  // solution (all targets at the initial pose), so that a QP failure in the very first period
  // still falls back to forces that carry the weight.
  control_data_.y.setZero();
  control_data_.y_feasible.setZero();
  control_data_.qp.workingSet().setZero();  // the active-set engine starts cold
  computeControl(controller_, control_data_, initial_state_, controller_.initial_targets, true,
                 false, InteractionWrenches(), output_);
}

void ClosedLoop::setControllerParameters(const ControllerParameters& parameters) {
  const double period = controller_.params.period;
  const double posture_frequency = controller_.params.posture_frequency;
  const QpEngine qp_engine = controller_.params.qp_engine;
  const TaskLevels task_levels = controller_.params.task_levels;  // checked when built
  controller_.params = parameters;
  controller_.params.period = period;
  controller_.params.posture_frequency = posture_frequency;
  controller_.params.qp_engine = qp_engine;
  controller_.params.task_levels = task_levels;
}

const ControllerOutput& ClosedLoop::control(const ControllerTargets& targets,
                                            bool constraint_enabled) {
  // The control instant from the count of periods, so that the instants do not drift.
  const long index = std::lround(simulator_.time() / period());
  if (index == period_index_) {
    control_data_.y = warm_start_;
    control_data_.y_feasible = warm_start_feasible_;
    control_data_.qp.workingSet() = warm_working_set_;
  } else {
    period_index_ = index;
    period_start_state_ = simulator_.state();
    warm_start_ = control_data_.y;
    warm_start_feasible_ = control_data_.y_feasible;
    warm_working_set_ = control_data_.qp.workingSet();
  }
  // Sampled once per control instant (a recomputation samples nothing new).
  const bool fallen = simulator_.sampleBalance().fallen;
  computeControl(controller_, control_data_, simulator_.state(), targets, constraint_enabled,
                 fallen, inputs_.interaction, output_);
  holdControllerOutput();
  holdPlantInputs();
  return output_;
}

void ClosedLoop::holdPlantInputs(double initial_step) {
  simulator_.hold(inputs_, initial_step);
  hold_start_time_ = simulator_.time();
  hold_start_state_ = simulator_.state();
  hold_start_step_ = initial_step;
}

void ClosedLoop::setInteraction(const InteractionWrenches& wrenches) {
  if (wrenches == inputs_.interaction) return;
  inputs_.interaction = wrenches;
  // Before the first control instant the plant's inputs are held by control() itself.
  // Only the wrench jumps here, and the body moves on as it did: CVODE restarts with its last
  // step rather than from its own (far smaller) estimate.
  if (period_index_ >= 0) holdPlantInputs(simulator_.stats().last_step);
}

void ClosedLoop::holdControllerOutput() {
  if (output_.relaxed) {
    // Relaxed after a fall: the joint damping acts inside the plant, continuously, rather than
    // sampled every period. Its gains stay the same from period to period, so CVODE is not
    // restarted and integrates the body at rest in about one step per period.
    inputs_.tau.setZero();
    inputs_.servo_damping = controller_.posture_gains.damping;
  } else {
    inputs_.tau = output_.tau;
    inputs_.servo_damping.setZero();
  }
}

IntegrationStatus ClosedLoop::advanceTo(double t_out) {
  return simulator_.integrate(t_out, periodEnd());
}

template <class Archive, class Self>
void ClosedLoop::visitMemory(Archive& a, Self& self) {
  a("loop.period_index", self.period_index_);
  a("loop.period_start_state", self.period_start_state_);
  a("loop.hold_start_time", self.hold_start_time_);
  a("loop.hold_start_state", self.hold_start_state_);
  a("loop.hold_start_step", self.hold_start_step_);
  a("loop.interaction.lhand", self.inputs_.interaction.lhand);
  a("loop.interaction.rhand", self.inputs_.interaction.rhand);
  a("loop.interaction.pelvis_force", self.inputs_.interaction.pelvis_force);
  a("loop.warm_start", self.warm_start_);
  a("loop.warm_start_feasible", self.warm_start_feasible_);
  a("loop.warm_working_set", self.warm_working_set_);
  a("control.warm_start", self.control_data_.y);
  a("control.feasible", self.control_data_.y_feasible);
  // The active-set engine's hot start: a restored state continues from the same working set.
  a("control.working_set", self.control_data_.qp.workingSet());
  visitControllerParameters(a, self.controller_.params);
  auto& o = self.output_;
  a("out.tau", o.tau);
  a("out.posture_reference", o.posture_reference);
  a("out.U_com", o.constraint.U_com);
  a("out.U_com_max", o.constraint.U_com_max);
  a("out.theta1", o.constraint.theta1);
  a("out.bound", o.constraint.bound);
  a("out.U_low", o.constraint.U_low);
  a("out.U_low_constrained", o.constraint.U_low_constrained);
  a("out.alpha", o.constraint.alpha);
  a("out.active", o.constraint.active);
  a("out.level_U", o.constraint.level_U);
  a("out.level_U_constrained", o.constraint.level_U_constrained);
  a("out.level_theta", o.constraint.level_theta);
  a("out.level_bound", o.constraint.level_bound);
  a("out.level_alpha", o.constraint.level_alpha);
  a("out.levels", o.constraint.levels);
  a("out.task_alpha", o.constraint.task_alpha);
  a("out.com_constrained", o.com_constrained);
  a("out.lhand_orientation_constrained", o.lhand_orientation_constrained);
  a("out.rhand_orientation_constrained", o.rhand_orientation_constrained);
  a("out.pelvis_orientation_constrained", o.pelvis_orientation_constrained);
  a("out.waist_angle", o.waist_angle);
  a("out.lhand_constrained", o.lhand_constrained);
  a("out.rhand_constrained", o.rhand_constrained);
  a("out.lhand", o.lhand);
  a("out.rhand", o.rhand);
  a("out.com", o.com);
  a("out.com_velocity", o.com_velocity);
  a("out.kinetic_energy", o.kinetic_energy);
  a("out.com_force", o.com_force);
  a("out.lhand_wrench", o.lhand_wrench);
  a("out.rhand_wrench", o.rhand_wrench);
  a("out.contact_forces", o.contact_forces);
  a("out.qp.status", o.qp.status);
  a("out.qp.engine", o.qp.engine);
  a("out.qp.engine_code", o.qp.engine_code);
  a("out.qp.iterations", o.qp.iterations);
  a("out.qp.equality_residual", o.qp.equality_residual);
  a("out.qp.inequality_violation", o.qp.inequality_violation);
  a("out.qp.stationarity_residual", o.qp.stationarity_residual);
  a("out.qp.complementarity", o.qp.complementarity);
  a("out.qp.message", o.qp.message);
  a("out.fallback", o.fallback);
  a("out.relaxed", o.relaxed);
  PlantSimulator::visitMemory(a, self.simulator_);
}

void ClosedLoop::save(SnapshotWriter& archive) const {
  archive("loop.time", simulator_.time());
  visitMemory(archive, *this);
}

void ClosedLoop::restore(SnapshotReader& archive) {
  double time = 0.0;
  archive("loop.time", time);
  visitMemory(archive, *this);
  // A state read from bytes may be damaged: refuse what this loop could not have written.
  const double slack = 1e-9 * period();
  if (!std::isfinite(time) || period_index_ < -1 ||
      (period_index_ >= 0 && !(time >= periodStart() - slack && time <= periodEnd() + slack)) ||
      (period_index_ < 0 && time != 0.0) || !period_start_state_.allFinite() ||
      !hold_start_state_.allFinite() || hold_start_state_.size() != period_start_state_.size() ||
      !(hold_start_time_ <= time + slack) || !(hold_start_step_ >= 0.0) ||
      !std::isfinite(hold_start_step_) ||
      (period_index_ >= 0 && !(hold_start_time_ >= periodStart() - slack)) ||
      !output_.tau.allFinite() || !inputs_.interaction.allFinite())
    throw SnapshotError("the state is inconsistent: t = " + std::to_string(time) +
                        " in control period " + std::to_string(period_index_) +
                        " (inputs held since t = " + std::to_string(hold_start_time_) +
                        "), or a non-finite state, torque or interaction wrench");
  // Replay from where the inputs were last held, with the held torques and wrenches (CVODE
  // restarts at every control instant, and where the wrenches change, so its history starts
  // there too). The balance monitor is sampled at control instants only, so the replay leaves
  // its restored memory alone.
  holdControllerOutput();
  const double start = hold_start_time_;
  simulator_.restartAt(start, hold_start_state_, inputs_, hold_start_step_);
  if (time > start) {
    const IntegrationStatus replay = simulator_.integrate(time, periodEnd());
    if (!replay.ok || simulator_.time() != time)
      throw SnapshotError("the state's period could not be replayed to t = " +
                          std::to_string(time) + ": " + replay.message);
  } else {
    simulator_.evaluate();  // the contacts and CoM of the restored state, for the outputs
  }
}

}  // namespace vh
