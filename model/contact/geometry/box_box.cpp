// Box against box. Penetrating (or touching): the separating-axis test over the 15 axes (3 + 3
// face normals, 9 edge-edge cross products) gives the normal and depth of least travel; a face
// axis makes contact points by clipping the other box's most opposed face (incident) against
// this face (reference), an edge axis one point on the two crossing edges. Separated: the
// closest points are on an edge of the body box and the surface box, or on a vertex of the
// surface box and the body box, both exact through the segment-box distance.
#include <Eigen/Geometry>
#include <cmath>

#include "contact/geometry/box_distance.hpp"
#include "contact/geometry/narrow_phase.hpp"

namespace vh {

namespace {

Eigen::Vector3d vertex(const Box& b, int k) {
  const Eigen::Vector3d corner((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
  return b.center + b.rotation * corner.cwiseProduct(b.half_extents);
}

double projectedRadius(const Box& b, const Eigen::Vector3d& axis) {
  return (b.rotation.transpose() * axis).cwiseAbs().dot(b.half_extents);
}

// The separating-axis result: separation along the unit axis (pointing from surface to body),
// which kind of axis, and the box axes that made it.
struct Axis {
  double separation = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  enum Kind { kSurfaceFace, kBodyFace, kEdges } kind = kSurfaceFace;
  int body_axis = 0;
  int surface_axis = 0;
};

Axis separatingAxis(const Box& body, const Box& surface) {
  const Eigen::Vector3d t = body.center - surface.center;
  const double scale = body.half_extents.norm() + surface.half_extents.norm();
  auto separation = [&](const Eigen::Vector3d& axis) {
    return std::abs(t.dot(axis)) - projectedRadius(body, axis) - projectedRadius(surface, axis);
  };
  auto oriented = [&](const Eigen::Vector3d& axis) { return t.dot(axis) >= 0.0 ? axis : -axis; };
  Axis best;
  best.separation = -INFINITY;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d axis = surface.rotation.col(i);
    const double s = separation(axis);
    if (s > best.separation) best = {s, oriented(axis), Axis::kSurfaceFace, 0, i};
  }
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d axis = body.rotation.col(j);
    const double s = separation(axis);
    if (s > best.separation) best = {s, oriented(axis), Axis::kBodyFace, j, 0};
  }
  // An edge axis must beat the faces clearly: for boxes resting face on face the faces' axes
  // give the stable contact patch, and an edge pair nearly parallel gives a poor cross product.
  const double face_best = best.separation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d axis = surface.rotation.col(i).cross(body.rotation.col(j));
      const double length = axis.norm();
      if (length < 1e-9) continue;
      axis /= length;
      const double s = separation(axis);
      if (s > best.separation && s > face_best + 1e-9 * scale + 1e-6 * std::abs(face_best)) {
        best = {s, oriented(axis), Axis::kEdges, j, i};
      }
    }
  }
  return best;
}

// The closest points of the segments p0 + s d0 and p1 + t d1 (s, t in [0, 1]).
void closestSegmentSegment(const Eigen::Vector3d& p0, const Eigen::Vector3d& d0,
                           const Eigen::Vector3d& p1, const Eigen::Vector3d& d1,
                           Eigen::Vector3d& c0, Eigen::Vector3d& c1) {
  const Eigen::Vector3d r = p0 - p1;
  const double a = d0.squaredNorm(), e = d1.squaredNorm(), f = d1.dot(r);
  const double c = d0.dot(r), b = d0.dot(d1);
  const double denom = a * e - b * b;
  double s = denom > 1e-300 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  double t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
  c0 = p0 + s * d0;
  c1 = p1 + t * d1;
}

// The edge of box b along its axis `axis` furthest in direction dir: start and direction.
void supportEdge(const Box& b, int axis, const Eigen::Vector3d& dir, Eigen::Vector3d& start,
                 Eigen::Vector3d& direction) {
  start = b.center;
  for (int k = 0; k < 3; ++k) {
    if (k == axis) continue;
    const Eigen::Vector3d u = b.rotation.col(k);
    start += (u.dot(dir) >= 0.0 ? 1.0 : -1.0) * b.half_extents[k] * u;
  }
  start -= b.half_extents[axis] * b.rotation.col(axis);
  direction = 2.0 * b.half_extents[axis] * b.rotation.col(axis);
}

// Up to 8 points of a polygon, clipped.
struct Polygon {
  std::array<Eigen::Vector3d, 8> points;
  int size = 0;
};

// Keeps the part of poly where u . x <= limit.
void clipHalfPlane(const Polygon& poly, const Eigen::Vector3d& u, double limit, Polygon& out) {
  out.size = 0;
  for (int k = 0; k < poly.size; ++k) {
    const Eigen::Vector3d& a = poly.points[static_cast<std::size_t>(k)];
    const Eigen::Vector3d& b = poly.points[static_cast<std::size_t>((k + 1) % poly.size)];
    const double da = u.dot(a) - limit, db = u.dot(b) - limit;
    if (da <= 0.0) out.points[static_cast<std::size_t>(out.size++)] = a;
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) {
      out.points[static_cast<std::size_t>(out.size++)] = a + (da / (da - db)) * (b - a);
    }
  }
}

// Contact points of the incident box's face most opposed to the reference face (reference box
// axis, outward normal n_ref) clipped to that face; heights along n_ref, into height/points.
void clipIncidentFace(const Box& ref, int ref_axis, const Eigen::Vector3d& n_ref, const Box& inc,
                      Polygon& points, std::array<double, 8>& heights) {
  int m = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(n_ref.dot(inc.rotation.col(k))) > std::abs(n_ref.dot(inc.rotation.col(m)))) m = k;
  }
  const double side = n_ref.dot(inc.rotation.col(m)) > 0.0 ? -1.0 : 1.0;
  const int k1 = (m + 1) % 3, k2 = (m + 2) % 3;
  const Eigen::Vector3d face_center = inc.center + side * inc.half_extents[m] * inc.rotation.col(m);
  const Eigen::Vector3d u1 = inc.half_extents[k1] * inc.rotation.col(k1);
  const Eigen::Vector3d u2 = inc.half_extents[k2] * inc.rotation.col(k2);
  Polygon a, b;
  a.size = 4;
  a.points = {
      face_center + u1 + u2, face_center - u1 + u2, face_center - u1 - u2, face_center + u1 - u2,
      face_center,           face_center,           face_center,           face_center};
  // The reference face's four side planes.
  Polygon* from = &a;
  Polygon* to = &b;
  for (int k = 0; k < 3; ++k) {
    if (k == ref_axis) continue;
    const Eigen::Vector3d u = ref.rotation.col(k);
    const double c = u.dot(ref.center);
    for (double s : {1.0, -1.0}) {
      clipHalfPlane(*from, s * u, s * c + ref.half_extents[k], *to);
      std::swap(from, to);
    }
  }
  points = *from;
  const double ref_level = n_ref.dot(ref.center) + ref.half_extents[ref_axis];
  for (int k = 0; k < points.size; ++k) {
    heights[static_cast<std::size_t>(k)] =
        n_ref.dot(points.points[static_cast<std::size_t>(k)]) - ref_level;
  }
}

// Of more than 4 contact points, 4 that span the patch: the deepest, the one furthest from it,
// and the two furthest from their line on either side.
void spreadFour(const std::array<ContactCandidate, 8>& all, int n, const Eigen::Vector3d& normal,
                Contacts& out) {
  auto at = [&](int k) -> const ContactCandidate& { return all[static_cast<std::size_t>(k)]; };
  int i0 = 0;
  for (int k = 1; k < n; ++k) {
    if (at(k).distance < at(i0).distance) i0 = k;
  }
  int i1 = i0 == 0 ? 1 : 0;
  for (int k = 0; k < n; ++k) {
    if ((at(k).on_body - at(i0).on_body).squaredNorm() >
        (at(i1).on_body - at(i0).on_body).squaredNorm()) {
      i1 = k;
    }
  }
  const Eigen::Vector3d line = at(i1).on_body - at(i0).on_body;
  int i2 = -1, i3 = -1;
  double most = 0.0, least = 0.0;
  for (int k = 0; k < n; ++k) {
    if (k == i0 || k == i1) continue;
    const double area = normal.dot(line.cross(at(k).on_body - at(i0).on_body));
    if (i2 < 0 || area > most) most = area, i2 = k;
    if (i3 < 0 || area < least) least = area, i3 = k;
  }
  out.add(at(i0));
  out.add(at(i1));
  if (i2 >= 0) out.add(at(i2));
  if (i3 >= 0 && i3 != i2) out.add(at(i3));
}

// The face contacts of the axis, the ones penetrating or within tol.flat of the deepest, or
// (separated boxes) of the closest distance `closest`.
void faceContacts(const Box& body, const Box& surface, const Axis& axis,
                  const GeometryTolerances& tol, double closest, bool separated, Contacts& out) {
  const bool ref_is_surface = axis.kind == Axis::kSurfaceFace;
  const Box& ref = ref_is_surface ? surface : body;
  const Box& inc = ref_is_surface ? body : surface;
  const int ref_axis = ref_is_surface ? axis.surface_axis : axis.body_axis;
  // Outward normal of the reference face, towards the incident box.
  const Eigen::Vector3d n_ref = ref_is_surface ? axis.normal : Eigen::Vector3d(-axis.normal);
  Polygon points;
  std::array<double, 8> heights{};
  clipIncidentFace(ref, ref_axis, n_ref, inc, points, heights);
  if (points.size == 0) {
    // The incident face passes beside the reference face (a deep, oblique penetration): its
    // vertex deepest below the reference face's plane stands for it.
    const double ref_level = n_ref.dot(ref.center) + ref.half_extents[ref_axis];
    points.size = 1;
    heights[0] = INFINITY;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d v = vertex(inc, k);
      if (n_ref.dot(v) - ref_level < heights[0]) {
        heights[0] = n_ref.dot(v) - ref_level;
        points.points[0] = v;
      }
    }
  }
  double deepest = heights[0];
  for (int k = 1; k < points.size; ++k)
    deepest = std::min(deepest, heights[static_cast<std::size_t>(k)]);
  const double reference = separated ? closest : deepest;
  std::array<ContactCandidate, 8> kept;
  int n = 0;
  for (int k = 0; k < points.size; ++k) {
    const double height = heights[static_cast<std::size_t>(k)];
    if (height > reference + tol.flat && height > 0.0) continue;
    const Eigen::Vector3d& p = points.points[static_cast<std::size_t>(k)];
    if (separated && (p - (ref_is_surface ? out[0].on_body : out[0].on_surface)).norm() <=
                         1e-9 * (1.0 + ref.half_extents.norm())) {
      continue;  // the closest point itself, already candidate 0
    }
    ContactCandidate& c = kept[static_cast<std::size_t>(n++)];
    c.distance = height;
    c.normal = axis.normal;
    if (ref_is_surface) {
      c.on_body = p;
      c.on_surface = p - height * n_ref;
    } else {
      c.on_surface = p;
      c.on_body = p - height * n_ref;
    }
  }
  const int room = Contacts::kCapacity - out.size();
  if (n <= room) {
    for (int k = 0; k < n; ++k) out.add(kept[static_cast<std::size_t>(k)]);
  } else if (!separated) {
    spreadFour(kept, n, axis.normal, out);
  } else {
    for (int k = 0; k < n; ++k) out.add(kept[static_cast<std::size_t>(k)]);  // keeps the deepest
  }
}

// The squared distance of separated boxes and their closest points: over the surface's 8
// vertices against the body box and the body's 12 edges against the surface box (every closest
// feature pair has one of these). The separation along the separating axis bounds each
// feature's distance from below, which skips the features on the far sides.
double closestPoints(const Box& body, const Box& surface, const Axis& axis,
                     Eigen::Vector3d& on_body, Eigen::Vector3d& on_surface) {
  const Eigen::Vector3d& n = axis.normal;
  const double body_bottom = n.dot(body.center) - projectedRadius(body, n);
  const double surface_top = n.dot(surface.center) + projectedRadius(surface, n);
  double best = INFINITY;
  on_body = on_surface = Eigen::Vector3d::Zero();
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d w = vertex(surface, k);
    const double bound = body_bottom - n.dot(w);
    if (bound * bound >= best) continue;
    const Eigen::Vector3d v = body.rotation.transpose() * (w - body.center);
    const Eigen::Vector3d q = closestPointOnBox(v, body.half_extents);
    const double squared = (v - q).squaredNorm();
    if (squared < best) {
      best = squared;
      on_body = body.center + body.rotation * q;
      on_surface = w;
    }
  }
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d direction = 2.0 * body.half_extents[j] * body.rotation.col(j);
    for (int k = 0; k < 4; ++k) {
      // The edge along body axis j at the signs k of the other two axes.
      Eigen::Vector3d corner = -Eigen::Vector3d::Ones();
      corner[(j + 1) % 3] = (k & 1) ? 1.0 : -1.0;
      corner[(j + 2) % 3] = (k & 2) ? 1.0 : -1.0;
      const Eigen::Vector3d start =
          body.center + body.rotation * corner.cwiseProduct(body.half_extents);
      const double bound = std::min(n.dot(start), n.dot(start + direction)) - surface_top;
      if (bound * bound >= best) continue;
      const SegmentBoxClosest c =
          closestSegmentBox(surface.rotation.transpose() * (start - surface.center),
                            surface.rotation.transpose() * direction, surface.half_extents);
      if (c.squared_distance < best) {
        best = c.squared_distance;
        on_body = surface.center + surface.rotation * c.on_segment;
        on_surface = surface.center + surface.rotation * c.on_box;
      }
    }
  }
  return best;
}

}  // namespace

void boxBox(const Box& body, const Box& surface, const GeometryTolerances& tol, Contacts& out) {
  out.clear();
  const Axis axis = separatingAxis(body, surface);
  if (axis.separation > 0.0) {
    Eigen::Vector3d on_body, on_surface;
    const double best = closestPoints(body, surface, axis, on_body, on_surface);
    ContactCandidate c;
    c.distance = std::sqrt(best);
    c.normal = (on_body - on_surface) / c.distance;
    c.on_body = on_body;
    c.on_surface = on_surface;
    out.add(c);
    if (axis.kind != Axis::kEdges) faceContacts(body, surface, axis, tol, c.distance, true, out);
    return;
  }
  if (axis.kind == Axis::kEdges) {
    Eigen::Vector3d body_start, body_dir, surface_start, surface_dir;
    supportEdge(body, axis.body_axis, -axis.normal, body_start, body_dir);
    supportEdge(surface, axis.surface_axis, axis.normal, surface_start, surface_dir);
    ContactCandidate c;
    closestSegmentSegment(body_start, body_dir, surface_start, surface_dir, c.on_body,
                          c.on_surface);
    c.distance = axis.separation;
    c.normal = axis.normal;
    out.add(c);
    return;
  }
  faceContacts(body, surface, axis, tol, 0.0, false, out);
}

}  // namespace vh
