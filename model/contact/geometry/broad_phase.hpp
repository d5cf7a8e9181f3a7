// The broad phase: which (body shape, surface) pairs may touch. Each shape is bounded by a
// sphere (a plane is its own bound); a pair is listed when the bounds come within the margin,
// so a pair whose narrow phase finds a candidate within the margin is never dropped, and a
// distant pair costs one sphere test.
#pragma once

#include <cstdint>
#include <vector>

#include "contact/geometry/shapes.hpp"

namespace vh {

// The shapes of the moving body, in world coordinates at the current configuration.
struct BodyShapes {
  std::vector<Sphere> spheres;
  std::vector<Capsule> capsules;
  std::vector<Box> boxes;
};

// The fixed surfaces of a scene: the ground and other planes, the boxes (a table, a step).
struct Surfaces {
  std::vector<Plane> planes;
  std::vector<Box> boxes;
};

enum class BodyShapeKind : std::uint8_t { kSphere, kCapsule, kBox };
enum class SurfaceKind : std::uint8_t { kPlane, kBox };

struct ShapePair {
  BodyShapeKind body_kind = BodyShapeKind::kSphere;
  int body = 0;  // index into the BodyShapes vector of that kind
  SurfaceKind surface_kind = SurfaceKind::kPlane;
  int surface = 0;  // index into the Surfaces vector of that kind
};

struct BoundingSphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

BoundingSphere boundingSphere(const Sphere& s);
BoundingSphere boundingSphere(const Capsule& c);
BoundingSphere boundingSphere(const Box& b);

// The pairs whose bounds come within margin of each other, into pairs (cleared first; it does
// not allocate once its capacity holds them all, e.g. after reserve(number of pairs)).
void listPairs(const BodyShapes& body, const Surfaces& surfaces, double margin,
               std::vector<ShapePair>& pairs);

// The narrow phase of one listed pair, into out.
void collide(const BodyShapes& body, const Surfaces& surfaces, const ShapePair& pair,
             const GeometryTolerances& tol, Contacts& out);

}  // namespace vh
