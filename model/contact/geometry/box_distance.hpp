// Closest points between a point or a segment and an axis-aligned box centred at the origin (a
// box's own frame): the exact building blocks of the sphere-, capsule- and box-box pairs.
#pragma once

#include <Eigen/Core>

namespace vh {

struct SegmentBoxClosest {
  double t = 0.0;  // on the segment p + t d, t in [0, 1]
  Eigen::Vector3d on_segment = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_box = Eigen::Vector3d::Zero();  // the box point nearest on_segment
  double squared_distance = 0.0;                     // 0: the segment meets the box
};

// The point of the box [-half, half] nearest x.
inline Eigen::Vector3d closestPointOnBox(const Eigen::Vector3d& x, const Eigen::Vector3d& half) {
  return x.cwiseMax(-half).cwiseMin(half);
}

// The segment's point nearest the box, and the box's point nearest it. Exact: the squared
// distance to the box is a convex piecewise quadratic along the segment, with breaks where a
// coordinate crosses a face plane, so each piece's minimum is closed-form.
SegmentBoxClosest closestSegmentBox(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                                    const Eigen::Vector3d& half);

// The part [t0, t1] of the segment p + t d, t in [0, 1], within the slabs |x_i| <= half_i of
// the axes i with use_axis[i]; false when none is.
bool clipSegmentToSlabs(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                        const Eigen::Vector3d& half, const bool use_axis[3], double& t0,
                        double& t1);

}  // namespace vh
