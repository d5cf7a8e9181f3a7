// The initial posture of the scenarios: upright, knees and elbows slightly bent.
#pragma once

#include <Eigen/Core>

#include "multibody/model.hpp"

namespace vh {

// Knees 0.1 rad flexed, ankles 0.09 rad dorsiflexed and hips 0.01 rad flexed (soles flat, trunk
// upright, CoM over the middle of the feet), elbows 0.15 rad flexed; every other joint at zero.
// Straight knees and elbows would sit exactly on their URDF limits, where the joint stops engage
// and release with every tiny motion.
Eigen::VectorXd standingPosture(const Model& model);

}  // namespace vh
