// The energy-based two-level prioritized controller of Liu et al. (ROBIO 2011), one control
// period: task wrenches (eq. 3, 7), the motion constraint on the low-priority targets
// (eq. 13-17), the QP that distributes task wrenches and contact forces (eq. 2), and the joint
// torques (eq. 5), plus the waist and posture tasks of the ICRA 2011 companion.
#pragma once

#include <array>

#include <Eigen/Core>

#include "control/controller_parameters.hpp"
#include "control/joint_posture.hpp"
#include "control/motion_constraint.hpp"
#include "multibody/data.hpp"
#include "plant/plant.hpp"
#include "solver/least_distance_qp.hpp"

namespace vh {

struct ControllerTargets {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d lhand = Eigen::Vector3d::Zero();
  Eigen::Vector3d rhand = Eigen::Vector3d::Zero();
  // Hand orientation targets: rotation vectors (rad, world frame) from the standing
  // orientation, R^d = exp(r) R_0; zero holds the hand as it stands.
  Eigen::Vector3d lhand_rotation = Eigen::Vector3d::Zero();
  Eigen::Vector3d rhand_rotation = Eigen::Vector3d::Zero();
  bool allFinite() const {
    return com.allFinite() && lhand.allFinite() && rhand.allFinite() &&
           lhand_rotation.allFinite() && rhand_rotation.allFinite();
  }
};

// Where every bounded task stands (TaskState) and where it is told to go (TaskGoals): what
// the potentials of the energy bound are computed from.
struct TaskState {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  SE3 lhand, rhand;
  Matrix3 pelvis = Matrix3::Identity();
  Eigen::VectorXd joints;  // actuated joint angles
};
struct TaskGoals {
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Vector3d lhand = Eigen::Vector3d::Zero(), rhand = Eigen::Vector3d::Zero();
  Matrix3 lhand_orientation = Matrix3::Identity(), rhand_orientation = Matrix3::Identity();
  Matrix3 pelvis_orientation = Matrix3::Identity();
  Eigen::VectorXd posture;  // joint angles
};

// Immutable: the model, the parameters and the references taken from the initial state (hand
// and pelvis orientations, the posture).
struct Controller {
  Controller(const Plant& plant, const ControllerParameters& parameters,
             const Eigen::VectorXd& initial_state);
  const Plant& plant;
  ControllerParameters params;
  int lhand_frame, rhand_frame, root_frame;
  Matrix3 lhand_orientation, rhand_orientation, pelvis_orientation;  // world, held
  Eigen::VectorXd posture;                                           // initial joint angles
  JointPostureGains posture_gains;
  ControllerTargets initial_targets;  // the initial CoM and hand positions: standing still
};

// R^d = exp(r) R_0 (exactly R_0 for r = 0).
Matrix3 rotatedOrientation(const Eigen::Vector3d& rotation, const Matrix3& standing);

// The orientation errors log(R^d R^T) (world rotation vectors) of the hands and the waist:
// computed once a period, for the potentials and for the tasks' moments.
struct TaskRotationErrors {
  Eigen::Vector3d lhand, rhand, waist;
};
TaskRotationErrors rotationErrors(const TaskState& state, const TaskGoals& goals);

// The bounded tasks' potentials (docs/energy_bound.md, EB-1 to EB-3) and admissible maxima:
// 1/2 k |X^d - X|^2 for positions, 1/2 k theta^2 with theta = |log(R^d R^T)| for orientations
// (`rotation`, from these state and goals), 1/2 e^T K_posture e for the posture.
TaskEnergies taskEnergies(const Controller& controller, const TaskState& state,
                          const TaskGoals& goals, const TaskRotationErrors& rotation);

// The tasks' state from kinematics already computed in `data` (forwardKinematics and
// updateFramePlacements at q, and the CoM).
void fillTaskState(const Controller& controller, const Data& data,
                   const Eigen::Ref<const Eigen::VectorXd>& q, TaskState& state);

// QP variable blocks, in order (eq. 2), after the 39 actuated gravity entries are eliminated.
struct QpLayout {
  static constexpr int kCom = 0, kLhand = 3, kRhand = 9, kWaist = 15, kContacts = 18, kGravity = 42,
                       kSize = 48;
  static constexpr int kEqualities = 6, kFrictionFaces = 4 * kSoleContactCount;
};

struct ControllerOutput {
  explicit ControllerOutput(int n_actuated)
      : tau(Eigen::VectorXd::Zero(n_actuated)),
        posture_reference(Eigen::VectorXd::Zero(n_actuated)) {}
  Eigen::VectorXd tau;
  Eigen::VectorXd posture_reference;  // the posture spring's reference after the shrink
  MotionConstraintResult constraint;
  Eigen::Vector3d lhand_constrained = Eigen::Vector3d::Zero(),
                  rhand_constrained = Eigen::Vector3d::Zero();
  // Every task's target after the shrink (the hands' positions above, the posture's
  // reference below): what the tasks pull toward over the period.
  Eigen::Vector3d com_constrained = Eigen::Vector3d::Zero();
  Matrix3 lhand_orientation_constrained = Matrix3::Identity(),
          rhand_orientation_constrained = Matrix3::Identity(),
          pelvis_orientation_constrained = Matrix3::Identity();
  double waist_angle = 0.0;  // |log(R_pelvis^d R_pelvis^T)|, rad: the trunk's lean from upright
  Eigen::Vector3d lhand = Eigen::Vector3d::Zero(),
                  rhand = Eigen::Vector3d::Zero();  // positions now
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero();
  double kinetic_energy = 0.0;
  // Optimal task wrenches and contact forces of the QP (contact: the VH's force ON the ground).
  Eigen::Vector3d com_force = Eigen::Vector3d::Zero();
  Vector6 lhand_wrench = Vector6::Zero(), rhand_wrench = Vector6::Zero();
  std::array<Eigen::Vector3d, kSoleContactCount> contact_forces{};
  QpResult qp;
  bool fallback = false;  // the QP failed: gravity compensation with the last feasible forces
  bool relaxed = false;   // the VH has fallen: joint damping only (relax_when_fallen)
};

// The goals the tasks pulled toward over the period that `out` started: its shrunk targets.
void fillHeldGoals(const ControllerOutput& out, TaskGoals& goals);

// The storage of every bounded level (the last one's Theta, EB-6) at `state`, with `goals`:
// E + the potentials of every task on a level >= 1.
double boundedStorage(const Controller& controller, double kinetic_energy, const TaskState& state,
                      const TaskGoals& goals);

// Wall time spent in each part of computeControl, summed over calls (for the benchmark).
struct ControllerTimings {
  double kinematics = 0.0;  // energies, gravity, CoM and frame Jacobians
  double constraint = 0.0;  // task wrenches and the motion constraint
  double qp = 0.0;          // filling and solving the QP
  double torques = 0.0;     // eq. 5 and the posture
  long calls = 0;
};

// Every buffer of one controller, allocated once.
struct ControllerData {
  explicit ControllerData(const Controller& controller);
  Data dyn;
  Eigen::VectorXd q, v;
  Matrix6x J_lhand, J_rhand, J_root;
  std::array<Matrix6x, kSoleContactCount> J_contacts;
  LeastDistanceQpSolver qp;     // with qp.workingSet(), the active-set engine's warm start
  Eigen::VectorXd y;            // the scaled QP solution, SLSQP's next warm start
  Eigen::VectorXd y_feasible;   // the last solution that passed the KKT check
  Eigen::VectorXd generalized;  // nv
  Eigen::VectorXd external;     // nv: the interaction wrenches' generalized force (feedforward)
  Eigen::VectorXd posture_torque;
  ControllerTimings timings;
  TaskState task_state;  // the bounded tasks now, and their goals (joint vectors sized once)
  TaskGoals task_goals;
  ControllerParameters qp_constants_of;  // the parameters the QP's constant parts were filled for
};

// Unit inward normals of the 4 faces of the linearized friction cone of f (ground on the VH):
// n . f >= 0 keeps f inside, with edges at +-mu around the normal (eq. 2c). The QP asks
// n . f >= contact_margin of each.
std::array<Eigen::Vector3d, 4> frictionFaceNormals(double mu);

// One control period at plant state y (the plant's layout). Never throws for numerical
// trouble: a failed QP is reported in out.qp and out.fallback, and the torques stay finite.
// `fallen`: the VH has fallen (BalanceMonitor); with relax_when_fallen the controller then only
// damps the joints (out.relaxed, out.qp.status kNotRun). `interaction`: a partner's wrenches
// held over the coming step, compensated when params.interaction_feedforward is on.
void computeControl(const Controller& controller, ControllerData& data,
                    const Eigen::Ref<const Eigen::VectorXd>& y, const ControllerTargets& targets,
                    bool constraint_enabled, bool fallen, const InteractionWrenches& interaction,
                    ControllerOutput& out);

}  // namespace vh
