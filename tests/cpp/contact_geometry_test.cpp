// The contact geometry (model/contact/geometry/) on hand-derived cases of every pair type, and
// the broad phase against the narrow phase on random scenes. tests/python/
// test_contact_geometry_oracle.py compares the same functions with coal on random poses.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "contact/geometry/broad_phase.hpp"
#include "contact/geometry/narrow_phase.hpp"

namespace vh {
namespace {

constexpr double kTol = 1e-12;
const GeometryTolerances kDefault;

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

void expectVector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                  double tol = kTol) {
  EXPECT_LE((actual - expected).norm(), tol)
      << actual.transpose() << " vs " << expected.transpose();
}

// Every candidate: unit normal, on_body = on_surface + distance * normal, deepest first.
void expectConsistent(const Contacts& contacts) {
  for (int k = 0; k < contacts.size(); ++k) {
    const ContactCandidate& c = contacts[k];
    EXPECT_NEAR(c.normal.norm(), 1.0, kTol);
    expectVector(c.on_body, c.on_surface + c.distance * c.normal);
    if (k > 0) {
      EXPECT_LE(contacts[k - 1].distance, c.distance);
    }
  }
}

// A flat-lying shape: count candidates, all at the same distance along the same normal.
void expectFlatContacts(const Contacts& contacts, int count, double distance,
                        const Eigen::Vector3d& normal) {
  ASSERT_EQ(contacts.size(), count);
  expectConsistent(contacts);
  for (const ContactCandidate& c : contacts) {
    EXPECT_NEAR(c.distance, distance, kTol);
    expectVector(c.normal, normal);
  }
}

const Plane kGround{Eigen::Vector3d::UnitZ(), 0.0};

TEST(ContactsContainer, KeepsTheDeepestFirstAndDropsTheShallowestWhenFull) {
  Contacts contacts;
  for (double d : {0.3, -0.1, 0.2, 0.0, 0.5, -0.2}) {
    ContactCandidate c;
    c.distance = d;
    contacts.add(c);
  }
  ASSERT_EQ(contacts.size(), Contacts::kCapacity);
  EXPECT_EQ(contacts[0].distance, -0.2);
  EXPECT_EQ(contacts[1].distance, -0.1);
  EXPECT_EQ(contacts[2].distance, 0.0);
  EXPECT_EQ(contacts[3].distance, 0.2);
}

TEST(SpherePlane, SeparatedTouchingAndPenetrating) {
  Contacts out;
  for (double height : {0.5, 0.1, 0.07}) {
    spherePlane({{1.0, 2.0, height}, 0.1}, kGround, out);
    ASSERT_EQ(out.size(), 1);
    EXPECT_NEAR(out[0].distance, height - 0.1, kTol);
    expectVector(out[0].normal, Eigen::Vector3d::UnitZ());
    expectVector(out[0].on_body, {1.0, 2.0, height - 0.1});
    expectVector(out[0].on_surface, {1.0, 2.0, 0.0});
  }
  // A tilted plane through (0, 0, 1).
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  spherePlane({{0.0, 0.0, 1.0 + std::sqrt(2.0)}, 0.5}, {n, n.z()}, out);
  EXPECT_NEAR(out[0].distance, 1.0 - 0.5, kTol);
  expectVector(out[0].normal, n);
}

TEST(CapsulePlane, LyingFlatRestsOnBothEndsAndTiltedOnTheLowerOne) {
  Contacts out;
  capsulePlane({{0.0, 0.0, 0.05}, {0.4, 0.0, 0.05}, 0.06}, kGround, kDefault, out);
  expectFlatContacts(out, 2, -0.01, Eigen::Vector3d::UnitZ());
  expectVector(out[0].on_body, {0.0, 0.0, -0.01});
  expectVector(out[1].on_body, {0.4, 0.0, -0.01});
  // Raised at one end by more than the flat tolerance, clear of the ground there.
  capsulePlane({{0.0, 0.0, 0.10}, {0.4, 0.0, 0.06 + 0.002}, 0.06}, kGround, kDefault, out);
  ASSERT_EQ(out.size(), 1);
  EXPECT_NEAR(out[0].distance, 0.002, kTol);
  expectVector(out[0].on_surface, {0.4, 0.0, 0.0});
  // A capsule of no length is a sphere: one point.
  capsulePlane({{0.1, 0.0, 0.05}, {0.1, 0.0, 0.05}, 0.06}, kGround, kDefault, out);
  EXPECT_EQ(out.size(), 1);
  // Tilted but both ends in the ground: both are contacts.
  capsulePlane({{0.0, 0.0, 0.05}, {0.4, 0.0, 0.01}, 0.06}, kGround, kDefault, out);
  ASSERT_EQ(out.size(), 2);
  EXPECT_NEAR(out[0].distance, -0.05, kTol);
  EXPECT_NEAR(out[1].distance, -0.01, kTol);
}

TEST(BoxPlane, FlatOnAnEdgeAndOnAVertex) {
  Contacts out;
  Box box{rotation(Eigen::Vector3d::UnitZ(), 0.3), {0.5, 0.0, 0.099}, {0.2, 0.1, 0.1}};
  boxPlane(box, kGround, kDefault, out);
  expectFlatContacts(out, 4, -0.001, Eigen::Vector3d::UnitZ());
  for (const ContactCandidate& c : out) EXPECT_NEAR(c.on_surface.z(), 0.0, kTol);
  // On its long bottom edge: rotated 45 degrees about x.
  box.rotation = rotation(Eigen::Vector3d::UnitX(), M_PI / 4);
  box.center = {0.0, 0.0, 0.1 * std::sqrt(2.0) + 0.01};
  boxPlane(box, kGround, kDefault, out);
  ASSERT_EQ(out.size(), 2);
  for (const ContactCandidate& c : out) EXPECT_NEAR(c.distance, 0.01, kTol);
  EXPECT_NEAR(std::abs(out[0].on_body.x()), 0.2, kTol);
  // On a vertex: the box's diagonal (1, 1, 1) vertical.
  const Eigen::Vector3d diagonal = Eigen::Vector3d(0.2, 0.1, 0.1);
  box.rotation =
      Eigen::Quaterniond::FromTwoVectors(diagonal, -Eigen::Vector3d::UnitZ()).toRotationMatrix();
  box.center = {0.0, 0.0, diagonal.norm() - 0.02};
  boxPlane(box, kGround, kDefault, out);
  ASSERT_EQ(out.size(), 1);
  EXPECT_NEAR(out[0].distance, -0.02, kTol);
  expectVector(out[0].on_body, {0.0, 0.0, -0.02});
}

// A table top: 1 x 0.6 x 0.04 m at height 0.72 m, turned about z.
Box table() {
  return {rotation(Eigen::Vector3d::UnitZ(), 0.4), {0.3, -0.2, 0.72}, {0.5, 0.3, 0.02}};
}

Eigen::Vector3d onTable(const Box& t, double x, double y, double z) {
  return t.center + t.rotation * Eigen::Vector3d(x, y, z);
}

TEST(SphereBox, FaceEdgeVertexAndCentreInside) {
  const Box t = table();
  Contacts out;
  // Over the top face.
  sphereBox({onTable(t, 0.1, 0.1, 0.02 + 0.3), 0.1}, t, out);
  ASSERT_EQ(out.size(), 1);
  EXPECT_NEAR(out[0].distance, 0.2, kTol);
  expectVector(out[0].normal, t.rotation.col(2));
  expectVector(out[0].on_surface, onTable(t, 0.1, 0.1, 0.02));
  // Beside the long edge, diagonally: 0.03 out along x and z.
  sphereBox({onTable(t, 0.53, 0.0, 0.05), 0.01}, t, out);
  EXPECT_NEAR(out[0].distance, 0.03 * std::sqrt(2.0) - 0.01, kTol);
  expectVector(out[0].on_surface, onTable(t, 0.5, 0.0, 0.02));
  // Off a corner by (0.01, 0.02, 0.02): distance 0.03.
  sphereBox({onTable(t, 0.51, 0.32, 0.04), 0.005}, t, out);
  EXPECT_NEAR(out[0].distance, 0.025, kTol);
  expectVector(out[0].on_surface, onTable(t, 0.5, 0.3, 0.02));
  // Centre inside, nearest the top face (0.005 below it).
  sphereBox({onTable(t, 0.0, 0.0, 0.015), 0.05}, t, out);
  expectConsistent(out);
  EXPECT_NEAR(out[0].distance, -0.055, kTol);
  expectVector(out[0].normal, t.rotation.col(2));
  expectVector(out[0].on_surface, onTable(t, 0.0, 0.0, 0.02));
}

TEST(CapsuleBox, LyingFlatOnTheTableAndHangingOverItsEdge) {
  const Box t = table();
  Contacts out;
  // A forearm (radius 0.04) lying on the top face, sunk by 1 mm.
  Capsule arm{onTable(t, -0.2, 0.0, 0.059), onTable(t, 0.1, 0.1, 0.059), 0.04};
  capsuleBox(arm, t, kDefault, out);
  expectFlatContacts(out, 2, -0.001, t.rotation.col(2));
  // Separated by 1 mm: the same two points, at +1 mm.
  arm = {onTable(t, -0.2, 0.0, 0.061), onTable(t, 0.1, 0.1, 0.061), 0.04};
  capsuleBox(arm, t, kDefault, out);
  ASSERT_EQ(out.size(), 2);
  for (const ContactCandidate& c : out) EXPECT_NEAR(c.distance, 0.001, kTol);
  // Hanging over the edge x = 0.5: rests at its end on the table and at the edge.
  arm = {onTable(t, 0.3, 0.0, 0.06), onTable(t, 0.8, 0.0, 0.06), 0.04};
  capsuleBox(arm, t, kDefault, out);
  ASSERT_EQ(out.size(), 2);
  EXPECT_NEAR(out[0].distance, 0.0, kTol);
  EXPECT_NEAR(out[1].distance, 0.0, kTol);
  std::array<double, 2> xs{(t.rotation.transpose() * (out[0].on_surface - t.center)).x(),
                           (t.rotation.transpose() * (out[1].on_surface - t.center)).x()};
  EXPECT_NEAR(std::min(xs[0], xs[1]), 0.3, kTol);
  EXPECT_NEAR(std::max(xs[0], xs[1]), 0.5, kTol);
  // Raised at one end beyond the flat tolerance: its lower end only.
  arm = {onTable(t, -0.2, 0.0, 0.07), onTable(t, 0.1, 0.0, 0.065), 0.04};
  capsuleBox(arm, t, kDefault, out);
  ASSERT_EQ(out.size(), 1);
  EXPECT_NEAR(out[0].distance, 0.005, kTol);
}

TEST(CapsuleBox, CrossingAnEdgeAndSegmentInside) {
  const Box t = table();
  Contacts out;
  // A vertical capsule beside the edge x = 0.5 (in the table's frame), its segment
  // reaching below the top: the closest feature is the face x = 0.5.
  capsuleBox({onTable(t, 0.55, 0.0, -0.3), onTable(t, 0.55, 0.0, 0.3), 0.03}, t, kDefault, out);
  EXPECT_NEAR(out[0].distance, 0.02, kTol);
  expectVector(out[0].normal, t.rotation.col(0));
  // Skew above the top-face edge y = 0.3: segment along x at (y, z) = (0.34, 0.05) from the
  // edge (0.3, 0.02): distance 0.05 minus the radius.
  capsuleBox({onTable(t, -0.3, 0.34, 0.05), onTable(t, 0.3, 0.34, 0.05), 0.01}, t, kDefault, out);
  EXPECT_NEAR(out[0].distance, 0.04, kTol);
  const Eigen::Vector3d on_edge = t.rotation.transpose() * (out[0].on_surface - t.center);
  EXPECT_NEAR(on_edge.y(), 0.3, kTol);
  EXPECT_NEAR(on_edge.z(), 0.02, kTol);
  // Segment inside the top, 5 mm below it: pushed out through the top face by 5 mm + radius.
  capsuleBox({onTable(t, -0.1, 0.0, 0.015), onTable(t, 0.1, 0.0, 0.015), 0.02}, t, kDefault, out);
  ASSERT_EQ(out.size(), 2);
  expectConsistent(out);
  EXPECT_NEAR(out[0].distance, -0.025, kTol);
  expectVector(out[0].normal, t.rotation.col(2));
}

TEST(BoxBox, FaceOnFaceGivesFourCornersOfTheOverlap) {
  const Box t = table();
  Contacts out;
  // A foot box (0.26 x 0.1 x 0.06) on the table, sunk by 1 mm, turned 0.3 rad on it.
  Box foot{t.rotation * rotation(Eigen::Vector3d::UnitZ(), 0.3),
           onTable(t, 0.1, 0.0, 0.049),
           {0.13, 0.05, 0.03}};
  boxBox(foot, t, kDefault, out);
  expectFlatContacts(out, 4, -0.001, t.rotation.col(2));
  // Hanging over the edge x = 0.5: the corners on the table and the points on the edge.
  foot.rotation = t.rotation;
  foot.center = onTable(t, 0.5, 0.0, 0.049);
  boxBox(foot, t, kDefault, out);
  ASSERT_EQ(out.size(), 4);
  for (const ContactCandidate& c : out) {
    const Eigen::Vector3d local = t.rotation.transpose() * (c.on_surface - t.center);
    EXPECT_TRUE(std::abs(local.x() - 0.37) < kTol || std::abs(local.x() - 0.5) < kTol);
    EXPECT_NEAR(std::abs(local.y()), 0.05, kTol);
  }
  // Separated by 2 mm: the closest points, then the other corners within the flat tolerance.
  foot.center = onTable(t, 0.1, 0.0, 0.052);
  boxBox(foot, t, kDefault, out);
  expectFlatContacts(out, 4, 0.002, t.rotation.col(2));
}

TEST(BoxBox, VertexOnFace) {
  const Box ground_box{Eigen::Matrix3d::Identity(), {0.0, 0.0, -0.5}, {1.0, 1.0, 0.5}};
  const Eigen::Vector3d half(0.1, 0.2, 0.15);
  Box body{Eigen::Quaterniond::FromTwoVectors(half, -Eigen::Vector3d::UnitZ()).toRotationMatrix(),
           {0.3, 0.1, 0.0},
           half};
  Contacts out;
  for (double gap : {0.01, -0.01}) {
    body.center.z() = half.norm() + gap;
    boxBox(body, ground_box, kDefault, out);
    ASSERT_EQ(out.size(), 1) << gap;
    EXPECT_NEAR(out[0].distance, gap, kTol);
    expectVector(out[0].normal, Eigen::Vector3d::UnitZ());
    expectVector(out[0].on_body, {0.3, 0.1, gap});
    expectVector(out[0].on_surface, {0.3, 0.1, 0.0});
  }
}

TEST(BoxBox, EdgeOnEdgeCrossing) {
  // Both boxes stand on an edge, the body's along x above the surface's along y.
  const Eigen::Vector3d half(0.3, 0.1, 0.1);
  const Box surface{
      rotation(Eigen::Vector3d::UnitZ(), M_PI / 2) * rotation(Eigen::Vector3d::UnitX(), M_PI / 4),
      Eigen::Vector3d::Zero(), half};
  Box body{rotation(Eigen::Vector3d::UnitX(), M_PI / 4), Eigen::Vector3d::Zero(), half};
  const double reach = 0.1 * std::sqrt(2.0);
  Contacts out;
  for (double gap : {0.02, -0.02}) {
    body.center = {0.05, -0.04, 2.0 * reach + gap};
    boxBox(body, surface, kDefault, out);
    ASSERT_EQ(out.size(), 1) << gap;
    EXPECT_NEAR(out[0].distance, gap, kTol);
    expectVector(out[0].normal, Eigen::Vector3d::UnitZ());
    expectVector(out[0].on_body, {0.0, -0.04, reach + gap});
    expectVector(out[0].on_surface, {0.0, -0.04, reach});
  }
}

TEST(BoxBox, CornerToCornerIsTheDiagonalDistance) {
  const Box a{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), {0.1, 0.2, 0.3}};
  const Box b{Eigen::Matrix3d::Identity(), {0.21, 0.42, 0.63}, {0.1, 0.2, 0.3}};
  Contacts out;
  boxBox(b, a, kDefault, out);
  ASSERT_GE(out.size(), 1);
  EXPECT_NEAR(out[0].distance, std::sqrt(0.01 * 0.01 + 0.02 * 0.02 + 0.03 * 0.03), kTol);
  expectVector(out[0].on_surface, {0.1, 0.2, 0.3});
  expectVector(out[0].on_body, {0.11, 0.22, 0.33});
}

// Random body shapes around a scene of the ground, a tilted plane and two boxes: every pair
// with a candidate within the margin is listed.
TEST(BroadPhase, NeverDropsAPairWithACandidateWithinTheMargin) {
  std::mt19937 rng(20260514);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto point = [&](double spread) {
    return Eigen::Vector3d(spread * u(rng), spread * u(rng), 0.5 + spread * u(rng));
  };
  auto turn = [&]() {
    return Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
        .toRotationMatrix();
  };
  Surfaces scene;
  scene.planes = {kGround, {Eigen::Vector3d(1.0, 0.0, 1.0).normalized(), 1.2}};
  scene.boxes = {table(), {turn(), {-0.4, 0.3, 0.2}, {0.2, 0.2, 0.2}}};
  const double margin = 0.02;
  int listed = 0, touching = 0, total = 0;
  std::vector<ShapePair> pairs;
  pairs.reserve(64);
  for (int trial = 0; trial < 300; ++trial) {
    BodyShapes body;
    for (int k = 0; k < 3; ++k) {
      body.spheres.push_back({point(1.0), 0.02 + 0.1 * std::abs(u(rng))});
      const Eigen::Vector3d c = point(1.0), half = 0.3 * u(rng) * turn().col(0);
      body.capsules.push_back({c - half, c + half, 0.02 + 0.08 * std::abs(u(rng))});
      body.boxes.push_back({turn(), point(1.0),
                            Eigen::Vector3d(0.03, 0.03, 0.03) +
                                0.2 * Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseAbs()});
    }
    listPairs(body, scene, margin, pairs);
    listed += static_cast<int>(pairs.size());
    Contacts out;
    for (int kind = 0; kind < 3; ++kind) {
      for (int i = 0; i < 3; ++i) {
        for (int surface_kind = 0; surface_kind < 2; ++surface_kind) {
          for (int s = 0; s < 2; ++s) {
            const ShapePair pair{static_cast<BodyShapeKind>(kind), i,
                                 static_cast<SurfaceKind>(surface_kind), s};
            ++total;
            collide(body, scene, pair, kDefault, out);
            expectConsistent(out);
            bool within = false;
            for (const ContactCandidate& c : out) within = within || c.distance <= margin;
            if (!within) continue;
            ++touching;
            bool found = false;
            for (const ShapePair& p : pairs) {
              found = found || (p.body_kind == pair.body_kind && p.body == i &&
                                p.surface_kind == pair.surface_kind && p.surface == s);
            }
            EXPECT_TRUE(found) << "trial " << trial << " kind " << kind << " shape " << i
                               << " surface " << surface_kind << "/" << s;
          }
        }
      }
    }
  }
  // The random scenes touch often, and the bounds leave most pairs out.
  EXPECT_GT(touching, total / 20);
  EXPECT_LT(listed, total / 2);
}

}  // namespace
}  // namespace vh
