// The static-equilibrium support region of the CoM (Bretl, Lall, "Testing static equilibrium for
// legged robots", IEEE TRO 2008): the horizontal CoM positions (x, y) at which forces inside the
// contacts' friction cones balance gravity, for contacts anywhere (a foot on a step, a hand on a
// table), not only on flat ground where it is the convex hull of the contact points.
//
// Static equilibrium with contact forces f_i at p_i and the weight m g at the CoM c:
//   sum f_i = (0, 0, m g),   sum p_i x f_i + c x (0, 0, -m g) = 0.
// Both sides are linear in (c, f) and homogeneous in f and m g, so the region does not depend on
// m g (> 0): the forces are solved for in units of the weight. Each friction cone is replaced by
// the inscribed pyramid of SupportRegionOptions::pyramid_sides edges on the cone's surface
// (f_i = sum_j lambda_ij e_ij, lambda >= 0), a subset of the cone, so the region computed is an
// inner approximation of the true cone's region (at 8 sides the pyramid holds a tangential force
// up to mu cos(pi/8) = 0.92 mu in every direction).
//
// The region is the projection on c of the polytope of feasible (c, lambda), found by iterative
// projection: an inner polygon of extreme points, each the solution of the linear program
// "maximize a . c over feasible (c, lambda)" along a direction a, and an outer polygon of the
// supporting lines a . c <= a . c*(a) those solutions give. Each step solves the LP along the
// outward normal of the inner edge whose triangle between the two polygons has the largest area,
// which adds a vertex or proves the edge exact, until the area between the polygons is small.
// The true (pyramid) region lies between the two polygons. The LPs are solved by DAQP's
// proximal-point LP mode (H = NULL), on the equalities reduced to an orthonormal basis of their
// row space (contacts in a line, or a single one, give dependent equalities).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "solver/convex_polygon.hpp"

namespace vh {

struct SupportContact {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // world, into the body (normalized here)
  double friction = 1.0;                               // Coulomb mu, >= 0
};

// The tangent directions of the pyramid at a contact: t1 the projection of world x on the
// tangent plane (of world y when the normal is within 45 degrees of x), t2 = normal x t1. Edge j
// of the pyramid is normal + mu (cos(2 pi j / sides) t1 + sin(2 pi j / sides) t2).
void frictionPyramidTangents(const Eigen::Vector3d& normal, Eigen::Vector3d& t1,
                             Eigen::Vector3d& t2);

struct SupportRegionOptions {
  int pyramid_sides = 8;  // >= 3
  // Stop when area(outer) - area(inner) <= relative_area_tolerance * area(inner) (relative: the
  // region of two feet is ~0.1 m^2, a hand on a table can make it metres wide). A segment or a
  // point stops when every edge is proven exact.
  double relative_area_tolerance = 1e-4;
  // A new extreme point less than this (m) beyond its edge proves the edge exact; also the
  // distance within which two vertices are one.
  double length_tolerance = 1e-7;
  // The CoM is searched within this half-width (m) around the contacts' centroid: a region that
  // reaches it is reported kUnbounded (clipped to the box).
  double bound = 10.0;
  // DAQP's primal tolerance and iteration limit, per LP.
  double lp_tolerance = 1e-10;
  int lp_max_iterations = 2000;
};

enum class SupportRegionStatus {
  kPolygon,       // a region with an inside; inner and outer hold it within the tolerance
  kDegenerate,    // a region without area: a point or a segment (inner holds it)
  kEmpty,         // no CoM position is in static equilibrium (or no contact)
  kUnbounded,     // the region reaches the bound: inner and outer hold it clipped to the box
  kVertexLimit,   // the workspace's vertices ran out before the tolerance was met
  kInvalidInput,  // NaN or inf, a zero normal, mu < 0, m g <= 0, too many contacts
  kSolverFailed,  // an LP failed (SupportRegion::lp_exit_flag says how)
};

// "polygon", "degenerate", "empty", ... (for messages and logs).
const char* supportRegionStatusName(SupportRegionStatus status);

struct SupportRegion {
  explicit SupportRegion(int max_vertices);

  SupportRegionStatus status = SupportRegionStatus::kEmpty;
  ConvexPolygon inner;      // extreme points found: every point of it is in the region
  ConvexPolygon outer;      // the supporting lines' polygon: the region lies inside it
  int linear_programs = 0;  // LPs solved by the last computation
  int lp_exit_flag = 0;  // DAQP's exit flag of the last LP (DAQP_EXIT_*: 1 optimal, -1 infeasible)
};

// Everything a computation needs, allocated once: DAQP's workspace, set up for max_contacts
// contacts of options.pyramid_sides edges (fewer contacts leave columns at zero), and the
// projection's lists for max_vertices vertices of the inner polygon. Not to be shared between
// threads; instances are independent.
class SupportRegionWorkspace {
 public:
  // Throws std::invalid_argument for max_contacts < 1, max_vertices < 3 or invalid options,
  // std::runtime_error if DAQP cannot be set up.
  SupportRegionWorkspace(int max_contacts, int max_vertices, const SupportRegionOptions& options);
  ~SupportRegionWorkspace();
  SupportRegionWorkspace(const SupportRegionWorkspace&) = delete;
  SupportRegionWorkspace& operator=(const SupportRegionWorkspace&) = delete;

  int maxContacts() const { return max_contacts_; }
  int maxVertices() const { return max_vertices_; }
  const SupportRegionOptions& options() const { return options_; }

 private:
  friend void computeSupportRegion(const std::vector<SupportContact>&, double, double,
                                   SupportRegionWorkspace&, SupportRegion&);
  struct Lp;  // DAQP's structs and the LP's data (its C headers stay out of this one)

  const int max_contacts_, max_vertices_;
  const SupportRegionOptions options_;
  std::unique_ptr<Lp> lp_;
  // The projection, vertex i of the inner polygon (counter-clockwise, relative to the contacts'
  // centroid) with its supporting line direction . c <= offset, and edge i from vertex i to i + 1.
  Eigen::Matrix2Xd vertex_, direction_;
  Eigen::VectorXd offset_, edge_gap_;  // edge_gap_: its triangle's area, 0 once proven exact
  Eigen::Matrix2Xd apex_;              // the triangle's third vertex
};

// The support region of the contacts for a body of weight mass * gravity (gravity along -z, both
// > 0), into region (world x, y). Allocates nothing once the workspace and region are sized
// (region's inner needs the workspace's max_vertices, outer twice that; a smaller region throws
// std::invalid_argument). Never throws for a bad contact set or numerical trouble:
// region.status says.
void computeSupportRegion(const std::vector<SupportContact>& contacts, double mass, double gravity,
                          SupportRegionWorkspace& workspace, SupportRegion& region);

}  // namespace vh
