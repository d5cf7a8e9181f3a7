// Collision shapes in world coordinates and the contact candidates a pair of them yields: the
// geometry layer under the contact law (no physics here). A body shape (sphere, capsule, box) is
// tested against a surface (a plane, or a fixed box of the scene).
#pragma once

#include <Eigen/Core>
#include <array>

namespace vh {

struct Sphere {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// The points within radius of the segment a-b (a URDF capsule: a cylinder capped by two spheres).
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// rotation's columns are the box's axes in world; the box spans +-half_extents along them.
struct Box {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
};

// The half-space n . x <= offset is solid; normal is unit and points out of it.
struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0.0;
};

// One contact point of a pair. Always on_body = on_surface + distance * normal: for separated
// shapes the two closest points and their distance; for penetrating ones (distance < 0) the
// depth along the normal, on_body the deepest point of the body shape and on_surface its
// projection on the surface.
struct ContactCandidate {
  double distance = 0.0;                                 // signed, negative = penetration
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     // unit, from the surface to the body
  Eigen::Vector3d on_body = Eigen::Vector3d::Zero();     // world
  Eigen::Vector3d on_surface = Eigen::Vector3d::Zero();  // world
};

// Up to kCapacity candidates, deepest first (ties keep the order they came in), in place: a pair
// never allocates. Adding to a full set drops the shallowest.
class Contacts {
 public:
  static constexpr int kCapacity = 4;

  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const ContactCandidate& operator[](int i) const { return items_[static_cast<std::size_t>(i)]; }
  const ContactCandidate* begin() const { return items_.data(); }
  const ContactCandidate* end() const { return items_.data() + size_; }
  void clear() { size_ = 0; }
  void add(const ContactCandidate& c) {
    int i = size_ < kCapacity ? size_ : kCapacity - 1;
    if (size_ == kCapacity && c.distance >= items_[kCapacity - 1].distance) return;
    for (; i > 0 && items_[static_cast<std::size_t>(i - 1)].distance > c.distance; --i) {
      items_[static_cast<std::size_t>(i)] = items_[static_cast<std::size_t>(i - 1)];
    }
    items_[static_cast<std::size_t>(i)] = c;
    if (size_ < kCapacity) ++size_;
  }

 private:
  std::array<ContactCandidate, kCapacity> items_{};
  int size_ = 0;
};

struct GeometryTolerances {
  // A point of a flat-lying shape is a contact when it is penetrating, or when its distance is
  // within flat of the closest point's: a limb lying on the ground rests on both capsule ends,
  // a box on a face on its 4 corners, instead of rocking between single points.
  double flat = 1e-3;  // m
};

}  // namespace vh
