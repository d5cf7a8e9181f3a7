#include "contact/geometry/broad_phase.hpp"

#include "contact/geometry/narrow_phase.hpp"

namespace vh {

namespace {

bool mayTouch(const BoundingSphere& a, const Plane& p, double margin) {
  return p.normal.dot(a.center) - p.offset - a.radius <= margin;
}

bool mayTouch(const BoundingSphere& a, const BoundingSphere& b, double margin) {
  const double reach = a.radius + b.radius + margin;
  return (a.center - b.center).squaredNorm() <= reach * reach;
}

void pairsOf(const BoundingSphere& bound, BodyShapeKind kind, int index, const Surfaces& surfaces,
             double margin, std::vector<ShapePair>& pairs) {
  for (std::size_t k = 0; k < surfaces.planes.size(); ++k) {
    if (mayTouch(bound, surfaces.planes[k], margin)) {
      pairs.push_back({kind, index, SurfaceKind::kPlane, static_cast<int>(k)});
    }
  }
  for (std::size_t k = 0; k < surfaces.boxes.size(); ++k) {
    if (mayTouch(bound, boundingSphere(surfaces.boxes[k]), margin)) {
      pairs.push_back({kind, index, SurfaceKind::kBox, static_cast<int>(k)});
    }
  }
}

}  // namespace

BoundingSphere boundingSphere(const Sphere& s) {
  return {s.center, s.radius};
}

BoundingSphere boundingSphere(const Capsule& c) {
  return {0.5 * (c.a + c.b), 0.5 * (c.b - c.a).norm() + c.radius};
}

BoundingSphere boundingSphere(const Box& b) {
  return {b.center, b.half_extents.norm()};
}

void listPairs(const BodyShapes& body, const Surfaces& surfaces, double margin,
               std::vector<ShapePair>& pairs) {
  pairs.clear();
  for (std::size_t i = 0; i < body.spheres.size(); ++i) {
    pairsOf(boundingSphere(body.spheres[i]), BodyShapeKind::kSphere, static_cast<int>(i), surfaces,
            margin, pairs);
  }
  for (std::size_t i = 0; i < body.capsules.size(); ++i) {
    pairsOf(boundingSphere(body.capsules[i]), BodyShapeKind::kCapsule, static_cast<int>(i),
            surfaces, margin, pairs);
  }
  for (std::size_t i = 0; i < body.boxes.size(); ++i) {
    pairsOf(boundingSphere(body.boxes[i]), BodyShapeKind::kBox, static_cast<int>(i), surfaces,
            margin, pairs);
  }
}

void collide(const BodyShapes& body, const Surfaces& surfaces, const ShapePair& pair,
             const GeometryTolerances& tol, Contacts& out) {
  const auto b = static_cast<std::size_t>(pair.body);
  const auto s = static_cast<std::size_t>(pair.surface);
  if (pair.surface_kind == SurfaceKind::kPlane) {
    const Plane& plane = surfaces.planes[s];
    switch (pair.body_kind) {
      case BodyShapeKind::kSphere:
        return spherePlane(body.spheres[b], plane, out);
      case BodyShapeKind::kCapsule:
        return capsulePlane(body.capsules[b], plane, tol, out);
      case BodyShapeKind::kBox:
        return boxPlane(body.boxes[b], plane, tol, out);
    }
  }
  const Box& box = surfaces.boxes[s];
  switch (pair.body_kind) {
    case BodyShapeKind::kSphere:
      return sphereBox(body.spheres[b], box, out);
    case BodyShapeKind::kCapsule:
      return capsuleBox(body.capsules[b], box, tol, out);
    case BodyShapeKind::kBox:
      return boxBox(body.boxes[b], box, tol, out);
  }
}

}  // namespace vh
