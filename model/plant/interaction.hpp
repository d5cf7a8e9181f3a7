// What a co-simulation partner does to the body: wrenches at the hands and a force at the pelvis,
// held over each communication step, in world axes at the frames' origins.
#pragma once

#include <Eigen/Core>

#include "multibody/spatial.hpp"

namespace vh {

struct InteractionWrenches {
  Vector6 lhand = Vector6::Zero();  // [force (N); moment (N m)] at the left hand frame's origin
  Vector6 rhand = Vector6::Zero();  // the same at the right hand frame's origin
  Eigen::Vector3d pelvis_force = Eigen::Vector3d::Zero();  // N, at the root frame's origin

  bool isZero() const { return lhand.isZero(0.0) && rhand.isZero(0.0) && pelvis_force.isZero(0.0); }
  bool allFinite() const {
    return lhand.allFinite() && rhand.allFinite() && pelvis_force.allFinite();
  }
  bool operator==(const InteractionWrenches& o) const {
    return lhand == o.lhand && rhand == o.rhand && pelvis_force == o.pelvis_force;
  }
  bool operator!=(const InteractionWrenches& o) const { return !(*this == o); }
};

// The frames the wrenches act at, in the order of InteractionWrenches' hands.
enum InteractionHand { kLeftHand = 0, kRightHand = 1 };

}  // namespace vh
