#include "control/controller.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "dynamics/center_of_mass.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/jacobians.hpp"
#include "dynamics/rnea.hpp"

namespace vh {
std::array<Eigen::Vector3d, 4> frictionFaceNormals(double mu) {
  const double s = 1.0 / std::sqrt(1.0 + mu * mu);
  return {Eigen::Vector3d(-s, 0.0, mu * s), Eigen::Vector3d(s, 0.0, mu * s),
          Eigen::Vector3d(0.0, -s, mu * s), Eigen::Vector3d(0.0, s, mu * s)};
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

using Clock = std::chrono::steady_clock;

// Adds the time since `mark` to `total` and moves the mark.
void lap(Clock::time_point& mark, double& total) {
  const Clock::time_point now = Clock::now();
  total += std::chrono::duration<double>(now - mark).count();
  mark = now;
}

Eigen::VectorXd unitQuaternionConfiguration(const Plant& plant,
                                            const Eigen::Ref<const Eigen::VectorXd>& y) {
  Eigen::VectorXd q = y.segment(plant.layout.q, plant.model.nq);
  q.segment<4>(3).normalize();
  return q;
}

QpOptions qpOptions(const ControllerParameters& parameters) {
  QpOptions options;
  options.engine = parameters.qp_engine;
  return options;
}

// Targets at the current positions: the tasks hold still.
ControllerTargets held_targets(const Eigen::Vector3d& com, const Eigen::Vector3d& lhand,
                               const Eigen::Vector3d& rhand) {
  return {com, lhand, rhand, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
}

// The parts of the QP that change only with the parameters: friction faces (eq. 2c) with the
// contact margin, bounds (eq. 2d); all in the scaled variables y = sqrt(w) F. (b_eq is set every
// period: zero, or the feedforward's known external wrenches.)
void fillQpConstants(const ControllerParameters& p, QpProblem& problem) {
  problem.b_eq.setZero();
  problem.A_in.setZero();
  const std::array<Eigen::Vector3d, 4> faces = frictionFaceNormals(p.friction);
  const double contact_scale = 1.0 / std::sqrt(p.weight_contact);
  for (int j = 0; j < kSoleContactCount; ++j) {
    for (int i = 0; i < 4; ++i) {
      // n . f >= d_c with f = -F_c  <=>  n . F_c <= -d_c, in the scaled variable y = sqrt(w) F_c.
      problem.A_in.block<1, 3>(4 * j + i, QpLayout::kContacts + 3 * j) =
          contact_scale * faces[i].transpose();
      problem.b_in[4 * j + i] = -p.contact_margin;
    }
  }
  const auto bound = [&](int first, int size, double limit, double weight) {
    problem.lower.segment(first, size).setConstant(-limit * std::sqrt(weight));
    problem.upper.segment(first, size).setConstant(limit * std::sqrt(weight));
  };
  bound(QpLayout::kCom, 3, p.wrench_force_bound, p.weight_com);
  for (int block : {QpLayout::kLhand, QpLayout::kRhand}) {
    bound(block, 3, p.wrench_force_bound, p.weight_hand);
    bound(block + 3, 3, p.wrench_moment_bound, p.weight_hand);
  }
  bound(QpLayout::kWaist, 3, p.wrench_moment_bound, p.weight_waist);
  problem.lower.segment(QpLayout::kContacts, QpLayout::kSize - QpLayout::kContacts)
      .setConstant(-kInfinity);
  problem.upper.segment(QpLayout::kContacts, QpLayout::kSize - QpLayout::kContacts)
      .setConstant(kInfinity);
}

// Whether the parameters fillQpConstants reads are those it last used.
bool sameQpConstants(const ControllerParameters& a, const ControllerParameters& b) {
  return a.friction == b.friction && a.contact_margin == b.contact_margin &&
         a.weight_com == b.weight_com && a.weight_hand == b.weight_hand &&
         a.weight_waist == b.weight_waist && a.weight_contact == b.weight_contact &&
         a.wrench_force_bound == b.wrench_force_bound &&
         a.wrench_moment_bound == b.wrench_moment_bound;
}

}  // namespace

Matrix3 rotatedOrientation(const Eigen::Vector3d& rotation, const Matrix3& standing) {
  const double angle = rotation.norm();
  if (angle == 0.0) return standing;
  return axisAngleRotation(rotation / angle, angle) * standing;
}

TaskRotationErrors rotationErrors(const TaskState& state, const TaskGoals& goals) {
  return {log3(goals.lhand_orientation * state.lhand.R.transpose()),
          log3(goals.rhand_orientation * state.rhand.R.transpose()),
          log3(goals.pelvis_orientation * state.pelvis.transpose())};
}

TaskEnergies taskEnergies(const Controller& controller, const TaskState& state,
                          const TaskGoals& goals, const TaskRotationErrors& rotation) {
  const ControllerParameters& p = controller.params;
  TaskEnergies e;
  const auto set = [&](BoundedTask t, double U) { e.U[static_cast<int>(t)] = U; };
  set(BoundedTask::kCom, 0.5 * p.com_kp * (goals.com - state.com).squaredNorm());  // EB-1
  e.U_max[static_cast<int>(BoundedTask::kCom)] =
      0.5 * p.com_kp * p.domain_radius * p.domain_radius;  // isotropic K: the sphere of radius r
  // EB-2: 1/2 k theta^2, the potential whose negative gradient is the task's moment k log(.)
  set(BoundedTask::kWaist, 0.5 * p.waist_kp * rotation.waist.squaredNorm());
  e.U_max[static_cast<int>(BoundedTask::kWaist)] =
      0.5 * p.waist_kp * p.waist_domain_angle * p.waist_domain_angle;
  const auto posture_error = goals.posture - state.joints;
  set(BoundedTask::kPosture,  // EB-3
      0.5 * posture_error.dot(controller.posture_gains.stiffness.cwiseProduct(posture_error)));
  set(BoundedTask::kLhandPosition, 0.5 * p.hand_kp * (goals.lhand - state.lhand.p).squaredNorm());
  set(BoundedTask::kLhandOrientation, 0.5 * p.hand_kp_rot * rotation.lhand.squaredNorm());
  set(BoundedTask::kRhandPosition, 0.5 * p.hand_kp * (goals.rhand - state.rhand.p).squaredNorm());
  set(BoundedTask::kRhandOrientation, 0.5 * p.hand_kp_rot * rotation.rhand.squaredNorm());
  return e;
}

void fillTaskState(const Controller& controller, const Data& data,
                   const Eigen::Ref<const Eigen::VectorXd>& q, TaskState& state) {
  state.com = data.com;
  state.lhand = data.oMf[controller.lhand_frame];
  state.rhand = data.oMf[controller.rhand_frame];
  state.pelvis = data.oMi[0].R;
  state.joints = q.tail(controller.plant.model.nActuated());
}

void fillHeldGoals(const ControllerOutput& out, TaskGoals& goals) {
  goals.com = out.com_constrained;
  goals.lhand = out.lhand_constrained;
  goals.rhand = out.rhand_constrained;
  goals.lhand_orientation = out.lhand_orientation_constrained;
  goals.rhand_orientation = out.rhand_orientation_constrained;
  goals.pelvis_orientation = out.pelvis_orientation_constrained;
  goals.posture = out.posture_reference;
}

double boundedStorage(const Controller& controller, double kinetic_energy, const TaskState& state,
                      const TaskGoals& goals) {
  const TaskEnergies energies =
      taskEnergies(controller, state, goals, rotationErrors(state, goals));
  double storage = kinetic_energy;
  for (int t = 0; t < kBoundedTaskCount; ++t)
    if (controller.params.task_levels[t] != 0) storage += energies.U[t];
  return storage;
}

Controller::Controller(const Plant& plant_, const ControllerParameters& parameters,
                       const Eigen::VectorXd& y0)
    : plant(plant_),
      params(parameters),
      lhand_frame(plant_.model.frameId("lhand")),
      rhand_frame(plant_.model.frameId("rhand")),
      root_frame(plant_.model.frameId(plant_.model.body_names[0])) {
  const std::string levels_error = taskLevelsError(params.task_levels);
  if (!levels_error.empty()) throw std::invalid_argument(levels_error);
  const Model& model = plant.model;
  Data data(model);
  const Eigen::VectorXd q = unitQuaternionConfiguration(plant, y0);
  forwardKinematics(model, data, q);
  updateFramePlacements(model, data);
  lhand_orientation = data.oMf[lhand_frame].R;
  rhand_orientation = data.oMf[rhand_frame].R;
  pelvis_orientation = data.oMi[0].R;
  initial_targets.lhand = data.oMf[lhand_frame].p;
  initial_targets.rhand = data.oMf[rhand_frame].p;
  initial_targets.com = centerOfMass(model, data, q);
  posture = q.tail(model.nActuated());
  posture_gains = postureGainsFromInertia(model, data, q, params.posture_frequency, 1.0);
}

ControllerData::ControllerData(const Controller& controller)
    : dyn(controller.plant.model),
      q(controller.plant.model.nq),
      v(controller.plant.model.nv),
      J_lhand(Matrix6x::Zero(6, controller.plant.model.nv)),
      J_rhand(Matrix6x::Zero(6, controller.plant.model.nv)),
      J_root(Matrix6x::Zero(6, controller.plant.model.nv)),
      qp(QpLayout::kSize, QpLayout::kEqualities, QpLayout::kFrictionFaces,
         qpOptions(controller.params)),
      y(Eigen::VectorXd::Zero(QpLayout::kSize)),
      y_feasible(Eigen::VectorXd::Zero(QpLayout::kSize)),
      generalized(Eigen::VectorXd::Zero(controller.plant.model.nv)),
      external(Eigen::VectorXd::Zero(controller.plant.model.nv)),
      posture_torque(Eigen::VectorXd::Zero(controller.plant.model.nActuated())) {
  for (auto& J : J_contacts) J = Matrix6x::Zero(6, controller.plant.model.nv);
  task_state.joints = Eigen::VectorXd::Zero(controller.plant.model.nActuated());
  task_goals.posture = controller.posture;
  fillQpConstants(controller.params, qp.problem());
  qp_constants_of = controller.params;
}

void computeControl(const Controller& controller, ControllerData& data,
                    const Eigen::Ref<const Eigen::VectorXd>& y, const ControllerTargets& targets,
                    bool constraint_enabled, bool fallen, const InteractionWrenches& interaction,
                    ControllerOutput& out) {
  const Plant& plant = controller.plant;
  const Model& model = plant.model;
  const ControllerParameters& p = controller.params;
  const int n = model.nActuated();
  Data& dyn = data.dyn;
  // Tunable parameters (contact.margin, weight.*) reach the constant parts of the QP too.
  if (!sameQpConstants(p, data.qp_constants_of)) {
    fillQpConstants(p, data.qp.problem());
    data.qp_constants_of = p;
  }
  data.q = y.segment(plant.layout.q, model.nq);
  data.q.segment<4>(3).normalize();
  data.v = y.segment(plant.layout.v, model.nv);

  ControllerTimings& timing = data.timings;
  ++timing.calls;
  Clock::time_point mark = Clock::now();

  // Kinematics and dynamics terms at this instant.
  out.kinetic_energy = kineticEnergy(model, dyn, data.q, data.v);
  const Eigen::VectorXd& g = computeGeneralizedGravity(model, dyn, data.q);
  jacobianCenterOfMass(model, dyn, data.q);  // also the joint Jacobians
  updateFramePlacements(model, dyn);
  frameJacobian(model, dyn, controller.lhand_frame, data.J_lhand);
  frameJacobian(model, dyn, controller.rhand_frame, data.J_rhand);
  frameJacobian(model, dyn, controller.root_frame, data.J_root);
  for (int j = 0; j < kSoleContactCount; ++j)
    frameJacobian(model, dyn, plant.contact_frames[j], data.J_contacts[j]);
  out.com = dyn.com;
  out.com_velocity.noalias() = dyn.Jcom * data.v;
  const Vector6 lhand_velocity = data.J_lhand * data.v;
  const Vector6 rhand_velocity = data.J_rhand * data.v;
  const Eigen::Vector3d pelvis_rate = data.J_root.bottomRows<3>() * data.v;
  const SE3& lhand = dyn.oMf[controller.lhand_frame];
  const SE3& rhand = dyn.oMf[controller.rhand_frame];

  lap(mark, timing.kinematics);

  // A non-finite target (the FMU rejects them first) must not reach the torques: the hands
  // and the CoM then hold where they are, and the QP is not called (fallback below).
  const bool targets_finite = targets.allFinite();
  const ControllerTargets& goal =
      targets_finite ? targets : held_targets(dyn.com, lhand.p, rhand.p);
  const Matrix3& pelvis = dyn.oMi[0].R;

  // Motion constraint (eq. 13-17; with orientations and N levels, docs/energy_bound.md).
  TaskState& state = data.task_state;
  fillTaskState(controller, dyn, data.q, state);
  TaskGoals& goals = data.task_goals;
  goals.com = goal.com;
  goals.lhand = goal.lhand;
  goals.rhand = goal.rhand;
  goals.lhand_orientation = rotatedOrientation(goal.lhand_rotation, controller.lhand_orientation);
  goals.rhand_orientation = rotatedOrientation(goal.rhand_rotation, controller.rhand_orientation);
  goals.pelvis_orientation = controller.pelvis_orientation;
  // goals.posture is the controller's posture, set once in ControllerData.
  const TaskRotationErrors rotation = rotationErrors(state, goals);  // once: bound and wrenches
  out.constraint =
      motionConstraint(out.kinetic_energy, taskEnergies(controller, state, goals, rotation),
                       p.task_levels, constraint_enabled);
  const auto task_alpha = [&](BoundedTask t) {
    return out.constraint.task_alpha[static_cast<int>(t)];
  };
  const double alpha_posture = task_alpha(BoundedTask::kPosture);
  const auto posture_error = controller.posture - data.q.tail(n);
  out.lhand = lhand.p;
  out.rhand = rhand.p;
  out.posture_reference = data.q.tail(n) + alpha_posture * posture_error;
  // Shrunk targets (eq. 17 and EB-9): positions along the segment, orientations along the
  // geodesic toward the current orientation; an alpha of 1 leaves the error as it is.
  out.com_constrained = shrunkTarget(dyn.com, goal.com, task_alpha(BoundedTask::kCom));
  out.lhand_constrained =
      shrunkTarget(lhand.p, goal.lhand, task_alpha(BoundedTask::kLhandPosition));
  out.rhand_constrained =
      shrunkTarget(rhand.p, goal.rhand, task_alpha(BoundedTask::kRhandPosition));
  const Eigen::Vector3d lhand_rotation_error = task_alpha(BoundedTask::kLhandOrientation) *
                                               log3(goals.lhand_orientation * lhand.R.transpose());
  const Eigen::Vector3d rhand_rotation_error = task_alpha(BoundedTask::kRhandOrientation) *
                                               log3(goals.rhand_orientation * rhand.R.transpose());
  const Eigen::Vector3d waist_error_whole =
      log3(controller.pelvis_orientation * pelvis.transpose());
  const Eigen::Vector3d waist_error = task_alpha(BoundedTask::kWaist) * waist_error_whole;
  out.waist_angle = waist_error_whole.norm();
  out.lhand_orientation_constrained = rotatedOrientation(lhand_rotation_error, lhand.R);
  out.rhand_orientation_constrained = rotatedOrientation(rhand_rotation_error, rhand.R);
  out.pelvis_orientation_constrained = rotatedOrientation(waist_error, pelvis);

  // Desired task wrenches, W^d = K delta(H^d, H) - B V with V^d = 0 (eq. 3, 7).
  const Eigen::Vector3d com_force =
      p.com_kp * (task_alpha(BoundedTask::kCom) * (goal.com - dyn.com)) -
      p.com_kd * out.com_velocity;
  const auto handWrench = [&](const SE3& hand, const Eigen::Vector3d& target,
                              const Eigen::Vector3d& rotation_error, const Vector6& velocity) {
    Vector6 w;
    w.head<3>() = p.hand_kp * (target - hand.p) - p.hand_kd * velocity.head<3>();
    w.tail<3>() = p.hand_kp_rot * rotation_error - p.hand_kd_rot * velocity.tail<3>();
    return w;
  };
  const Vector6 lhand_wrench =
      handWrench(lhand, out.lhand_constrained, lhand_rotation_error, lhand_velocity);
  const Vector6 rhand_wrench =
      handWrench(rhand, out.rhand_constrained, rhand_rotation_error, rhand_velocity);
  const Eigen::Vector3d waist_moment = p.waist_kp * waist_error - p.waist_kd * pelvis_rate;

  lap(mark, timing.constraint);

  if (fallen && p.relax_when_fallen) {
    // The VH lies on the ground: no balance to keep, no task to reach. The joints are only
    // damped (the posture task's damping), so that the body comes to rest where it fell; the
    // closed loop applies that damping inside the plant (tau here: its value at this instant).
    out.qp = QpResult();
    out.qp.status = QpStatus::kNotRun;
    out.fallback = false;
    out.relaxed = true;
    out.com_force.setZero();
    out.lhand_wrench.setZero();
    out.rhand_wrench.setZero();
    for (auto& f : out.contact_forces) f.setZero();
    out.tau = -controller.posture_gains.damping.cwiseProduct(data.v.tail(n));
    lap(mark, timing.torques);
    return;
  }
  out.relaxed = false;

  // The QP (eq. 2) in y = sqrt(w) x, so that the Hessian is the identity.
  QpProblem& problem = data.qp.problem();
  const double s_com = std::sqrt(p.weight_com), s_hand = std::sqrt(p.weight_hand),
               s_waist = std::sqrt(p.weight_waist), s_contact = std::sqrt(p.weight_contact),
               s_gravity = std::sqrt(p.weight_gravity);
  problem.target.setZero();
  problem.target.segment<3>(QpLayout::kCom) = s_com * com_force;
  problem.target.segment<6>(QpLayout::kLhand) = s_hand * lhand_wrench;
  problem.target.segment<6>(QpLayout::kRhand) = s_hand * rhand_wrench;
  problem.target.segment<3>(QpLayout::kWaist) = s_waist * waist_moment;
  problem.target.segment<6>(QpLayout::kGravity) = s_gravity * g.head<6>();
  // Root equilibrium (eq. 2b): J_com^T F_com + sum J_t^T W_t + sum J_c^T F_c + gamma = 0, root
  // rows.
  auto& A = problem.A_eq;
  A.middleCols<3>(QpLayout::kCom) = dyn.Jcom.leftCols<6>().transpose() / s_com;
  A.middleCols<6>(QpLayout::kLhand) = data.J_lhand.leftCols<6>().transpose() / s_hand;
  A.middleCols<6>(QpLayout::kRhand) = data.J_rhand.leftCols<6>().transpose() / s_hand;
  A.middleCols<3>(QpLayout::kWaist) = data.J_root.bottomLeftCorner<3, 6>().transpose() / s_waist;
  for (int j = 0; j < kSoleContactCount; ++j)
    A.middleCols<3>(QpLayout::kContacts + 3 * j) =
        data.J_contacts[j].topLeftCorner<3, 6>().transpose() / s_contact;
  A.middleCols<6>(QpLayout::kGravity) = Eigen::Matrix<double, 6, 6>::Identity() / s_gravity;
  // Known external wrenches (feedforward): with them the body's generalized forces are
  // S^T tau + J_c^T f_c + J_ext^T W_ext, so the root rows of J_ext^T W_ext stand on the right
  // of eq. 2b, and the actuated rows come off the torques (eq. 5 below).
  const bool feedforward = p.interaction_feedforward && !interaction.isZero();
  if (feedforward) {
    data.external.noalias() = data.J_lhand.transpose() * interaction.lhand;
    data.external.noalias() += data.J_rhand.transpose() * interaction.rhand;
    data.external.noalias() += data.J_root.topRows<3>().transpose() * interaction.pelvis_force;
    problem.b_eq = data.external.head<6>();
  } else {
    problem.b_eq.setZero();
  }

  if (targets_finite) {
    out.qp = data.qp.solve(data.y);
  } else {
    out.qp = QpResult();
    out.qp.status = QpStatus::kFailed;
    out.qp.message = "non-finite task target: QP skipped";
  }
  out.fallback = out.qp.status != QpStatus::kSolved;
  if (out.fallback) {
    data.y = data.y_feasible;  // restart the next period from the last good point
  } else {
    data.y_feasible = data.y;
  }
  const Eigen::VectorXd& x = data.y_feasible;
  lap(mark, timing.qp);

  // Torques (eq. 5): the actuated rows of the generalized forces of the optimal wrenches and
  // contact forces, plus the actuated gravity entries (their optimum is exactly g_act).
  data.generalized.setZero();
  for (int j = 0; j < kSoleContactCount; ++j) {
    out.contact_forces[j] = x.segment<3>(QpLayout::kContacts + 3 * j) / s_contact;
    data.generalized.noalias() +=
        data.J_contacts[j].topRows<3>().transpose() * out.contact_forces[j];
  }
  if (!out.fallback) {
    out.com_force = x.segment<3>(QpLayout::kCom) / s_com;
    out.lhand_wrench = x.segment<6>(QpLayout::kLhand) / s_hand;
    out.rhand_wrench = x.segment<6>(QpLayout::kRhand) / s_hand;
    const Eigen::Vector3d waist = x.segment<3>(QpLayout::kWaist) / s_waist;
    data.generalized.noalias() += dyn.Jcom.transpose() * out.com_force;
    data.generalized.noalias() += data.J_lhand.transpose() * out.lhand_wrench;
    data.generalized.noalias() += data.J_rhand.transpose() * out.rhand_wrench;
    data.generalized.noalias() += data.J_root.bottomRows<3>().transpose() * waist;
  } else {  // safe output: gravity compensation with the last feasible contact forces
    out.com_force.setZero();
    out.lhand_wrench.setZero();
    out.rhand_wrench.setZero();
  }
  // Posture: the spring shrunk with the hands (low priority), the damping whole.
  data.posture_torque =
      alpha_posture * controller.posture_gains.stiffness.cwiseProduct(posture_error) -
      controller.posture_gains.damping.cwiseProduct(data.v.tail(n));
  out.tau = data.generalized.tail(n) + g.tail(n) + data.posture_torque;
  if (feedforward) out.tau -= data.external.tail(n);
  lap(mark, timing.torques);
}

}  // namespace vh
