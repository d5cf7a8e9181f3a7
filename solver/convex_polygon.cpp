#include "solver/convex_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace vh {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double segmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

// Appends v unless it repeats the last vertex kept (a clip through a vertex gives it twice).
void pushDistinct(ConvexPolygon& polygon, const Eigen::Vector2d& v, double tolerance) {
  if (!polygon.empty() && (polygon.vertex(polygon.size() - 1) - v).norm() <= tolerance) return;
  polygon.push(v);
}

// Sutherland-Hodgman against one half-plane: keeps the points with normal . (x - origin) >= 0.
void clip(const ConvexPolygon& in, const Eigen::Vector2d& normal, const Eigen::Vector2d& origin,
          double tolerance, ConvexPolygon& out) {
  out.clear();
  const int n = in.size();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = in.vertex(i);
    const Eigen::Vector2d b = in.vertex((i + 1) % n);
    const double sa = normal.dot(a - origin);
    const double sb = normal.dot(b - origin);
    if (sa >= 0.0) pushDistinct(out, a, tolerance);
    if ((sa >= 0.0) != (sb >= 0.0)) pushDistinct(out, a + sa / (sa - sb) * (b - a), tolerance);
  }
  // The last vertex may repeat the first one.
  if (out.size() > 1 && (out.vertex(out.size() - 1) - out.vertex(0)).norm() <= tolerance) {
    out.pop();
  }
}

}  // namespace

void ConvexPolygon::push(const Eigen::Vector2d& v) {
  if (size_ >= capacity()) throw std::length_error("ConvexPolygon: capacity exceeded");
  vertices_.col(size_++) = v;
}

double polygonArea(const ConvexPolygon& polygon) {
  const int n = polygon.size();
  if (n < 3) return 0.0;
  double twice = 0.0;
  for (int i = 0; i < n; ++i) twice += cross(polygon.vertex(i), polygon.vertex((i + 1) % n));
  return 0.5 * twice;
}

double signedDistance(const ConvexPolygon& polygon, const Eigen::Vector2d& p) {
  const int n = polygon.size();
  if (n == 0) return -std::numeric_limits<double>::infinity();
  if (n == 1) return -(p - polygon.vertex(0)).norm();
  if (n == 2) return -segmentDistance(polygon.vertex(0), polygon.vertex(1), p);
  // Inside a convex polygon the nearest boundary point lies on the nearest edge line.
  double inside = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon.vertex(i);
    const Eigen::Vector2d d = polygon.vertex((i + 1) % n) - a;
    const Eigen::Vector2d inward(-d.y(), d.x());
    inside = std::min(inside, inward.dot(p - a) / inward.norm());
  }
  if (inside >= 0.0) return inside;
  double outside = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    outside = std::min(outside, segmentDistance(polygon.vertex(i), polygon.vertex((i + 1) % n), p));
  }
  return -outside;
}

void shrinkPolygon(const ConvexPolygon& polygon, double margin, ConvexPolygon& out,
                   ConvexPolygon& scratch) {
  if (!(margin >= 0.0)) throw std::invalid_argument("shrinkPolygon: margin must be >= 0");
  const int n = polygon.size();
  if (out.capacity() < 2 * n || scratch.capacity() < 2 * n) {
    throw std::invalid_argument("shrinkPolygon: out and scratch need twice the polygon's size");
  }
  out.clear();
  if (n < 3) {
    // No inside: nothing is at a positive distance from the boundary.
    if (margin == 0.0) {
      for (int i = 0; i < n; ++i) out.push(polygon.vertex(i));
    }
    return;
  }
  // Vertices closer than this are one (rounding of the intersections), on the polygon's scale.
  double scale = 0.0;
  for (int i = 0; i < n; ++i) scale = std::max(scale, polygon.vertex(i).cwiseAbs().maxCoeff());
  const double tolerance = 1e-12 * std::max(scale, 1.0);
  ConvexPolygon* current = &out;
  ConvexPolygon* next = &scratch;
  for (int i = 0; i < n; ++i) current->push(polygon.vertex(i));
  for (int i = 0; i < n && current->size() > 0; ++i) {
    const Eigen::Vector2d a = polygon.vertex(i);
    const Eigen::Vector2d d = polygon.vertex((i + 1) % n) - a;
    const double length = d.norm();
    if (length == 0.0) continue;
    const Eigen::Vector2d inward = Eigen::Vector2d(-d.y(), d.x()) / length;
    clip(*current, inward, a + margin * inward, tolerance, *next);
    std::swap(current, next);
  }
  // What is left without area (the polygon shrunk to a point or a segment) has vanished.
  if (current->size() < 3 || polygonArea(*current) <= tolerance * tolerance) current->clear();
  if (current != &out) {
    out.clear();
    for (int i = 0; i < current->size(); ++i) out.push(current->vertex(i));
  }
}

}  // namespace vh
