#include "contact/geometry/box_distance.hpp"

#include <algorithm>
#include <array>

namespace vh {

namespace {

double squaredDistanceAt(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                         const Eigen::Vector3d& half, double t) {
  const Eigen::Vector3d x = p + t * d;
  return (x - closestPointOnBox(x, half)).squaredNorm();
}

}  // namespace

SegmentBoxClosest closestSegmentBox(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                                    const Eigen::Vector3d& half) {
  // Breaks: where x_i(t) = +-half_i inside (0, 1); at most 6, plus both ends.
  std::array<double, 8> breaks{};
  int n = 0;
  breaks[static_cast<std::size_t>(n++)] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double side : {-1.0, 1.0}) {
      const double t = (side * half[i] - p[i]) / d[i];
      if (t > 0.0 && t < 1.0) breaks[static_cast<std::size_t>(n++)] = t;
    }
  }
  breaks[static_cast<std::size_t>(n++)] = 1.0;
  // Insertion sort: at most 8 numbers.
  for (int k = 1; k < n; ++k) {
    const double value = breaks[static_cast<std::size_t>(k)];
    int j = k;
    for (; j > 0 && breaks[static_cast<std::size_t>(j - 1)] > value; --j) {
      breaks[static_cast<std::size_t>(j)] = breaks[static_cast<std::size_t>(j - 1)];
    }
    breaks[static_cast<std::size_t>(j)] = value;
  }

  double best_t = 0.0;
  double best = squaredDistanceAt(p, d, half, 0.0);
  for (int k = 0; k + 1 < n; ++k) {
    const double lo = breaks[static_cast<std::size_t>(k)];
    const double hi = breaks[static_cast<std::size_t>(k + 1)];
    if (hi <= lo) continue;
    // On this piece each coordinate stays below, inside or above its slab: the squared
    // distance is sum over the outside ones of (p_i - bound_i + t d_i)^2.
    const Eigen::Vector3d mid = p + 0.5 * (lo + hi) * d;
    double a = 0.0, b = 0.0;
    for (int i = 0; i < 3; ++i) {
      double bound;
      if (mid[i] > half[i]) {
        bound = half[i];
      } else if (mid[i] < -half[i]) {
        bound = -half[i];
      } else {
        continue;
      }
      a += d[i] * d[i];
      b += (p[i] - bound) * d[i];
    }
    const double t = a > 0.0 ? std::clamp(-b / a, lo, hi) : lo;
    const double value = squaredDistanceAt(p, d, half, t);
    if (value < best) {
      best = value;
      best_t = t;
    }
  }
  const double end_value = squaredDistanceAt(p, d, half, 1.0);
  if (end_value < best) {
    best = end_value;
    best_t = 1.0;
  }
  SegmentBoxClosest r;
  r.t = best_t;
  r.on_segment = p + best_t * d;
  r.on_box = closestPointOnBox(r.on_segment, half);
  r.squared_distance = best;
  return r;
}

bool clipSegmentToSlabs(const Eigen::Vector3d& p, const Eigen::Vector3d& d,
                        const Eigen::Vector3d& half, const bool use_axis[3], double& t0,
                        double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (!use_axis[i]) continue;
    if (d[i] == 0.0) {
      if (p[i] < -half[i] || p[i] > half[i]) return false;
      continue;
    }
    double lo = (-half[i] - p[i]) / d[i];
    double hi = (half[i] - p[i]) / d[i];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace vh
