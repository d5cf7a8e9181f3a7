// The initial posture of the scenarios: upright, knees and elbows slightly bent.
#pragma once

#include <Eigen/Core>

#include "multibody/model.hpp"

namespace vh {

// Where the arms start.
enum class StartPose {
  kArmsDown,  // the paper's scenarios: arms hanging, hands beside the hips
  // Forearms forward, hands in front of the pelvis at belly height (for this body 0.36 m ahead of
  // the root, 0.14 m above it, 0.36 m apart): the pose that holds a box in both hands.
  kHolding,
};

// Knees 0.1 rad flexed, ankles 0.09 rad dorsiflexed and hips 0.01 rad flexed (soles flat, trunk
// upright, CoM over the middle of the feet), elbows 0.15 rad flexed; every other joint at zero.
// Straight knees and elbows would sit exactly on their URDF limits, where the joint stops engage
// and release with every tiny motion. kHolding: shoulders 0.2 rad and elbows 1.1 rad flexed.
Eigen::VectorXd standingPosture(const Model& model, StartPose pose = StartPose::kArmsDown);

}  // namespace vh
