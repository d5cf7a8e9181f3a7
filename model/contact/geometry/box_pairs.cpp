// Spheres and capsules against a fixed box, computed in the box's frame.
#include <cmath>

#include "contact/geometry/box_distance.hpp"
#include "contact/geometry/narrow_phase.hpp"

namespace vh {

namespace {

// A face of the box: its axis and side (+1 or -1).
struct Face {
  int axis = 0;
  double side = 1.0;
};

// The candidate of the ball (centre x in the box frame, radius) against the plane of face f,
// in world.
ContactCandidate faceCandidate(const Box& box, const Eigen::Vector3d& x, double radius,
                               const Face& f) {
  const int i = f.axis;
  const Eigen::Vector3d n_local = f.side * Eigen::Vector3d::Unit(i);
  Eigen::Vector3d on_face = x;
  on_face[i] = f.side * box.half_extents[i];
  ContactCandidate c;
  c.distance = f.side * x[i] - box.half_extents[i] - radius;
  c.normal = box.rotation * n_local;
  c.on_body = box.center + box.rotation * (x - radius * n_local);
  c.on_surface = box.center + box.rotation * on_face;
  return c;
}

// The two ends of the part of the segment p + t d over the face (its slabs along the face's
// two other axes): [t0, t1], false when none is over it.
bool partOverFace(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Box& box, const Face& f,
                  double& t0, double& t1) {
  bool lateral[3] = {true, true, true};
  lateral[f.axis] = false;
  return clipSegmentToSlabs(p, d, box.half_extents, lateral, t0, t1);
}

}  // namespace

void sphereBox(const Sphere& s, const Box& box, Contacts& out) {
  out.clear();
  const Eigen::Vector3d x = box.rotation.transpose() * (s.center - box.center);
  const Eigen::Vector3d q = closestPointOnBox(x, box.half_extents);
  const double squared = (x - q).squaredNorm();
  if (squared > 0.0) {
    const double distance = std::sqrt(squared);
    const Eigen::Vector3d n_local = (x - q) / distance;
    ContactCandidate c;
    c.distance = distance - s.radius;
    c.normal = box.rotation * n_local;
    c.on_surface = box.center + box.rotation * q;
    c.on_body = s.center - s.radius * c.normal;
    out.add(c);
    return;
  }
  // The centre is inside: out through the nearest face.
  Face best;
  double least = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double travel = box.half_extents[i] - std::abs(x[i]);
    if (i == 0 || travel < least) {
      least = travel;
      best = {i, x[i] >= 0.0 ? 1.0 : -1.0};
    }
  }
  out.add(faceCandidate(box, x, s.radius, best));
}

void capsuleBox(const Capsule& cap, const Box& box, const GeometryTolerances& tol, Contacts& out) {
  out.clear();
  const Eigen::Vector3d p = box.rotation.transpose() * (cap.a - box.center);
  const Eigen::Vector3d d = box.rotation.transpose() * (cap.b - cap.a);
  const Eigen::Vector3d& h = box.half_extents;
  const SegmentBoxClosest closest = closestSegmentBox(p, d, h);

  if (closest.squared_distance > 0.0) {
    // The segment misses the box: its closest points, exact.
    const double distance = std::sqrt(closest.squared_distance);
    const Eigen::Vector3d n_local = (closest.on_segment - closest.on_box) / distance;
    ContactCandidate c;
    c.distance = distance - cap.radius;
    c.normal = box.rotation * n_local;
    c.on_surface = box.center + box.rotation * closest.on_box;
    c.on_body = box.center + box.rotation * closest.on_segment - cap.radius * c.normal;
    out.add(c);
    // Over a face's interior (one coordinate outside its slab): the far end of the part over
    // that face is a contact too when the capsule lies flat on it.
    int outside = 0;
    Face f;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(closest.on_segment[i]) > h[i]) {
        ++outside;
        f = {i, closest.on_segment[i] > 0.0 ? 1.0 : -1.0};
      }
    }
    double t0, t1;
    if (outside != 1 || !partOverFace(p, d, box, f, t0, t1)) return;
    const double t_far = std::abs(t0 - closest.t) > std::abs(t1 - closest.t) ? t0 : t1;
    if (std::abs(t_far - closest.t) * d.norm() <= 1e-12 * (1.0 + h.norm())) return;
    const ContactCandidate far = faceCandidate(box, p + t_far * d, cap.radius, f);
    if (far.distance <= c.distance + tol.flat || far.distance <= 0.0) out.add(far);
    return;
  }

  // The segment meets the box: out through the face that needs the least travel of the whole
  // capsule (the separating-axis depth over the box's face normals).
  Face best;
  double least = 0.0;
  for (int i = 0; i < 3; ++i) {
    for (double side : {-1.0, 1.0}) {
      const double lowest = std::min(side * p[i], side * (p[i] + d[i]));
      const double travel = h[i] + cap.radius - lowest;
      if ((i == 0 && side < 0.0) || travel < least) {
        least = travel;
        best = {i, side};
      }
    }
  }
  double t0, t1;
  if (!partOverFace(p, d, box, best, t0, t1)) return;  // unreachable: the segment meets the box
  const ContactCandidate c0 = faceCandidate(box, p + t0 * d, cap.radius, best);
  const ContactCandidate c1 = faceCandidate(box, p + t1 * d, cap.radius, best);
  const ContactCandidate& low = c0.distance <= c1.distance ? c0 : c1;
  const ContactCandidate& high = c0.distance <= c1.distance ? c1 : c0;
  out.add(low);
  if ((t1 - t0) * d.norm() > 1e-12 * (1.0 + h.norm()) &&
      (high.distance <= low.distance + tol.flat || high.distance <= 0.0)) {
    out.add(high);
  }
}

}  // namespace vh
