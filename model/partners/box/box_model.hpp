// A rigid box carried in both hands: the physics of the Box FMU (fmu/box/), free of any FMI type.
//
// The box is a uniform cuboid (6 DoF) under gravity, held by two grips. Grip i (0 left, 1 right)
// joins the hand frame (position p_h, orientation R_h, held velocities v_h, w_h) to the box's
// handle point h_i = p + R c_i (c_i fixed in the box frame) and to the handle's orientation
// R R_i (R_i fixed):
//   force on the box at the handle   F_i = k (p_h - h_i) + c (v_h - v_handle)
//   moment on the box                M_i = k_rot e_i + c_rot (w_h - w),  e_i = log(R_h R_iᵀ Rᵀ)
// (e_i: the world rotation vector that takes the handle's orientation to the hand's, |e_i| ≤ π).
// The hand gets -F_i at the hand point and -M_i. The spring energy ½ k |p_h - h_i|² + ½ k_rot
// |e_i|² is the exact potential of these springs (d|e|²/2 = e · δφ for a world rotation δφ of
// either end), so (K + V + S)(t) - (K + V + S)(0) + dissipated - port work = 0 up to the
// integrator's error.
//
// Within one communication step the hand inputs are held and the hand pose is extrapolated from
// them: p_h(t) = p_h(t0) + v_h (t - t0), R_h(t) = exp((t - t0) [w_h]x) R_h(t0). So v_h and w_h
// are the exact rates of the spring ends, and the port work ∫ Σ F_i·v_h + M_i·w_h dt is the work
// done on the springs. When the master's next inputs put a hand elsewhere than that
// extrapolation, the spring energy jumps; the jump is counted as input jump work (zero when the
// inputs continue the held velocities), so that the balance closes in every case.
//
// Integration: classic RK4 with equal substeps of at most max_substep, shorter if the box's
// fastest mode needs it (substepFor; deterministic: same inputs, same bits); the quaternion is
// normalized after each substep.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vh::box {

struct BoxParameters {
  double mass = 5.0;                                      // kg; 0: no box (no wrench at all)
  Eigen::Vector3d size = Eigen::Vector3d(0.3, 0.4, 0.3);  // m, along the box's x, y, z
  double stiffness = 5000.0;                              // N/m, each grip
  double damping = 50.0;                                  // N.s/m
  double stiffness_rot = 50.0;                            // N.m/rad
  double damping_rot = 1.0;                               // N.m.s/rad
  double gravity = 9.81;                                  // m/s², along -z
  double max_substep = 2.5e-4;                            // s
};

// One hand as the body reports it (world axes, the hand frame's origin).
struct HandInput {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();  // rotation vector: R = exp([r]x)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();
};
using Hands = std::array<HandInput, 2>;  // left, right

// A wrench in world axes at a point: [force; moment].
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

struct BoxEnergies {
  double kinetic = 0, potential = 0, spring = 0, dissipated = 0, port_work = 0;
  double input_jump_work = 0, balance_error = 0;
};

// The rotation vector of R (|r| ≤ π) and the rotation of a rotation vector.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& R);
Eigen::Matrix3d rotationOf(const Eigen::Vector3d& r);

// The RK4 substep for these parameters and hands: max_substep, or shorter if the box's fastest
// mode (or damping rate) lambda needs it, so that lambda h <= kSubstepResolution. Never below
// kMinSubstep when stepping; substepProblem says why (naming the parameters) if it would have
// to be, empty if not. Mass 0 (no box) always passes.
inline constexpr double kSubstepResolution = 0.3, kMinSubstep = 1e-6;
double substepFor(const BoxParameters& parameters, const Hands& hands);
std::string substepProblem(const BoxParameters& parameters, const Hands& hands);

class BoxSimulation {
 public:
  explicit BoxSimulation(const BoxParameters& parameters);

  // The box at rest in the hands at t = 0: its frame has z up and y along the hands' line
  // projected horizontal (world y if the hands are one above the other), the handles are where
  // the hands are, and the box hangs below them by the springs' stretch under half the weight
  // each, m g / (2 k). The hands' orientations relative to the box are the rotational springs'
  // rest. Velocity: the mean of the hands'.
  void initialize(const Hands& hands);
  // From time() by dt > 0 with the hands held at `hands` (their pose at time()).
  void advance(double dt, const Hands& hands);

  // The grips' damping from now on (it stores no energy: the balance holds across the change).
  void setDamping(double damping, double damping_rot) {
    parameters_.damping = damping;
    parameters_.damping_rot = damping_rot;
  }

  // The grip wrench ON hand i at the hand point, for the hands' current inputs.
  Wrench wrenchOnHand(int i, const Hands& hands) const;
  BoxEnergies energies(const Hands& hands) const;

  double time() const { return time_; }
  const Eigen::Vector3d& position() const { return position_; }
  Eigen::Matrix3d rotation() const { return orientation_.toRotationMatrix(); }
  const Eigen::Vector3d& velocity() const { return velocity_; }
  const Eigen::Vector3d& angularVelocity() const { return angular_velocity_; }
  bool finite() const;
  double sag() const;  // m g / (2 k)
  const BoxParameters& parameters() const { return parameters_; }

  // Every field of the simulation's memory, for the FMU state (SnapshotWriter / Reader).
  template <class Archive>
  void visit(Archive& a) {
    a("box.time", time_);
    a("box.position", position_);
    a("box.orientation", orientation_.coeffs());
    a("box.velocity", velocity_);
    a("box.angular_velocity", angular_velocity_);
    a("box.dissipated", dissipated_);
    a("box.port_work", port_work_);
    a("box.jump_work", jump_work_);
    a("box.energy0", energy0_);
    a("box.handle_left", handle_[0]);
    a("box.handle_right", handle_[1]);
    a("box.rest_left", rest_[0]);
    a("box.rest_right", rest_[1]);
    a("box.hand_end_position_left", hand_end_position_[0]);
    a("box.hand_end_position_right", hand_end_position_[1]);
    a("box.hand_end_rotation_left", hand_end_rotation_[0]);
    a("box.hand_end_rotation_right", hand_end_rotation_[1]);
  }

 private:
  using State = Eigen::Matrix<double, 15, 1>;  // p, q (x y z w), v, w, dissipated, port work
  struct HeldHand {
    Eigen::Vector3d position, velocity, angular_velocity;
    Eigen::Matrix3d rotation;
  };
  // Hand i, s seconds after the step's start.
  static HeldHand handAt(const HandInput& hand, double s);
  // Spring energy of both grips for hands at these poses and the box at (p, R).
  double springEnergy(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                      const std::array<Eigen::Vector3d, 2>& hand_p,
                      const std::array<Eigen::Matrix3d, 2>& hand_R) const;
  State derivative(const State& x, const std::array<HeldHand, 2>& hands) const;
  // Grip i's wrench on the box (at the handle, world axes) and its dissipation rate.
  Wrench gripOnBox(int i, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                   const Eigen::Vector3d& v, const Eigen::Vector3d& w, const HeldHand& hand,
                   double* dissipation) const;
  double kineticEnergy() const;
  State pack() const;
  void unpack(const State& x);

  BoxParameters parameters_;
  Eigen::Matrix3d inertia_body_ = Eigen::Matrix3d::Zero();  // about the centre, box axes
  double time_ = 0.0;
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_ = Eigen::Vector3d::Zero();  // world axes
  double dissipated_ = 0.0, port_work_ = 0.0, jump_work_ = 0.0, energy0_ = 0.0;
  std::array<Eigen::Vector3d, 2> handle_{};  // handle points, box frame
  std::array<Eigen::Matrix3d, 2> rest_{};    // hand orientations at rest, box frame
  // Where the previous step left the hands (extrapolated): a new input elsewhere is a jump.
  std::array<Eigen::Vector3d, 2> hand_end_position_{};
  std::array<Eigen::Matrix3d, 2> hand_end_rotation_{};
};

}  // namespace vh::box
