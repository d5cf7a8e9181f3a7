// Falling detector and slip measure of the plant, evaluated at output instants.
#pragma once

#include <array>

#include "plant/plant.hpp"

namespace vh {

struct BalanceStatus {
  bool fallen = false;
  bool com_over_support = true;  // CoM's ground projection inside the support polygon
  std::array<bool, 2> foot_in_contact{{true, true}};
  double pelvis_height = 0.0;
  // Slip: how far a corner's bristle anchor (its stick point) has moved since the corner last
  // touched down (at the first output instant it was seen in contact); now, and the largest
  // since the start. Motion in the air is not slip.
  double slip = 0.0;
  double slip_max = 0.0;
};

// Keeps the anchors' touchdown places and the largest slip seen. The VH has fallen when the
// pelvis is below the plant's threshold, or when one foot has lost all contact while the CoM's
// projection is outside the support polygon of the other foot's corners (DESIGN.md). In the air
// (no contact at all, a drop or a hop) it has not fallen unless the pelvis is too low. A fall is
// latched: once fallen, always fallen until reset.
class BalanceMonitor {
 public:
  void reset();
  // Needs evaluateContacts(plant, data, y) and the CoM in data.dyn.com at the same state.
  const BalanceStatus& update(const Plant& plant, const PlantData& data,
                              const Eigen::Ref<const Eigen::VectorXd>& y);
  const BalanceStatus& status() const { return status_; }

  // Every field, for snapshots (Archive: SnapshotWriter or SnapshotReader).
  template <class Archive, class Self>
  static void visit(Archive& a, Self& self) {
    a("balance.touchdown", self.touchdown_);
    a("balance.touched", self.touched_);
    auto& s = self.status_;  // const for a writer
    a("balance.fallen", s.fallen);
    a("balance.com_over_support", s.com_over_support);
    a("balance.foot_in_contact", s.foot_in_contact);
    a("balance.pelvis_height", s.pelvis_height);
    a("balance.slip", s.slip);
    a("balance.slip_max", s.slip_max);
  }

 private:
  std::array<Eigen::Vector2d, kContactCount> touchdown_{};
  std::array<bool, kContactCount> touched_{};
  BalanceStatus status_;
};

// Whether point p lies inside (or on) the convex hull of the given points (up to kContactCount).
bool insideConvexHull(const Eigen::Vector2d& p,
                      const std::array<Eigen::Vector2d, kContactCount>& points, int count);

}  // namespace vh
