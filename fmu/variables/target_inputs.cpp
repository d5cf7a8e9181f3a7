// The inputs, held over each communication step: the CoM and hand targets (the hands' positions
// and orientations) in the world frame, and the switch of the motion constraint that shrinks them.
#include <cmath>
#include <string>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addTargetInputs(Builder& b) {
  for (int i = 0; i < 3; ++i)
    b.input(
        std::string("target.com.") + kAxes[i], i < 2 ? -1.0 : 0.3, i < 2 ? 1.0 : 1.5,
        [](F& f, int k) -> double& { return f.inputs.targets.com[k]; }, i,
        "CoM target (high priority task), world frame; within 1 m of the feet horizontally, "
        "0.3 m (a deep squat) to 1.5 m high");
  for (int i = 0; i < 3; ++i)
    b.input(
        std::string("target.lhand.") + kAxes[i], i < 2 ? -3.0 : -0.5, 3.0,
        [](F& f, int k) -> double& { return f.inputs.targets.lhand[k]; }, i,
        "Left hand target (low priority task), world frame; within 3 m of the feet horizontally "
        "(the paper's out-of-reach targets are 2 m away), -0.5 to 3 m high");
  for (int i = 0; i < 3; ++i)
    b.input(
        std::string("target.rhand.") + kAxes[i], i < 2 ? -3.0 : -0.5, 3.0,
        [](F& f, int k) -> double& { return f.inputs.targets.rhand[k]; }, i,
        "Right hand target (low priority task), world frame; within 3 m of the feet "
        "horizontally, -0.5 to 3 m high");
  for (const char* hand : {"lhand", "rhand"}) {
    const bool left = hand[0] == 'l';
    for (int i = 0; i < 3; ++i)
      b.input(
          std::string("target.") + hand + ".rotation." + kAxes[i], -EIGEN_PI, EIGEN_PI,
          left ? [](F& f, int k) -> double& { return f.inputs.targets.lhand_rotation[k]; }
               : [](F& f, int k) -> double& { return f.inputs.targets.rhand_rotation[k]; },
          i,
          std::string(left ? "Left" : "Right") +
              " hand orientation target: rotation vector from the standing orientation, world "
              "frame (R^d = exp(r) R_0; 0 holds the hand as it stands); each component within "
              "+-pi",
          "rad");
  }
  b.add("constraint.enabled", VariableType::kBoolean, Causality::kInput, Variability::kDiscrete,
        "Energy-based motion constraint on the low-priority targets (eq. 13-17)")
      .boolean = [](F& f, int) -> bool& { return f.inputs.constraint_enabled; };
}

}  // namespace vh::fmu::table
