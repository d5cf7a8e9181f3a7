// The interaction ports, a co-simulation partner's connection to the body: wrenches in (at the
// hands' frames and the root frame, world axes, held over each communication step and felt by
// the plant continuously over it) and motion out (the same frames' positions, orientations and
// velocities), with the port work and the switch that lets the controller compensate the held
// wrenches. No motion output depends directly on a wrench input (Feedthrough::kNone): the
// wrenches act through the plant's integration, so a master coupling the body to a partner sees
// no algebraic loop.
#include <string>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {
namespace {

constexpr const char* kVelocity[3] = {"vx", "vy", "vz"};
constexpr const char* kAngularVelocity[3] = {"wx", "wy", "wz"};

// The ranges: 500 N on each hand is a strong pull (two such lift the 70 kg body off the
// ground), 100 N m on a hand is past any wrist's strength, and 1 kN on the pelvis for 0.1 s is
// a shove no one stands (push recovery ends near 30 N s). Larger forces only fling the body:
// a tumbling body costs the integrator 10 to 30 times a standing one, so the ranges also bound
// the work of a step.
constexpr double kHandForceMax = 500.0, kHandMomentMax = 100.0, kPelvisForceMax = 1000.0;

void addHandWrenchInputs(Builder& b, const char* hand, const char* side, RealRef wrench) {
  for (int i = 0; i < 3; ++i)
    b.input(std::string("interaction.") + hand + ".force." + kAxes[i], -kHandForceMax,
            kHandForceMax, wrench, i,
            std::string("Force of a partner on the ") + side +
                " hand, at its frame's origin (the hand task's point), world axes, held over the "
                "communication step",
            "N");
  for (int i = 0; i < 3; ++i)
    b.input(std::string("interaction.") + hand + ".moment." + kAxes[i], -kHandMomentMax,
            kHandMomentMax, wrench, 3 + i,
            std::string("Moment of a partner on the ") + side +
                " hand, world axes, held over the communication step",
            "N.m");
}

// A frame's motion: velocity of its origin, orientation (rotation vector) and angular velocity.
void addHandMotionOutputs(Builder& b, const char* hand, const char* side, Getter velocity,
                          Getter rotation, Getter angular_velocity) {
  const std::string what = std::string(side) + " hand frame";
  b.vector3(hand, "m/s", FT::kNone, velocity, "Velocity of the " + what + "'s origin, world axes",
            kVelocity);
  b.vector3(std::string(hand) + ".rotation", "rad", FT::kNone, rotation,
            "Orientation of the " + what +
                " in world axes as a rotation vector r, R = exp([r]x), |r| <= pi (absolute; the "
                "orientation target is relative: R^d = exp(target) R_0, R_0 the standing one)");
  b.vector3(hand, "rad/s", FT::kNone, angular_velocity,
            "Angular velocity of the " + what + ", world axes", kAngularVelocity);
}

}  // namespace

void addInteractionPorts(Builder& b) {
  b.add("interaction.feedforward", VariableType::kBoolean, Causality::kParameter,
        Variability::kTunable,
        "Take the interaction wrenches held over the coming step as known external wrenches: "
        "they enter the QP's root equilibrium (eq. 2b) and the torques (eq. 5), so a held load "
        "is compensated in the period it arrives, not only through the tasks' errors")
      .boolean = [](F& f, int) -> bool& { return f.settings.control.interaction_feedforward; };
  addHandWrenchInputs(b, "lhand", "left",
                      [](F& f, int k) -> double& { return f.inputs.interaction.lhand[k]; });
  addHandWrenchInputs(b, "rhand", "right",
                      [](F& f, int k) -> double& { return f.inputs.interaction.rhand[k]; });
  for (int i = 0; i < 3; ++i)
    b.input(
        std::string("interaction.pelvis.force.") + kAxes[i], -kPelvisForceMax, kPelvisForceMax,
        [](F& f, int k) -> double& { return f.inputs.interaction.pelvis_force[k]; }, i,
        "Force of a partner on the pelvis, at the root frame's origin, world axes, held over the "
        "communication step (a push)",
        "N");

  addHandMotionOutputs(
      b, "lhand", "left", [](O o, int i) { return o.plant.lhand_motion.velocity[i]; },
      [](O o, int i) { return o.plant.lhand_motion.rotation[i]; },
      [](O o, int i) { return o.plant.lhand_motion.angular_velocity[i]; });
  addHandMotionOutputs(
      b, "rhand", "right", [](O o, int i) { return o.plant.rhand_motion.velocity[i]; },
      [](O o, int i) { return o.plant.rhand_motion.rotation[i]; },
      [](O o, int i) { return o.plant.rhand_motion.angular_velocity[i]; });
  b.vector3(
      "pelvis", "m", FT::kNone, [](O o, int i) { return o.plant.pelvis_motion.position[i]; },
      "Position of the root frame's origin (the pelvis), where interaction.pelvis.force acts");
  b.vector3(
      "pelvis", "m/s", FT::kNone, [](O o, int i) { return o.plant.pelvis_motion.velocity[i]; },
      "Velocity of the root frame's origin, world axes", kVelocity);
  b.real(
      "energy.port_work", "J", FT::kNone, [](O o, int) { return o.plant.port_work; },
      "Work of every interaction input on the body since the start: the integral of F.v + M.w "
      "at the hands and F.v at the pelvis; (E + V)(t) - (E + V)(0) - actuator, contact, stop and "
      "port work = energy.balance_error");
}

}  // namespace vh::fmu::table
