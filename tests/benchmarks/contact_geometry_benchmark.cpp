// The cost of the contact geometry per pair type: nanoseconds per narrow-phase call over random
// poses (about half of them touching, as in tests/python/test_contact_geometry_oracle.py), and
// of the broad phase for a body of 40 shapes against the ground and two boxes. A printout to
// compare changes by, not a timed assertion.
//
//   vh_contact_geometry_benchmark [--calls N]
#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "contact/geometry/broad_phase.hpp"
#include "contact/geometry/narrow_phase.hpp"

namespace {

constexpr int kPoses = 1024;

struct Poses {
  std::vector<vh::Sphere> spheres;
  std::vector<vh::Capsule> capsules;
  std::vector<vh::Box> boxes, surfaces;
  std::vector<vh::Plane> planes;
};

Poses randomPoses() {
  std::mt19937 rng(20260514);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto point = [&](double spread) {
    return Eigen::Vector3d(spread * u(rng), spread * u(rng), spread * u(rng));
  };
  auto turn = [&]() {
    return Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
        .toRotationMatrix();
  };
  auto size = [&](double lo, double hi) { return lo + 0.5 * (u(rng) + 1.0) * (hi - lo); };
  Poses p;
  for (int k = 0; k < kPoses; ++k) {
    p.spheres.push_back({point(0.6), size(0.02, 0.2)});
    const Eigen::Vector3d c = point(0.6), half = size(0.05, 0.3) * turn().col(0);
    p.capsules.push_back({c - half, c + half, size(0.02, 0.15)});
    p.boxes.push_back({turn(), point(0.6), {size(0.03, 0.3), size(0.03, 0.3), size(0.03, 0.3)}});
    p.surfaces.push_back({turn(), point(0.2), {size(0.03, 0.3), size(0.03, 0.3), size(0.03, 0.3)}});
    const Eigen::Vector3d n = turn().col(2);
    p.planes.push_back({n, n.dot(point(0.2))});
  }
  return p;
}

// Nanoseconds per call of f(k), k cycling over the poses.
template <class F>
double nanosecondsPerCall(long calls, F f) {
  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < calls; ++i) f(static_cast<std::size_t>(i % kPoses));
  const std::chrono::duration<double, std::nano> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count() / static_cast<double>(calls);
}

}  // namespace

int main(int argc, char** argv) {
  long calls = 1000000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--calls") == 0) calls = std::stol(argv[i + 1]);
  }
  const Poses p = randomPoses();
  const vh::GeometryTolerances tol;
  vh::Contacts out;
  double sink = 0.0;  // keeps the calls from being optimised away
  auto use = [&] { sink += out.empty() ? 0.0 : out[0].distance; };
  std::printf("%-14s %10s\n", "pair", "ns/call");
  std::printf("%-14s %10.1f\n", "sphere-plane", nanosecondsPerCall(calls, [&](std::size_t k) {
                vh::spherePlane(p.spheres[k], p.planes[k], out);
                use();
              }));
  std::printf("%-14s %10.1f\n", "capsule-plane", nanosecondsPerCall(calls, [&](std::size_t k) {
                vh::capsulePlane(p.capsules[k], p.planes[k], tol, out);
                use();
              }));
  std::printf("%-14s %10.1f\n", "box-plane", nanosecondsPerCall(calls, [&](std::size_t k) {
                vh::boxPlane(p.boxes[k], p.planes[k], tol, out);
                use();
              }));
  std::printf("%-14s %10.1f\n", "sphere-box", nanosecondsPerCall(calls, [&](std::size_t k) {
                vh::sphereBox(p.spheres[k], p.surfaces[k], out);
                use();
              }));
  std::printf("%-14s %10.1f\n", "capsule-box", nanosecondsPerCall(calls, [&](std::size_t k) {
                vh::capsuleBox(p.capsules[k], p.surfaces[k], tol, out);
                use();
              }));
  std::printf("%-14s %10.1f\n", "box-box", nanosecondsPerCall(calls, [&](std::size_t k) {
                vh::boxBox(p.boxes[k], p.surfaces[k], tol, out);
                use();
              }));

  // The broad phase of a standing body: 20 capsules, 16 spheres, 4 boxes (feet and toes) over
  // the ground, a table and a step it does not touch.
  vh::BodyShapes body;
  for (int k = 0; k < 20; ++k) {
    body.capsules.push_back({p.capsules[static_cast<std::size_t>(k)].a + Eigen::Vector3d(0, 0, 1),
                             p.capsules[static_cast<std::size_t>(k)].b + Eigen::Vector3d(0, 0, 1),
                             0.05});
  }
  for (int k = 0; k < 16; ++k) {
    body.spheres.push_back(
        {p.spheres[static_cast<std::size_t>(k)].center + Eigen::Vector3d(0, 0, 1), 0.05});
  }
  for (int k = 0; k < 4; ++k) {
    body.boxes.push_back({Eigen::Matrix3d::Identity(), {0.1 * k, 0.1, 0.03}, {0.1, 0.05, 0.03}});
  }
  vh::Surfaces scene;
  scene.planes = {{Eigen::Vector3d::UnitZ(), 0.0}};
  scene.boxes = {{Eigen::Matrix3d::Identity(), {1.5, 0.0, 0.72}, {0.5, 0.3, 0.02}},
                 {Eigen::Matrix3d::Identity(), {-1.5, 0.0, 0.1}, {0.3, 0.5, 0.1}}};
  std::vector<vh::ShapePair> pairs;
  pairs.reserve(128);
  const double broad = nanosecondsPerCall(calls / 40, [&](std::size_t) {
    vh::listPairs(body, scene, 0.01, pairs);
    sink += static_cast<double>(pairs.size());
  });
  std::printf("broad phase, 40 shapes x 3 surfaces: %.1f ns (%zu pairs listed)\n", broad,
              pairs.size());
  std::printf("(checksum %g)\n", sink);
  return 0;
}
