// Convex polygons: area, the signed distance to the boundary, and the inward offset, on shapes
// whose answers are known in closed form.
#include "solver/convex_polygon.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <stdexcept>

namespace vh {
namespace {

ConvexPolygon polygonOf(std::initializer_list<Eigen::Vector2d> vertices, int capacity = 16) {
  ConvexPolygon polygon(capacity);
  for (const Eigen::Vector2d& v : vertices) polygon.push(v);
  return polygon;
}

ConvexPolygon unitSquare() {
  return polygonOf({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}});
}

TEST(ConvexPolygon, AreaOfASquareATriangleAndDegenerateOnes) {
  EXPECT_DOUBLE_EQ(polygonArea(unitSquare()), 1.0);
  EXPECT_DOUBLE_EQ(polygonArea(polygonOf({{0.0, 0.0}, {4.0, 0.0}, {0.0, 3.0}})), 6.0);
  EXPECT_EQ(polygonArea(polygonOf({{0.0, 0.0}, {4.0, 0.0}})), 0.0);
  EXPECT_EQ(polygonArea(ConvexPolygon(4)), 0.0);
}

TEST(ConvexPolygon, PushBeyondTheCapacityThrows) {
  ConvexPolygon polygon(1);
  polygon.push({0.0, 0.0});
  EXPECT_THROW(polygon.push({1.0, 0.0}), std::length_error);
}

TEST(ConvexPolygon, SignedDistanceInsideOnAndOutside) {
  const ConvexPolygon square = unitSquare();
  EXPECT_DOUBLE_EQ(signedDistance(square, {0.5, 0.5}), 0.5);
  EXPECT_NEAR(signedDistance(square, {0.9, 0.5}), 0.1, 1e-15);
  EXPECT_EQ(signedDistance(square, {1.0, 0.3}), 0.0);
  EXPECT_DOUBLE_EQ(signedDistance(square, {1.5, 0.5}), -0.5);
  // Beyond a corner: the distance to the corner, not to an edge line.
  EXPECT_DOUBLE_EQ(signedDistance(square, {2.0, 2.0}), -std::sqrt(2.0));
}

TEST(ConvexPolygon, SignedDistanceOfDegeneratePolygons) {
  EXPECT_DOUBLE_EQ(signedDistance(polygonOf({{1.0, 1.0}}), {4.0, 5.0}), -5.0);
  const ConvexPolygon segment = polygonOf({{0.0, 0.0}, {2.0, 0.0}});
  EXPECT_DOUBLE_EQ(signedDistance(segment, {1.0, 3.0}), -3.0);
  EXPECT_DOUBLE_EQ(signedDistance(segment, {-3.0, 4.0}), -5.0);
  EXPECT_EQ(signedDistance(segment, {1.0, 0.0}), 0.0);
  EXPECT_EQ(signedDistance(ConvexPolygon(2), {0.0, 0.0}), -std::numeric_limits<double>::infinity());
}

TEST(ConvexPolygon, ShrinkASquare) {
  ConvexPolygon out(8), scratch(8);
  shrinkPolygon(unitSquare(), 0.1, out, scratch);
  ASSERT_EQ(out.size(), 4);
  EXPECT_NEAR(polygonArea(out), 0.64, 1e-14);
  for (int i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(signedDistance(unitSquare(), out.vertex(i)), 0.1, 1e-14);
  }
  // Shrunk by half its width it vanishes (a point), and beyond that nothing is left.
  shrinkPolygon(unitSquare(), 0.5, out, scratch);
  EXPECT_TRUE(out.empty());
  shrinkPolygon(unitSquare(), 0.7, out, scratch);
  EXPECT_TRUE(out.empty());
  shrinkPolygon(unitSquare(), 0.0, out, scratch);
  EXPECT_NEAR(polygonArea(out), 1.0, 1e-15);
}

// The 3-4-5 right triangle has inradius (3 + 4 - 5) / 2 = 1 and its incentre at (1, 1): shrunk by
// r it is the triangle scaled by (1 - r) about the incentre, of area 6 (1 - r)^2.
TEST(ConvexPolygon, ShrinkATriangleAboutItsIncentre) {
  const ConvexPolygon triangle = polygonOf({{0.0, 0.0}, {4.0, 0.0}, {0.0, 3.0}});
  ConvexPolygon out(6), scratch(6);
  for (double r : {0.1, 0.5, 0.9}) {
    shrinkPolygon(triangle, r, out, scratch);
    ASSERT_EQ(out.size(), 3) << r;
    EXPECT_NEAR(polygonArea(out), 6.0 * (1.0 - r) * (1.0 - r), 1e-12) << r;
    // The right angle's corner moves along the diagonal to (r, r).
    double nearest = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i)
      nearest = std::min(nearest, (out.vertex(i) - Eigen::Vector2d(r, r)).norm());
    EXPECT_LT(nearest, 1e-12) << r;
  }
  shrinkPolygon(triangle, 1.0 + 1e-9, out, scratch);
  EXPECT_TRUE(out.empty());
}

TEST(ConvexPolygon, ShrinkRefusesANegativeMarginAndSmallBuffers) {
  ConvexPolygon out(8), scratch(8), small(4);
  EXPECT_THROW(shrinkPolygon(unitSquare(), -0.1, out, scratch), std::invalid_argument);
  EXPECT_THROW(shrinkPolygon(unitSquare(), std::nan(""), out, scratch), std::invalid_argument);
  EXPECT_THROW(shrinkPolygon(unitSquare(), 0.1, small, scratch), std::invalid_argument);
  // A segment has no inside.
  shrinkPolygon(polygonOf({{0.0, 0.0}, {1.0, 0.0}}), 0.01, out, scratch);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace vh
