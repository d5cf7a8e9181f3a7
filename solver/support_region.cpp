#include "solver/support_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "api.h"    // DAQP's C interface (csrc/include of its sources): set-up, solve
#include "utils.h"  // daqp_update_ldp: new data for a workspace that is set up

namespace vh {
namespace {

constexpr int kRows = 6;  // force and moment balance
constexpr double kPi = 3.14159265358979323846;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

}  // namespace

const char* supportRegionStatusName(SupportRegionStatus status) {
  switch (status) {
    case SupportRegionStatus::kPolygon:
      return "polygon";
    case SupportRegionStatus::kDegenerate:
      return "degenerate";
    case SupportRegionStatus::kEmpty:
      return "empty";
    case SupportRegionStatus::kUnbounded:
      return "unbounded";
    case SupportRegionStatus::kVertexLimit:
      return "vertex limit";
    case SupportRegionStatus::kInvalidInput:
      return "invalid input";
    case SupportRegionStatus::kSolverFailed:
      return "solver failed";
  }
  return "unknown";
}

void frictionPyramidTangents(const Eigen::Vector3d& normal, Eigen::Vector3d& t1,
                             Eigen::Vector3d& t2) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d seed =
      std::abs(n.x()) > std::sqrt(0.5) ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  t1 = (seed - seed.dot(n) * n).normalized();
  t2 = n.cross(t1);
}

SupportRegion::SupportRegion(int max_vertices) : inner(max_vertices), outer(2 * max_vertices) {}

// The LP, in DAQP's layout: variables x = [c (2); lambda (sides per contact)], simple bounds on
// all of them, and the 6 equalities as general constraints with upper = lower.
struct SupportRegionWorkspace::Lp {
  DAQPSettings settings{};
  DAQPProblem qp{};
  DAQPWorkspace work{};
  Eigen::Matrix<double, kRows, Eigen::Dynamic> A;  // the balance, one column per variable
  Eigen::Matrix<double, kRows, 1> b;
  Eigen::Matrix<double, kRows, Eigen::Dynamic, Eigen::RowMajor> M;  // the reduced rows
  Eigen::VectorXd upper, lower, cost, x, zero;
  Eigen::VectorXi sense;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kRows, kRows>> rows;
};

SupportRegionWorkspace::SupportRegionWorkspace(int max_contacts, int max_vertices,
                                               const SupportRegionOptions& options)
    : max_contacts_(max_contacts),
      max_vertices_(max_vertices),
      options_(options),
      lp_(std::make_unique<Lp>()),
      vertex_(2, max_vertices),
      direction_(2, max_vertices),
      offset_(max_vertices),
      edge_gap_(max_vertices),
      apex_(2, max_vertices) {
  if (max_contacts < 1 || max_vertices < 3) {
    throw std::invalid_argument(
        "SupportRegionWorkspace: needs max_contacts >= 1, max_vertices >= 3");
  }
  if (options.pyramid_sides < 3 || !(options.relative_area_tolerance >= 0.0) ||
      !(options.length_tolerance > 0.0) || !(options.bound > 0.0) ||
      !std::isfinite(options.bound) || !(options.lp_tolerance > 0.0) ||
      options.lp_max_iterations < 1) {
    throw std::invalid_argument("SupportRegionWorkspace: invalid options");
  }
  const int n = 2 + options.pyramid_sides * max_contacts;
  const int m = n + kRows;
  Lp& lp = *lp_;
  lp.A = Eigen::Matrix<double, kRows, Eigen::Dynamic>::Zero(kRows, n);
  lp.b.setZero();
  lp.M = Eigen::Matrix<double, kRows, Eigen::Dynamic, Eigen::RowMajor>::Zero(kRows, n);
  lp.upper = Eigen::VectorXd::Zero(m);
  lp.lower = Eigen::VectorXd::Zero(m);
  lp.upper.head(n).setConstant(DAQP_INF);
  lp.lower.head(2).setConstant(-DAQP_INF);
  lp.cost = Eigen::VectorXd::Zero(n);
  lp.cost(0) = -1.0;  // valid data for the set-up: maximize c_x
  lp.x = Eigen::VectorXd::Zero(n);
  lp.zero = Eigen::VectorXd::Zero(n);
  lp.sense = Eigen::VectorXi::Zero(m);
  lp.sense.tail(kRows).setConstant(DAQP_ACTIVE | DAQP_IMMUTABLE);

  daqp_default_settings(&lp.settings);
  lp.settings.primal_tol = options.lp_tolerance;
  lp.settings.iter_limit = options.lp_max_iterations;
  // The rows change with every contact set; they are reduced here (see computeSupportRegion).
  lp.settings.eq_reduction = DAQP_EQ_REDUCTION_OFF;

  DAQPProblem& qp = lp.qp;
  qp.n = n;
  qp.m = m;
  qp.ms = n;
  qp.H = nullptr;  // with f: an LP, solved by DAQP's proximal-point iterations
  qp.f = lp.cost.data();
  qp.A = lp.M.data();
  qp.bupper = lp.upper.data();
  qp.blower = lp.lower.data();
  qp.sense = lp.sense.data();
  qp.break_points = nullptr;
  qp.nh = 0;
  qp.problem_type = 0;

  lp.work.settings = &lp.settings;  // ours: DAQP must not free it
  const int flag = setup_daqp(&qp, &lp.work, nullptr);
  if (flag < 0) {
    lp.work.settings = nullptr;
    throw std::runtime_error("SupportRegionWorkspace: setup_daqp failed with exit flag " +
                             std::to_string(flag));
  }
}

SupportRegionWorkspace::~SupportRegionWorkspace() {
  DAQPWorkspace& work = lp_->work;
  work.settings = nullptr;
  free_daqp_workspace(&work);
  free_daqp_ldp(&work);
}

namespace {

// Removes the vertices within tolerance of the segment between their neighbours (an LP along the
// normal of a true edge may return a point inside it; a segment found from three directions has
// its middle point).
void dropCollinear(ConvexPolygon& polygon, double tolerance) {
  for (int i = 0; polygon.size() >= 3 && i < polygon.size();) {
    const int n = polygon.size();
    const Eigen::Vector2d a = polygon.vertex((i + n - 1) % n), v = polygon.vertex(i),
                          b = polygon.vertex((i + 1) % n);
    const Eigen::Vector2d d = b - a;
    const double length2 = d.squaredNorm();
    const double t = length2 > 0.0 ? (v - a).dot(d) / length2 : 0.0;
    if (t >= 0.0 && t <= 1.0 && (a + t * d - v).norm() <= tolerance) {
      for (int k = i; k + 1 < n; ++k) polygon.set(k, polygon.vertex(k + 1));
      polygon.pop();
      i = 0;  // a removal can make a neighbour removable
    } else {
      ++i;
    }
  }
}

// The outcome of one LP along a direction.
struct Extreme {
  int exit_flag = 0;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
};

}  // namespace

void computeSupportRegion(const std::vector<SupportContact>& contacts, double mass, double gravity,
                          SupportRegionWorkspace& workspace, SupportRegion& region) {
  const SupportRegionOptions& options = workspace.options_;
  const int max_vertices = workspace.max_vertices_;
  if (region.inner.capacity() < max_vertices || region.outer.capacity() < 2 * max_vertices) {
    throw std::invalid_argument("computeSupportRegion: the region is smaller than the workspace");
  }
  region.inner.clear();
  region.outer.clear();
  region.linear_programs = 0;
  region.lp_exit_flag = 0;

  const int count = static_cast<int>(contacts.size());
  bool valid = count <= workspace.max_contacts_ && std::isfinite(mass) && mass > 0.0 &&
               std::isfinite(gravity) && gravity > 0.0;
  for (const SupportContact& contact : contacts) {
    valid = valid && finite(contact.position) && finite(contact.normal) &&
            contact.normal.norm() > 1e-9 && std::isfinite(contact.friction) &&
            contact.friction >= 0.0;
  }
  if (!valid) {
    region.status = SupportRegionStatus::kInvalidInput;
    return;
  }
  if (count == 0) {
    region.status = SupportRegionStatus::kEmpty;
    return;
  }

  // Positions relative to the contacts' centroid (the moments' conditioning, and the box's
  // centre).
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const SupportContact& contact : contacts) centroid += contact.position;
  centroid /= count;
  const Eigen::Vector2d origin = centroid.head<2>();

  // The balance in units of the weight: sum e_ij lambda_ij = (0, 0, 1) and
  // sum (p_i - o) x e_ij lambda_ij + (c - o) x (0, 0, -1) = 0, the last term (-c_y, c_x, 0).
  SupportRegionWorkspace::Lp& lp = *workspace.lp_;
  const int sides = options.pyramid_sides;
  const int n = static_cast<int>(lp.A.cols());
  lp.A.setZero();
  lp.A(3, 1) = -1.0;
  lp.A(4, 0) = 1.0;
  for (int i = 0; i < count; ++i) {
    const SupportContact& contact = contacts[i];
    const Eigen::Vector3d normal = contact.normal.normalized();
    Eigen::Vector3d t1, t2;
    frictionPyramidTangents(normal, t1, t2);
    const Eigen::Vector3d arm = contact.position - centroid;
    for (int j = 0; j < sides; ++j) {
      const double angle = 2.0 * kPi * j / sides;
      const Eigen::Vector3d edge =
          normal + contact.friction * (std::cos(angle) * t1 + std::sin(angle) * t2);
      const int column = 2 + i * sides + j;
      lp.A.block<3, 1>(0, column) = edge;
      lp.A.block<3, 1>(3, column) = arm.cross(edge);
    }
  }
  lp.b << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;

  // The equalities on an orthonormal basis of their row space: a dependent row (a single
  // contact has no moment about its own normal to balance, contacts in a line none about the
  // line) becomes a zero row, which must have a zero right-hand side or no force balances.
  lp.rows.compute(lp.A * lp.A.transpose());
  const double largest = lp.rows.eigenvalues().maxCoeff();
  for (int k = 0; k < kRows; ++k) {
    const double eigenvalue = lp.rows.eigenvalues()(k);
    const auto basis = lp.rows.eigenvectors().col(k);
    const double rhs = basis.dot(lp.b);
    if (eigenvalue > 1e-12 * largest) {
      const double norm = std::sqrt(eigenvalue);
      lp.M.row(k).noalias() = basis.transpose() * lp.A;  // (noalias: no temporary)
      lp.M.row(k) /= norm;
      lp.upper(n + k) = lp.lower(n + k) = rhs / norm;
    } else {
      if (std::abs(rhs) > 1e-9) {
        region.status = SupportRegionStatus::kEmpty;
        return;
      }
      lp.M.row(k).setZero();
      lp.upper(n + k) = lp.lower(n + k) = 0.0;
    }
  }
  // The box around the centroid, and lambda >= 0 (the columns of absent contacts are zero).
  const double bound = options.bound;
  lp.upper.head(2).setConstant(bound);
  lp.lower.head(2).setConstant(-bound);
  lp.upper.segment(2, n - 2).setConstant(DAQP_INF);
  lp.lower.segment(2, n - 2).setZero();

  DAQPWorkspace& work = lp.work;
  int update = daqp_update_ldp(DAQP_UPDATE_M | DAQP_UPDATE_d | DAQP_UPDATE_sense, &work, &lp.qp);
  bool unbounded = false;
  // One LP: maximize direction . c. The first LP of a region starts cold (so that a region
  // depends only on its contacts, never on the regions before it); each later one from the last
  // one's working set and point, whose directions are neighbours (15-30% less time measured on
  // the tests' two feet and six contacts).
  auto extreme = [&](const Eigen::Vector2d& direction) {
    Extreme out;
    ++region.linear_programs;
    if (update < 0) {
      out.exit_flag = update;
      return out;
    }
    lp.cost.setZero();
    lp.cost.head(2) = -direction;
    if (region.linear_programs == 1) {
      lp.sense.head(n).setZero();
      update = daqp_update_ldp(DAQP_UPDATE_sense, &work, &lp.qp);
      if (update < 0) {
        out.exit_flag = update;
        return out;
      }
      daqp_set_primal_start(&work, lp.zero.data());
    }
    DAQPResult result{};
    result.x = lp.x.data();
    result.lam = nullptr;
    daqp_solve(&result, &work);
    out.exit_flag = result.exitflag;
    out.c = lp.x.head(2);
    if (result.exitflag > 0 && out.c.cwiseAbs().maxCoeff() >= bound * (1.0 - 1e-9)) {
      unbounded = true;
    }
    return out;
  };

  Eigen::Matrix2Xd& vertex = workspace.vertex_;
  Eigen::Matrix2Xd& direction = workspace.direction_;
  Eigen::VectorXd& offset = workspace.offset_;
  Eigen::VectorXd& gap = workspace.edge_gap_;
  Eigen::Matrix2Xd& apex = workspace.apex_;
  const double tolerance = options.length_tolerance;
  const double infinity = std::numeric_limits<double>::infinity();
  int size = 0;

  // The triangle beyond edge e (vertex e to e + 1) that the two vertices' supporting lines close.
  auto measure = [&](int e) {
    const int f = (e + 1) % size;
    const Eigen::Vector2d a = vertex.col(e), b = vertex.col(f);
    if ((b - a).norm() <= tolerance) {
      // Both directions have the same extreme point, so every direction between them has it too.
      gap(e) = 0.0;
      return;
    }
    const double det = cross(direction.col(e), direction.col(f));
    if (det <= 1e-12) {
      gap(e) = infinity;  // the lines do not close a triangle: this edge must be tested
      return;
    }
    const Eigen::Vector2d w((offset(e) * direction(1, f) - offset(f) * direction(1, e)) / det,
                            (direction(0, e) * offset(f) - direction(0, f) * offset(e)) / det);
    apex.col(e) = w;
    gap(e) = std::max(0.0, 0.5 * cross(b - a, a - w));
  };

  auto fail = [&](const Extreme& found, SupportRegionStatus status) {
    region.lp_exit_flag = found.exit_flag;
    region.status = status;
  };

  // Three directions 120 degrees apart: the outer polygon is a triangle from the start.
  for (int k = 0; k < 3; ++k) {
    const double angle = kPi / 2.0 + 2.0 * kPi * k / 3.0;
    const Eigen::Vector2d a(std::cos(angle), std::sin(angle));
    const Extreme found = extreme(a);
    if (found.exit_flag <= 0) {
      fail(found, k == 0 && found.exit_flag == DAQP_EXIT_INFEASIBLE
                      ? SupportRegionStatus::kEmpty
                      : SupportRegionStatus::kSolverFailed);
      return;
    }
    region.lp_exit_flag = found.exit_flag;
    vertex.col(size) = found.c;
    direction.col(size) = a;
    offset(size) = a.dot(found.c);
    ++size;
  }
  for (int e = 0; e < size; ++e) measure(e);

  bool vertex_limit = false;
  for (;;) {
    double total = 0.0, area = 0.0;
    int widest = -1;
    for (int e = 0; e < size; ++e) {
      total += gap(e);
      area += cross(vertex.col(e), vertex.col((e + 1) % size));
      if (gap(e) > 0.0 && (widest < 0 || gap(e) > gap(widest))) widest = e;
    }
    area *= 0.5;
    if (widest < 0 || total <= options.relative_area_tolerance * area) break;
    if (size == max_vertices) {
      vertex_limit = true;
      break;
    }
    const int next = (widest + 1) % size;
    const Eigen::Vector2d edge = vertex.col(next) - vertex.col(widest);
    const Eigen::Vector2d a = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    const Extreme found = extreme(a);
    if (found.exit_flag <= 0) {
      fail(found, SupportRegionStatus::kSolverFailed);
      return;
    }
    region.lp_exit_flag = found.exit_flag;
    if (a.dot(found.c - vertex.col(widest)) <= tolerance) {
      gap(widest) = 0.0;  // the edge's line supports the region: the edge is exact
      continue;
    }
    // Insert the new vertex after vertex widest.
    const int at = widest + 1;
    for (int i = size; i > at; --i) {
      vertex.col(i) = vertex.col(i - 1);
      direction.col(i) = direction.col(i - 1);
      offset(i) = offset(i - 1);
      gap(i) = gap(i - 1);
      apex.col(i) = apex.col(i - 1);
    }
    vertex.col(at) = found.c;
    direction.col(at) = a;
    offset(at) = a.dot(found.c);
    ++size;
    measure(widest);
    measure(at);
  }

  // Out, in world coordinates: the inner polygon without repeated vertices, and the outer one
  // with each unproven edge's apex (an edge whose lines close no triangle has none: then the
  // outer polygon is only a bound where those edges were proven).
  for (int e = 0; e < size; ++e) {
    const Eigen::Vector2d v = vertex.col(e) + origin;
    const bool repeated = !region.inner.empty() &&
                          (region.inner.vertex(region.inner.size() - 1) - v).norm() <= tolerance;
    if (!repeated) region.inner.push(v);
    if (region.outer.empty() ||
        (region.outer.vertex(region.outer.size() - 1) - v).norm() > tolerance) {
      region.outer.push(v);
    }
    if (gap(e) > 0.0 && std::isfinite(gap(e))) region.outer.push(apex.col(e) + origin);
  }
  auto dropWrap = [&](ConvexPolygon& polygon) {
    if (polygon.size() > 1 &&
        (polygon.vertex(polygon.size() - 1) - polygon.vertex(0)).norm() <= tolerance) {
      polygon.pop();
    }
  };
  dropWrap(region.inner);
  dropWrap(region.outer);
  dropCollinear(region.inner, tolerance);
  dropCollinear(region.outer, tolerance);

  if (unbounded) {
    region.status = SupportRegionStatus::kUnbounded;
  } else if (vertex_limit) {
    region.status = SupportRegionStatus::kVertexLimit;
  } else if (region.inner.size() < 3 || polygonArea(region.inner) <= tolerance * tolerance) {
    region.status = SupportRegionStatus::kDegenerate;
  } else {
    region.status = SupportRegionStatus::kPolygon;
  }
}

}  // namespace vh
