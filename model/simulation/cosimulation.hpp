// The simulation core behind the FMU (and any other co-simulation interface): the virtual human
// in closed loop, advanced to arbitrary communication points with inputs held over each step.
// No FMI type appears here: the FMI 2.0 layer in fmu/ maps variables onto this class.
#pragma once

#include <memory>
#include <string>

#include "serialization/snapshot_archive.hpp"
#include "simulation/closed_loop.hpp"

namespace vh {

// Fixed when the simulation is built.
struct CoSimulationSettings {
  std::string urdf_path;
  PlantParameters plant;
  ControllerParameters control;  // the starting values; the tunable ones change later
  double rtol = plantIntegratorDefaults().rtol;  // CVODE, relative
  // CVODE, absolute for positions (velocities get 100 atol; joints scaled by their inertia)
  double atol = plantIntegratorDefaults().atol;
  // CVODE steps allowed per call (a control period or less): a period that needs more fails,
  // which bounds the work of any step.
  int max_steps = static_cast<int>(plantIntegratorDefaults().max_steps);
};

struct CoSimulationInputs {
  ControllerTargets targets;
  bool constraint_enabled = true;
  // A partner's wrenches, held over each communication step (not only at control instants).
  InteractionWrenches interaction;
  // The inputs the controller reads at a control instant (the interaction only with
  // feedforward, see CoSimulation::setInputs).
  bool sameTaskInputs(const CoSimulationInputs& o) const {
    return targets.com == o.targets.com && targets.lhand == o.targets.lhand &&
           targets.rhand == o.targets.rhand && targets.lhand_rotation == o.targets.lhand_rotation &&
           targets.rhand_rotation == o.targets.rhand_rotation &&
           constraint_enabled == o.constraint_enabled;
  }
  bool operator==(const CoSimulationInputs& o) const {
    return sameTaskInputs(o) && interaction == o.interaction;
  }
};

// A frame's motion in world axes: its origin's position and velocity, its orientation as a
// rotation vector (R = exp([r]x), |r| <= pi) and its angular velocity.
struct FrameMotion {
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero(), angular_velocity = Eigen::Vector3d::Zero();
};

// The plant's quantities at the current time (the controller's are held in lastControl()).
struct CoSimulationOutputs {
  Eigen::Vector3d com = Eigen::Vector3d::Zero(), com_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d lhand = Eigen::Vector3d::Zero(), rhand = Eigen::Vector3d::Zero();
  // The interaction ports' points: the hand frames and the root frame (the pelvis).
  FrameMotion lhand_motion, rhand_motion, pelvis_motion;
  double port_work = 0.0;     // the interaction wrenches' work since the start
  double com_distance = 0.0;  // |com - target.com|
  bool com_in_domain = true;  // com_distance <= domain radius
  double kinetic_energy = 0.0;
  double balance_error = 0.0;
  Eigen::VectorXd q, v;  // q with the quaternion normalized
  std::array<double, kSoleContactCount> normal_force{};
  double slip_max = 0.0;
  double body_load = 0.0;  // BalanceStatus, sampled at the last control instant
  int body_contacts = 0;
  double depth_max = 0.0;  // now
  bool fallen = false;
  double fall_time = -1.0;
};

class CoSimulation {
 public:
  // Loads the URDF and solves the standing equilibrium. Throws ModelError for a bad URDF and
  // std::invalid_argument for settings CVODE or the plant refuse.
  explicit CoSimulation(const CoSimulationSettings& settings);
  CoSimulation(const CoSimulation&) = delete;
  CoSimulation& operator=(const CoSimulation&) = delete;

  // Back to t = 0, standing at rest, inputs at the initial pose, starting parameters.
  void reset();

  // Inputs and tunable parameters for the control instants from now on; set at a control
  // instant, they apply to the period that starts there (direct feedthrough of the held
  // controller outputs). The period, the posture frequency and the task levels are fixed.
  void setInputs(const CoSimulationInputs& inputs);
  void setControllerParameters(const ControllerParameters& parameters);
  const CoSimulationInputs& inputs() const { return inputs_; }
  const ControllerParameters& controllerParameters() const { return parameters_; }

  // Advances to t_end (any distance: several periods, or part of one), the controller running
  // at every multiple of the period. A t_end within 1e-9 periods of a control instant is that
  // instant. On failure the time and state are those CVODE last reached.
  IntegrationStatus advanceTo(double t_end);
  double time() const { return loop_.time(); }

  // At the current time; the controller's part is computed first if a period starts now.
  const CoSimulationOutputs& outputs();
  const ControllerOutput& control();

  const CoSimulationSettings& settings() const { return settings_; }
  const Plant& plant() const { return plant_; }
  const ClosedLoop& loop() const { return loop_; }
  const ControllerTargets& initialTargets() const { return loop_.controller().initial_targets; }
  double shoulderHeight() const { return shoulder_height_; }  // standing pose
  double mass() const { return mass_; }

  // The whole memory of a run (not the settings: restore into a simulation built with the same
  // ones). Continuing after restore() gives the same results bit for bit.
  void save(SnapshotWriter& archive) const;
  void restore(SnapshotReader& archive);

 private:
  template <class Archive, class Self>
  static void visitMemory(Archive& archive, Self& self);
  void ensureControl();
  void updateOutputs();

  CoSimulationSettings settings_;
  Plant plant_;
  ClosedLoop loop_;
  Data kinematics_;
  double shoulder_height_ = 0.0, mass_ = 0.0;
  int lhand_frame_ = -1, rhand_frame_ = -1, root_frame_ = -1;
  CoSimulationInputs inputs_;
  ControllerParameters parameters_;
  bool control_stale_ = true;  // inputs or parameters changed since the period's control
  bool outputs_stale_ = true;
  CoSimulationOutputs outputs_;
};

}  // namespace vh
