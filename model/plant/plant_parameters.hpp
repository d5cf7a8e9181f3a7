// Parameters of the plant: the body on the ground, with its contacts and joint stops.
#pragma once

#include <Eigen/Core>

#include "contact/contact_parameters.hpp"

namespace vh {

// One-sided spring-damper at each URDF joint limit. Ours: 500 N m/rad makes a 0.1 rad
// overshoot cost 50 N m, well above the posture torques; the damping fades in over the first
// damping_depth of penetration so that the stop torque is continuous.
struct JointStopParameters {
  double stiffness = 500.0;     // N m / rad
  double damping = 5.0;         // N m s / rad
  double damping_depth = 0.01;  // rad
};

struct PlantParameters {
  ContactParameters contact;
  JointStopParameters stops;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};
  // Fallen when the pelvis is below this height (standing: 0.93 m; a deep crouch: ~0.6 m).
  double fall_pelvis_height = 0.45;  // m
};

}  // namespace vh
