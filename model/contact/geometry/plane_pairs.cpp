// Body shapes against a plane: the signed distance of a point is linear, so a shape's closest
// points are its lowest support points (the sphere's bottom, a capsule end, a box vertex).
#include <Eigen/Geometry>

#include "contact/geometry/narrow_phase.hpp"

namespace vh {

namespace {

// The candidate of the ball (center, radius) against the plane.
ContactCandidate ballPlane(const Eigen::Vector3d& center, double radius, const Plane& p) {
  const double height = p.normal.dot(center) - p.offset;
  ContactCandidate c;
  c.distance = height - radius;
  c.normal = p.normal;
  c.on_body = center - radius * p.normal;
  c.on_surface = center - height * p.normal;
  return c;
}

}  // namespace

void spherePlane(const Sphere& s, const Plane& p, Contacts& out) {
  out.clear();
  out.add(ballPlane(s.center, s.radius, p));
}

void capsulePlane(const Capsule& c, const Plane& p, const GeometryTolerances& tol, Contacts& out) {
  out.clear();
  const ContactCandidate ca = ballPlane(c.a, c.radius, p);
  const ContactCandidate cb = ballPlane(c.b, c.radius, p);
  const ContactCandidate& low = ca.distance <= cb.distance ? ca : cb;
  const ContactCandidate& high = ca.distance <= cb.distance ? cb : ca;
  out.add(low);
  if (c.a == c.b) return;  // a sphere: one point
  if (high.distance <= low.distance + tol.flat || high.distance <= 0.0) out.add(high);
}

void boxPlane(const Box& b, const Plane& p, const GeometryTolerances& tol, Contacts& out) {
  out.clear();
  std::array<Eigen::Vector3d, 8> vertices;
  std::array<double, 8> heights{};
  double lowest = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
    const auto i = static_cast<std::size_t>(k);
    vertices[i] = b.center + b.rotation * corner.cwiseProduct(b.half_extents);
    heights[i] = p.normal.dot(vertices[i]) - p.offset;
    if (k == 0 || heights[i] < lowest) lowest = heights[i];
  }
  for (std::size_t i = 0; i < 8; ++i) {
    if (heights[i] > lowest + tol.flat && heights[i] > 0.0) continue;
    ContactCandidate c;
    c.distance = heights[i];
    c.normal = p.normal;
    c.on_body = vertices[i];
    c.on_surface = vertices[i] - heights[i] * p.normal;
    out.add(c);
  }
}

}  // namespace vh
