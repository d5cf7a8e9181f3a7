// The static-equilibrium support region of the CoM: flat ground (the convex hull of the contact
// points), non-coplanar and tilted supports with answers derived below, random contact sets
// against an independent feasibility test on a grid, the regions that are empty, a point,
// unbounded, refused inputs, and the time of one computation.
#include "solver/support_region.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "solver/least_distance_qp.hpp"

namespace vh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMass = 70.0;
constexpr double kGravity = 9.81;
constexpr int kMaxContacts = 8;
constexpr int kMaxVertices = 64;

struct Fixture {
  SupportRegionWorkspace workspace{kMaxContacts, kMaxVertices, SupportRegionOptions()};
  SupportRegion region{kMaxVertices};

  const SupportRegion& compute(const std::vector<SupportContact>& contacts) {
    computeSupportRegion(contacts, kMass, kGravity, workspace, region);
    return region;
  }
};

SupportContact contactAt(double x, double y, double z, const Eigen::Vector3d& normal,
                         double friction) {
  SupportContact contact;
  contact.position = Eigen::Vector3d(x, y, z);
  contact.normal = normal;
  contact.friction = friction;
  return contact;
}

// The 8 sole corners of two feet (each 0.25 m x 0.10 m), the left one turned by yaw about its
// heel and moved forward by ahead, on flat ground.
std::vector<SupportContact> twoFeet(double yaw, double ahead, double friction) {
  std::vector<SupportContact> contacts;
  const double corners[4][2] = {{-0.05, -0.05}, {0.20, -0.05}, {0.20, 0.05}, {-0.05, 0.05}};
  for (int foot = 0; foot < 2; ++foot) {
    const double side = foot == 0 ? 0.10 : -0.10;
    const double turn = foot == 0 ? yaw : 0.0;
    const double shift = foot == 0 ? ahead : 0.0;
    for (const auto& corner : corners) {
      const double x = std::cos(turn) * corner[0] - std::sin(turn) * corner[1] + shift;
      const double y = std::sin(turn) * corner[0] + std::cos(turn) * corner[1] + side;
      contacts.push_back(contactAt(x, y, 0.0, Eigen::Vector3d::UnitZ(), friction));
    }
  }
  return contacts;
}

// The convex hull of points (Andrew's monotone chain), counter-clockwise.
ConvexPolygon convexHull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto turn = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  int k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (int i = static_cast<int>(points.size()) - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  ConvexPolygon polygon(k);
  for (int i = 0; i < k - 1; ++i) polygon.push(hull[i]);
  return polygon;
}

// The region holds polygon within tolerance: every vertex of each is within tolerance of the
// other (inner inside the polygon, the polygon inside outer).
void expectRegionIs(const SupportRegion& region, const ConvexPolygon& polygon, double tolerance) {
  for (int i = 0; i < polygon.size(); ++i) {
    EXPECT_GT(signedDistance(region.inner, polygon.vertex(i)), -tolerance)
        << "polygon vertex " << i << " (" << polygon.vertex(i).transpose() << ")";
    EXPECT_GT(signedDistance(region.outer, polygon.vertex(i)), -tolerance);
  }
  for (int i = 0; i < region.inner.size(); ++i) {
    EXPECT_GT(signedDistance(polygon, region.inner.vertex(i)), -tolerance)
        << "inner vertex " << i << " (" << region.inner.vertex(i).transpose() << ")";
  }
}

TEST(SupportRegion, FlatGroundIsTheConvexHullOfTheSoleCorners) {
  Fixture fixture;
  for (double yaw : {0.0, 0.35}) {
    for (double friction : {1.0, 0.1}) {
      const std::vector<SupportContact> feet = twoFeet(yaw, 0.12 * (yaw > 0.0), friction);
      std::vector<Eigen::Vector2d> points;
      for (const SupportContact& c : feet) points.push_back(c.position.head<2>());
      const ConvexPolygon hull = convexHull(points);
      const SupportRegion& region = fixture.compute(feet);
      ASSERT_EQ(region.status, SupportRegionStatus::kPolygon)
          << supportRegionStatusName(region.status);
      expectRegionIs(region, hull, 1e-7);
      const double area = polygonArea(hull);
      EXPECT_NEAR(polygonArea(region.inner), area, 1e-4 * area);
      EXPECT_LE(polygonArea(region.outer) - polygonArea(region.inner), 1e-4 * area + 1e-12);
      std::printf("[ info ] two feet, yaw %g, mu %g: %d LPs, %d vertices, hull %d\n", yaw, friction,
                  region.linear_programs, region.inner.size(), hull.size());
    }
  }
}

// Four point contacts in a V-groove along y: at x = -d the surface faces +x, its normal tilted
// by beta from vertical, (sin beta, 0, cos beta); at x = +d the mirror (-sin beta, 0, cos beta);
// each side at y = -w and y = +w, all at z = 0, phi = atan(mu) with beta > phi (neither side holds
// the body alone) and beta + phi < 90 degrees.
// With every p_z = 0 the moments give c_x = sum p_x f_z and c_y = sum p_y f_z (weight 1). The
// pyramids project on the x-z plane onto the wedges of half-angle phi about the normals (their
// edges 0 and sides/2 lie in that plane), so with F_A, F_B the two sides' total forces:
// F_Ax = -F_Bx, F_Az + F_Bz = 1, F_Ax <= F_Az tan(beta + phi), -F_Bx >= F_Bz tan(beta - phi).
// c_x = d (F_Bz - F_Az) is largest when F_Az is smallest, where the two bounds meet:
// F_Az = tan(beta - phi) / (tan(beta + phi) + tan(beta - phi)), which gives
// c_x,max = d (tan(beta + phi) - tan(beta - phi)) / (tan(beta + phi) + tan(beta - phi))
//         = d sin(2 phi) / sin(2 beta),
// and -c_x,max by symmetry. c_y = w (share of the weight at +w minus at -w) reaches +-w at any
// such c_x: each side's load split between its two points in the same ratio, along the same
// direction, keeps the moment about z zero. So the region is the rectangle
// [-X, X] x [-w, w], X = d sin(2 phi) / sin(2 beta): friction shrinks it from the hull's width 2d.
TEST(SupportRegion, VGrooveWithTiltedNormalsIsARectangleNarrowedByFriction) {
  Fixture fixture;
  const double d = 0.2, w = 0.1;
  for (double beta_degrees : {30.0, 45.0}) {
    const double beta = beta_degrees * kPi / 180.0, mu = 0.3, phi = std::atan(mu);
    const Eigen::Vector3d n_a(std::sin(beta), 0.0, std::cos(beta));
    const Eigen::Vector3d n_b(-std::sin(beta), 0.0, std::cos(beta));
    const std::vector<SupportContact> groove = {
        contactAt(-d, -w, 0.0, n_a, mu), contactAt(-d, w, 0.0, n_a, mu),
        contactAt(d, -w, 0.0, n_b, mu), contactAt(d, w, 0.0, n_b, mu)};
    const double x = d * std::sin(2.0 * phi) / std::sin(2.0 * beta);
    ConvexPolygon rectangle(4);
    rectangle.push({-x, -w});
    rectangle.push({x, -w});
    rectangle.push({x, w});
    rectangle.push({-x, w});
    const SupportRegion& region = fixture.compute(groove);
    ASSERT_EQ(region.status, SupportRegionStatus::kPolygon)
        << supportRegionStatusName(region.status);
    expectRegionIs(region, rectangle, 1e-6);
    EXPECT_NEAR(polygonArea(region.inner), 4.0 * x * w, 1e-4 * 4.0 * x * w) << beta_degrees;
    double x_found = 0.0;
    for (int i = 0; i < region.inner.size(); ++i) {
      x_found = std::max(x_found, region.inner.vertex(i).x());
    }
    std::printf("[ info ] V-groove, beta %g deg: X = %.7f m (analytic %.7f), %d LPs\n",
                beta_degrees, x_found, x, region.linear_programs);
  }
}

// A foot on the floor at the origin (normal +z, mu_A) and a hand against a wall at (L, 0, h)
// (normal -x, mu_B), both at y = 0, with h >= L mu_B and mu_A mu_B < 1. In the x-z plane, weight
// 1: the wall pushes (-N, f_Bz) with |f_Bz| <= mu_B N, the floor (N, 1 - f_Bz) with
// N <= mu_A (1 - f_Bz), and the moment about y gives c_x = h N + L f_Bz. A linear program in
// (N, f_Bz) whose vertices are (0, 0) and f_Bz = +-mu_B N with N at its bound
// mu_A / (1 +- mu_A mu_B): c_x ranges over [0, max(mu_A (h + L mu_B) / (1 + mu_A mu_B),
// mu_A (h - L mu_B) / (1 - mu_A mu_B))]. The second is the larger here: the wall's friction
// pulling the hand down loads the foot, whose friction then holds a harder push on the wall.
// No moment about z can be made (every lever along x, the y forces cancel) so c_y = 0: the
// region is a segment, beyond the floor contact: leaning on the wall.
TEST(SupportRegion, LeaningOnAWallGivesASegmentBeyondTheFoot) {
  Fixture fixture;
  const double l = 0.3, h = 1.0, mu_a = 0.5, mu_b = 0.5;
  const std::vector<SupportContact> contacts = {
      contactAt(0.0, 0.0, 0.0, Eigen::Vector3d::UnitZ(), mu_a),
      contactAt(l, 0.0, h, -Eigen::Vector3d::UnitX(), mu_b)};
  const SupportRegion& region = fixture.compute(contacts);
  ASSERT_EQ(region.status, SupportRegionStatus::kDegenerate)
      << supportRegionStatusName(region.status);
  ASSERT_EQ(region.inner.size(), 2);
  const double x_max = std::max(mu_a * (h + l * mu_b) / (1.0 + mu_a * mu_b),
                                mu_a * (h - l * mu_b) / (1.0 - mu_a * mu_b));  // 0.46, 0.5667
  const double x0 = std::min(region.inner.vertex(0).x(), region.inner.vertex(1).x());
  const double x1 = std::max(region.inner.vertex(0).x(), region.inner.vertex(1).x());
  EXPECT_NEAR(x0, 0.0, 1e-6);
  EXPECT_NEAR(x1, x_max, 1e-6);
  EXPECT_NEAR(region.inner.vertex(0).y(), 0.0, 1e-6);
  EXPECT_NEAR(region.inner.vertex(1).y(), 0.0, 1e-6);
}

// A single contact holds the weight only straight above it, if the vertical is in its cone.
TEST(SupportRegion, ASingleContactIsAPointOrEmpty) {
  Fixture fixture;
  const Eigen::Vector3d tilted(std::sin(0.2), 0.0, std::cos(0.2));
  const SupportRegion& point = fixture.compute({contactAt(0.3, -0.2, 0.5, tilted, 0.5)});
  ASSERT_EQ(point.status, SupportRegionStatus::kDegenerate);
  ASSERT_EQ(point.inner.size(), 1);
  EXPECT_NEAR(point.inner.vertex(0).x(), 0.3, 1e-6);
  EXPECT_NEAR(point.inner.vertex(0).y(), -0.2, 1e-6);
  // A 60 degree slope with mu = 0.3 < tan 60: the weight cannot be held.
  const Eigen::Vector3d slope(std::sin(kPi / 3.0), 0.0, std::cos(kPi / 3.0));
  EXPECT_EQ(fixture.compute({contactAt(0.0, 0.0, 0.0, slope, 0.3)}).status,
            SupportRegionStatus::kEmpty);
}

TEST(SupportRegion, EmptyRegions) {
  Fixture fixture;
  // Walls all facing +x, low friction: their push cannot be balanced, and their friction alone
  // cannot carry the weight.
  const std::vector<SupportContact> walls = {
      contactAt(0.0, 0.0, 1.0, Eigen::Vector3d::UnitX(), 0.2),
      contactAt(0.0, 0.5, 0.2, Eigen::Vector3d::UnitX(), 0.2),
      contactAt(0.0, -0.5, 0.6, Eigen::Vector3d::UnitX(), 0.2)};
  EXPECT_EQ(fixture.compute(walls).status, SupportRegionStatus::kEmpty);
  // A ceiling only pushes down.
  EXPECT_EQ(fixture
                .compute({contactAt(0.0, 0.0, 2.0, -Eigen::Vector3d::UnitZ(), 1.0),
                          contactAt(1.0, 0.0, 2.0, -Eigen::Vector3d::UnitZ(), 1.0)})
                .status,
            SupportRegionStatus::kEmpty);
  EXPECT_EQ(fixture.compute({}).status, SupportRegionStatus::kEmpty);
}

// Floor under (0, 0, 0) and a ceiling above (1, 0, 1): pushing up harder on the floor and down on
// the ceiling makes a couple of any size, so the CoM can be arbitrarily far toward -x.
TEST(SupportRegion, FloorAndCeilingAreUnbounded) {
  Fixture fixture;
  const SupportRegion& region =
      fixture.compute({contactAt(0.0, 0.0, 0.0, Eigen::Vector3d::UnitZ(), 0.5),
                       contactAt(1.0, 0.0, 1.0, -Eigen::Vector3d::UnitZ(), 0.5),
                       contactAt(1.0, 0.3, 1.0, -Eigen::Vector3d::UnitZ(), 0.5)});
  EXPECT_EQ(region.status, SupportRegionStatus::kUnbounded)
      << supportRegionStatusName(region.status);
  double x_min = 0.0;
  for (int i = 0; i < region.inner.size(); ++i) x_min = std::min(x_min, region.inner.vertex(i).x());
  EXPECT_LT(x_min, -9.0);  // at the box, 10 m from the contacts' centroid
}

TEST(SupportRegion, RefusesInvalidInput) {
  Fixture fixture;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<SupportContact> feet = twoFeet(0.0, 0.0, 1.0);
  auto statusWith = [&](auto change) {
    std::vector<SupportContact> contacts = feet;
    change(contacts);
    return fixture.compute(contacts).status;
  };
  const SupportRegionStatus invalid = SupportRegionStatus::kInvalidInput;
  EXPECT_EQ(statusWith([&](auto& c) { c[3].position.y() = nan; }), invalid);
  EXPECT_EQ(statusWith([&](auto& c) { c[0].normal.z() = nan; }), invalid);
  EXPECT_EQ(statusWith([&](auto& c) { c[1].normal.setZero(); }), invalid);
  EXPECT_EQ(statusWith([&](auto& c) { c[2].friction = nan; }), invalid);
  EXPECT_EQ(statusWith([&](auto& c) { c[2].friction = -0.1; }), invalid);
  EXPECT_EQ(statusWith([&](auto& c) { c.push_back(c[0]); }), invalid);  // 9 > 8 contacts
  SupportRegion& region = fixture.region;
  computeSupportRegion(feet, nan, kGravity, fixture.workspace, region);
  EXPECT_EQ(region.status, invalid);
  computeSupportRegion(feet, kMass, 0.0, fixture.workspace, region);
  EXPECT_EQ(region.status, invalid);
  // And a valid set afterwards is computed as ever.
  EXPECT_EQ(fixture.compute(feet).status, SupportRegionStatus::kPolygon);
  SupportRegion small(8);
  EXPECT_THROW(computeSupportRegion(feet, kMass, kGravity, fixture.workspace, small),
               std::invalid_argument);
}

// The mass and gravity scale every force, so the region does not depend on them.
TEST(SupportRegion, DoesNotDependOnTheWeight) {
  Fixture fixture;
  const Eigen::Vector3d n(std::sin(0.4), 0.1, std::cos(0.4));
  const std::vector<SupportContact> contacts = {
      contactAt(0.0, 0.0, 0.0, n.normalized(), 0.6),
      contactAt(0.4, 0.1, 0.2, Eigen::Vector3d::UnitZ(), 0.4),
      contactAt(0.1, 0.5, 0.1, Eigen::Vector3d::UnitZ(), 0.8)};
  computeSupportRegion(contacts, 70.0, 9.81, fixture.workspace, fixture.region);
  const double area = polygonArea(fixture.region.inner);
  SupportRegion other(kMaxVertices);
  computeSupportRegion(contacts, 3.0, 1.62, fixture.workspace, other);
  EXPECT_NEAR(polygonArea(other.inner), area, 1e-9);
}

// --- Against an independent feasibility test --------------------------------------------------

// Whether forces f_i (3 each) inside the pyramids balance the weight with the CoM at c: the
// least-distance QP min ||f||^2 subject to the balance (moments about the world origin) and the
// pyramids' faces, through the controller's QP solver. A different variable set from the
// projection's (forces, not edge weights) and the pyramids by their faces, not their edges: the
// face between edges j and j + 1 keeps the tangential force along its mid direction
// u = cos(theta) t1 + sin(theta) t2, theta = 2 pi (j + 1/2) / sides, below mu cos(pi / sides) times
// the normal force. The balance's dependent rows (two contacts make no moment about their line)
// are dropped by an SVD first.
enum class Feasibility { kFeasible, kInfeasible, kUnknown };

Feasibility feasible(const std::vector<SupportContact>& contacts, const Eigen::Vector2d& c,
                     int sides) {
  const int count = static_cast<int>(contacts.size());
  Eigen::MatrixXd balance = Eigen::MatrixXd::Zero(6, 3 * count);
  Eigen::VectorXd rhs(6);
  rhs << 0.0, 0.0, 1.0, c.y(), -c.x(), 0.0;  // sum p x f = -(c x (0, 0, -1))
  Eigen::MatrixXd faces = Eigen::MatrixXd::Zero(sides * count, 3 * count);
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d p = contacts[i].position;
    Eigen::Matrix3d skew;
    skew << 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
    balance.block<3, 3>(0, 3 * i).setIdentity();
    balance.block<3, 3>(3, 3 * i) = skew;
    Eigen::Vector3d t1, t2;
    const Eigen::Vector3d n = contacts[i].normal.normalized();
    frictionPyramidTangents(n, t1, t2);
    for (int j = 0; j < sides; ++j) {
      const double theta = 2.0 * kPi * (j + 0.5) / sides;
      const Eigen::Vector3d u = std::cos(theta) * t1 + std::sin(theta) * t2;
      faces.block<1, 3>(sides * i + j, 3 * i) =
          (u - contacts[i].friction * std::cos(kPi / sides) * n).transpose();
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(balance, Eigen::ComputeFullU);
  const Eigen::VectorXd& sigma = svd.singularValues();
  int rank = 0;
  while (rank < sigma.size() && sigma(rank) > 1e-10 * sigma(0)) ++rank;
  const Eigen::MatrixXd u = svd.matrixU();
  if ((u.rightCols(6 - rank).transpose() * rhs).norm() > 1e-9) return Feasibility::kInfeasible;
  QpOptions options;
  options.max_iterations = 2000;
  LeastDistanceQpSolver solver(3 * count, rank, sides * count, options);
  QpProblem& qp = solver.problem();
  qp.A_eq = u.leftCols(rank).transpose() * balance;
  qp.b_eq = u.leftCols(rank).transpose() * rhs;
  qp.A_in = faces;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(3 * count);
  const QpResult result = solver.solve(y);
  if (result.status == QpStatus::kSolved) return Feasibility::kFeasible;
  if (result.engine_code == -1) return Feasibility::kInfeasible;  // DAQP_EXIT_INFEASIBLE
  return Feasibility::kUnknown;
}

std::vector<SupportContact> randomContacts(std::mt19937& rng) {
  std::uniform_int_distribution<int> count(2, 6);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<SupportContact> contacts(count(rng));
  for (SupportContact& contact : contacts) {
    contact.position =
        Eigen::Vector3d(0.6 * unit(rng) - 0.3, 0.6 * unit(rng) - 0.3, 0.4 * unit(rng));
    const double tilt = kPi / 3.0 * unit(rng), azimuth = 2.0 * kPi * unit(rng);
    contact.normal = Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                     std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
    contact.friction = 0.3 + 0.7 * unit(rng);
  }
  return contacts;
}

// Points inside the inner polygon by more than the band must be feasible, points outside the
// outer one by more than the band infeasible; an empty region has no feasible point.
TEST(SupportRegion, AgreesWithAnIndependentFeasibilityTestOnRandomContacts) {
  Fixture fixture;
  const int sides = fixture.workspace.options().pyramid_sides;
  constexpr double kBand = 1e-4;  // m
  constexpr int kGrid = 25;
  std::mt19937 rng(20080801);
  int sets = 0, polygons = 0, empties = 0, degenerate = 0, inside = 0, outside = 0, band = 0,
      unknown = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<SupportContact> contacts = randomContacts(rng);
    const SupportRegion& region = fixture.compute(contacts);
    ++sets;
    ASSERT_TRUE(region.status == SupportRegionStatus::kPolygon ||
                region.status == SupportRegionStatus::kDegenerate ||
                region.status == SupportRegionStatus::kEmpty)
        << trial << ": " << supportRegionStatusName(region.status);
    polygons += region.status == SupportRegionStatus::kPolygon;
    empties += region.status == SupportRegionStatus::kEmpty;
    degenerate += region.status == SupportRegionStatus::kDegenerate;
    // The grid: the outer polygon's box widened by 0.1 m, or the contacts' box for an empty one.
    Eigen::Vector2d low(1e9, 1e9), high(-1e9, -1e9);
    const ConvexPolygon& frame = region.outer;
    for (int i = 0; i < frame.size(); ++i) {
      low = low.cwiseMin(frame.vertex(i));
      high = high.cwiseMax(frame.vertex(i));
    }
    if (frame.empty()) {
      for (const SupportContact& c : contacts) {
        low = low.cwiseMin(c.position.head<2>());
        high = high.cwiseMax(c.position.head<2>());
      }
    }
    low.array() -= 0.1;
    high.array() += 0.1;
    for (int ix = 0; ix < kGrid; ++ix) {
      for (int iy = 0; iy < kGrid; ++iy) {
        const Eigen::Vector2d c(low.x() + (high.x() - low.x()) * ix / (kGrid - 1),
                                low.y() + (high.y() - low.y()) * iy / (kGrid - 1));
        const bool in = signedDistance(region.inner, c) > kBand;
        const bool out = region.outer.empty() || signedDistance(region.outer, c) < -kBand;
        if (!in && !out) {
          ++band;
          continue;
        }
        const Feasibility truth = feasible(contacts, c, sides);
        if (truth == Feasibility::kUnknown) {
          ++unknown;
          continue;
        }
        if (in) {
          ++inside;
          EXPECT_EQ(truth, Feasibility::kFeasible) << "set " << trial << ", c " << c.transpose();
        } else {
          ++outside;
          EXPECT_EQ(truth, Feasibility::kInfeasible) << "set " << trial << ", c " << c.transpose();
        }
      }
    }
  }
  std::printf(
      "[ info ] %d random sets (%d polygons, %d degenerate, %d empty): %d grid points inside, "
      "%d outside checked, %d in the %g m band, %d undecided by the QP\n",
      sets, polygons, degenerate, empties, inside, outside, band, kBand, unknown);
  EXPECT_EQ(unknown, 0);
  EXPECT_GT(polygons, 5);
  EXPECT_GT(inside, 100);
}

// --- Time ---------------------------------------------------------------------------------------

double microsecondsPerRegion(const std::vector<SupportContact>& contacts, Fixture& fixture,
                             int& lps) {
  fixture.compute(contacts);
  constexpr int kRuns = 200;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kRuns; ++k) fixture.compute(contacts);
  const auto stop = std::chrono::steady_clock::now();
  lps = fixture.region.linear_programs;
  return std::chrono::duration<double, std::micro>(stop - start).count() / kRuns;
}

TEST(SupportRegion, TimeOfOneComputation) {
  Fixture fixture;
  int lps = 0;
  const double feet = microsecondsPerRegion(twoFeet(0.35, 0.12, 1.0), fixture, lps);
  std::printf("[ info ] two feet (8 contacts): %.1f us per region, %d LPs\n", feet, lps);
  std::mt19937 rng(6);
  std::vector<SupportContact> six;
  do {
    six = randomContacts(rng);
  } while (six.size() != 6 || fixture.compute(six).status != SupportRegionStatus::kPolygon);
  const double random = microsecondsPerRegion(six, fixture, lps);
  std::printf("[ info ] 6 random contacts: %.1f us per region, %d LPs, %d vertices\n", random, lps,
              fixture.region.inner.size());
}

}  // namespace
}  // namespace vh
