// Forward kinematics: placements and velocities of every body and frame.
#pragma once

#include <Eigen/Core>

#include "multibody/data.hpp"
#include "multibody/model.hpp"

namespace vh {

using ConfigRef = Eigen::Ref<const Eigen::VectorXd>;

// parent_M_body of one joint at configuration q.
SE3 jointTransform(const Model& model, int body, const ConfigRef& q);

// data.liMi, data.oMi.
void forwardKinematics(const Model& model, Data& data, const ConfigRef& q);
// ... and data.v, the body velocities in the body frames.
void forwardKinematics(const Model& model, Data& data, const ConfigRef& q, const ConfigRef& v);

// data.oMf from data.oMi (after forwardKinematics).
void updateFramePlacements(const Model& model, Data& data);

// The frame's velocity [linear; angular] in world axes at the frame origin (Pinocchio's
// LOCAL_WORLD_ALIGNED), after forwardKinematics with v.
Vector6 frameVelocity(const Model& model, const Data& data, int frame);

}  // namespace vh
