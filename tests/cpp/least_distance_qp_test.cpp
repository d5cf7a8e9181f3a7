#include "solver/least_distance_qp.hpp"

#include <gtest/gtest.h>
#include <nlopt.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace vh {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Objective(const Eigen::VectorXd& y, const Eigen::VectorXd& target) {
  return 0.5 * (y - target).squaredNorm();
}

Eigen::MatrixXd RandomMatrix(int rows, int cols, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j) {
    for (int i = 0; i < rows; ++i) m(i, j) = normal(rng);
  }
  return m;
}

Eigen::VectorXd RandomVector(int size, double scale, std::mt19937& rng) {
  return scale * RandomMatrix(size, 1, rng);
}

// The controller's size.
constexpr int kN = 48;
constexpr int kMeq = 6;
constexpr int kMin = 32;

// Feasible by construction: y_feasible satisfies the equalities exactly and every inequality and
// bound with a positive slack; every fifth variable has no lower bound, every seventh no upper
// one. The target lies far enough away that many constraints are active at the solution.
struct RandomProblem {
  QpProblem problem;
  Eigen::VectorXd y_feasible;
};

RandomProblem MakeRandomProblem(std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  RandomProblem out;
  QpProblem& p = out.problem;
  out.y_feasible = RandomVector(kN, 1.0, rng);
  p.A_eq = RandomMatrix(kMeq, kN, rng);
  p.b_eq = p.A_eq * out.y_feasible;
  p.A_in = RandomMatrix(kMin, kN, rng);
  p.b_in = p.A_in * out.y_feasible;
  for (int i = 0; i < kMin; ++i) p.b_in(i) += 0.01 + uniform(rng);
  p.lower.resize(kN);
  p.upper.resize(kN);
  for (int j = 0; j < kN; ++j) {
    p.lower(j) = j % 5 == 0 ? -kInf : out.y_feasible(j) - 0.01 - uniform(rng);
    p.upper(j) = j % 7 == 0 ? kInf : out.y_feasible(j) + 0.01 + uniform(rng);
  }
  p.target = out.y_feasible + RandomVector(kN, 3.0, rng);
  return out;
}

void CopyInto(const QpProblem& from, QpProblem& to) {
  to.target = from.target;
  to.A_eq = from.A_eq;
  to.b_eq = from.b_eq;
  to.A_in = from.A_in;
  to.b_in = from.b_in;
  to.lower = from.lower;
  to.upper = from.upper;
}

// The residual of the KKT stationarity condition computed from the solver's multipliers, and
// their signs: an independent check of the layout documented in the header.
void ExpectConsistentMultipliers(const LeastDistanceQpSolver& solver, const Eigen::VectorXd& y,
                                 double tolerance) {
  const QpProblem& p = solver.problem();
  const int n = solver.numVariables();
  const int m_in = solver.numInequalities();
  const Eigen::VectorXd& lambda = solver.equalityMultipliers();
  const Eigen::VectorXd& mu = solver.inequalityMultipliers();
  ASSERT_EQ(lambda.size(), solver.numEqualities());
  ASSERT_EQ(mu.size(), m_in + 2 * n);
  EXPECT_GE(mu.minCoeff(), 0.0);
  const Eigen::VectorXd stationarity = y - p.target + p.A_eq.transpose() * lambda +
                                       p.A_in.transpose() * mu.head(m_in) - mu.segment(m_in, n) +
                                       mu.tail(n);
  EXPECT_LT(stationarity.cwiseAbs().maxCoeff(), tolerance);
}

TEST(LeastDistanceQp, RejectsBadSizesAndOptions) {
  EXPECT_THROW(LeastDistanceQpSolver(0, 0, 0), std::invalid_argument);
  EXPECT_THROW(LeastDistanceQpSolver(3, -1, 0), std::invalid_argument);
  EXPECT_THROW(LeastDistanceQpSolver(3, 0, -1), std::invalid_argument);
  EXPECT_THROW(LeastDistanceQpSolver(3, 4, 0), std::invalid_argument);
  QpOptions options;
  options.tolerance = 0.0;
  EXPECT_THROW(LeastDistanceQpSolver(3, 1, 1, options), std::invalid_argument);
  options = QpOptions();
  options.kkt_tolerance = std::nan("");
  EXPECT_THROW(LeastDistanceQpSolver(3, 1, 1, options), std::invalid_argument);
  options = QpOptions();
  options.max_iterations = 0;
  EXPECT_THROW(LeastDistanceQpSolver(3, 1, 1, options), std::invalid_argument);

  LeastDistanceQpSolver solver(3, 1, 2);
  EXPECT_EQ(solver.problem().A_eq.rows(), 1);
  EXPECT_EQ(solver.problem().A_in.rows(), 2);
  EXPECT_EQ(solver.problem().lower(0), -kInf);
  EXPECT_EQ(solver.problem().upper(2), kInf);
  Eigen::VectorXd wrong_size = Eigen::VectorXd::Zero(4);
  EXPECT_THROW(solver.solve(wrong_size), std::invalid_argument);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(3);
  solver.problem().b_in.resize(3);
  EXPECT_THROW(solver.solve(y), std::invalid_argument);
}

// (1) Nothing but the objective: the target itself.
TEST(LeastDistanceQp, UnconstrainedGivesTheTarget) {
  LeastDistanceQpSolver solver(5, 0, 0);
  solver.problem().target << 1.0, -2.0, 3.5, 0.0, 1e3;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(5);
  const QpResult result = solver.solve(y);
  ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;
  EXPECT_TRUE(result.message.empty());
  for (int j = 0; j < 5; ++j) EXPECT_EQ(y(j), solver.problem().target(j)) << j;
  EXPECT_EQ(result.stationarity_residual, 0.0);
  EXPECT_LE(result.iterations, 5);
  std::printf("[ info ] unconstrained: %d evaluations, NLopt %s\n", result.iterations,
              nlopt_result_to_string(static_cast<nlopt_result>(result.nlopt_code)));

  // Already at the target: stays there.
  const QpResult again = solver.solve(y);
  ASSERT_EQ(again.status, QpStatus::kSolved) << again.message;
  for (int j = 0; j < 5; ++j) EXPECT_EQ(y(j), solver.problem().target(j)) << j;
}

// (2) Equalities only: the orthogonal projection onto the affine subspace.
TEST(LeastDistanceQp, EqualitiesOnlyGiveTheClosedFormProjection) {
  std::mt19937 rng(7);
  const int n = 9;
  const int m = 4;
  LeastDistanceQpSolver solver(n, m, 0);
  QpProblem& p = solver.problem();
  p.A_eq = RandomMatrix(m, n, rng);
  p.b_eq = RandomVector(m, 1.0, rng);
  p.target = RandomVector(n, 2.0, rng);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  const QpResult result = solver.solve(y);
  ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;

  const Eigen::MatrixXd gram = p.A_eq * p.A_eq.transpose();
  const Eigen::VectorXd lambda = gram.ldlt().solve(p.A_eq * p.target - p.b_eq);
  const Eigen::VectorXd expected = p.target - p.A_eq.transpose() * lambda;
  EXPECT_LT((y - expected).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((solver.equalityMultipliers() - lambda).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(result.equality_residual, 1e-10);
  EXPECT_LT(result.stationarity_residual, 1e-9);
  EXPECT_EQ(solver.inequalityMultipliers().cwiseAbs().maxCoeff(), 0.0);
  std::printf("[ info ] equalities only: %d evaluations\n", result.iterations);
}

// (3a) Projection onto a box: clipping, with mu_lower = lower - y_d and mu_upper = y_d - upper at
// the clipped entries.
TEST(LeastDistanceQp, BoxProjectionClipsWithBoundMultipliers) {
  const int n = 6;
  LeastDistanceQpSolver solver(n, 0, 0);
  QpProblem& p = solver.problem();
  p.lower << -1.0, -1.0, -1.0, -kInf, 0.5, -2.0;
  p.upper << 1.0, 1.0, 1.0, 0.0, kInf, 2.0;
  p.target << -3.0, 0.25, 4.0, 2.0, -1.0, 2.0;  // The last one exactly at its bound.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  const QpResult result = solver.solve(y);
  ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;
  const Eigen::VectorXd expected = p.target.cwiseMax(p.lower).cwiseMin(p.upper);
  EXPECT_LT((y - expected).cwiseAbs().maxCoeff(), 1e-8);

  const Eigen::VectorXd& mu = solver.inequalityMultipliers();  // [lower (n); upper (n)].
  Eigen::VectorXd mu_lower_expected = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd mu_upper_expected = Eigen::VectorXd::Zero(n);
  mu_lower_expected(0) = 2.0;  // lower - y_d.
  mu_lower_expected(4) = 1.5;
  mu_upper_expected(2) = 3.0;  // y_d - upper.
  mu_upper_expected(3) = 2.0;
  EXPECT_LT((mu.head(n) - mu_lower_expected).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((mu.tail(n) - mu_upper_expected).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(result.complementarity, 1e-8);
  ExpectConsistentMultipliers(solver, y, 1e-8);
}

// (3b) Projection onto a halfspace a^T y <= b from outside, a second inequality inactive:
// y = y_d - mu a with mu = (a^T y_d - b) / |a|^2 > 0.
TEST(LeastDistanceQp, HalfspaceProjection) {
  const int n = 4;
  LeastDistanceQpSolver solver(n, 0, 2);
  QpProblem& p = solver.problem();
  const Eigen::Vector4d a(1.0, -2.0, 0.5, 3.0);
  p.A_in.row(0) = a.transpose();
  p.b_in(0) = 1.0;
  p.A_in.row(1) << -1.0, 0.0, 0.0, 0.0;  // y_0 >= -10: inactive.
  p.b_in(1) = 10.0;
  p.target << 2.0, -1.0, 1.0, 1.0;
  const double mu_expected = (a.dot(p.target) - 1.0) / a.squaredNorm();
  ASSERT_GT(mu_expected, 0.0);
  const Eigen::VectorXd expected = p.target - mu_expected * a;

  Eigen::VectorXd y = Eigen::VectorXd::Zero(n);
  const QpResult result = solver.solve(y);
  ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;
  EXPECT_LT((y - expected).cwiseAbs().maxCoeff(), 1e-8);
  const Eigen::VectorXd& mu = solver.inequalityMultipliers();
  EXPECT_NEAR(mu(0), mu_expected, 1e-8);
  EXPECT_EQ(mu(1), 0.0);
  EXPECT_EQ(mu.tail(2 * n).cwiseAbs().maxCoeff(), 0.0);
  ExpectConsistentMultipliers(solver, y, 1e-8);

  // A target inside the halfspace is its own projection, every multiplier zero.
  p.target << 0.0, 1.0, 0.0, 0.0;
  const QpResult inside = solver.solve(y);
  ASSERT_EQ(inside.status, QpStatus::kSolved) << inside.message;
  EXPECT_LT((y - p.target).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(solver.inequalityMultipliers().cwiseAbs().maxCoeff(), 0.0);
}

// (3c) 2-D vertex: y_0 + y_1 <= 1 and y_0 - y_1 <= 0 from y_d = (3, 0). Stationarity
// (0.5 - 3, 0.5) + mu_0 (1, 1) + mu_1 (1, -1) = 0 gives mu = (1, 1.5): both active, at the
// vertex (0.5, 0.5). Loose bounds and a far inequality stay inactive.
TEST(LeastDistanceQp, TwoDimensionalVertex) {
  LeastDistanceQpSolver solver(2, 0, 3);
  QpProblem& p = solver.problem();
  p.A_in << 1.0, 1.0, 1.0, -1.0, -1.0, -1.0;
  p.b_in << 1.0, 0.0, 10.0;
  p.lower << -5.0, -5.0;
  p.upper << 5.0, 5.0;
  p.target << 3.0, 0.0;
  for (const Eigen::Vector2d& start :
       {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-4.0, 4.0), Eigen::Vector2d(9.0, -9.0)}) {
    Eigen::VectorXd y = start;
    const QpResult result = solver.solve(y);
    ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;
    EXPECT_NEAR(y(0), 0.5, 1e-8);
    EXPECT_NEAR(y(1), 0.5, 1e-8);
    const Eigen::VectorXd& mu = solver.inequalityMultipliers();
    EXPECT_NEAR(mu(0), 1.0, 1e-8);
    EXPECT_NEAR(mu(1), 1.5, 1e-8);
    EXPECT_EQ(mu(2), 0.0);
    EXPECT_EQ(mu.tail(4).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_LT(result.stationarity_residual, 1e-8);
    EXPECT_LT(result.complementarity, 1e-8);
    ExpectConsistentMultipliers(solver, y, 1e-8);
    std::printf("[ info ] 2-D vertex from (%g, %g): %d evaluations\n", start(0), start(1),
                result.iterations);
  }
}

// (3d) An equality, an active bound and an active inequality together. n = 3:
// y_0 + y_1 + y_2 = 3, y_2 <= 0.5, y_0 <= 1 (inequality), target (4, 0, 2).
// Guess y_0 = 1, y_2 = 0.5 active, so y_1 = 1.5; stationarity:
//   row 1: (1.5 - 0) + lambda = 0          -> lambda = -1.5,
//   row 0: (1 - 4) + lambda + mu_in = 0    -> mu_in = 4.5 > 0,
//   row 2: (0.5 - 2) + lambda + mu_up = 0  -> mu_up = 3 > 0.
TEST(LeastDistanceQp, EqualityWithActiveBoundAndInequality) {
  LeastDistanceQpSolver solver(3, 1, 1);
  QpProblem& p = solver.problem();
  p.A_eq << 1.0, 1.0, 1.0;
  p.b_eq << 3.0;
  p.A_in << 1.0, 0.0, 0.0;
  p.b_in << 1.0;
  p.upper(2) = 0.5;
  p.target << 4.0, 0.0, 2.0;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(3);
  const QpResult result = solver.solve(y);
  ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;
  EXPECT_LT((y - Eigen::Vector3d(1.0, 1.5, 0.5)).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_NEAR(solver.equalityMultipliers()(0), -1.5, 1e-8);
  const Eigen::VectorXd& mu = solver.inequalityMultipliers();  // [in (1); lower (3); upper (3)]
  EXPECT_NEAR(mu(0), 4.5, 1e-8);
  EXPECT_EQ(mu.segment(1, 3).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(mu(4), 0.0);
  EXPECT_EQ(mu(5), 0.0);
  EXPECT_NEAR(mu(6), 3.0, 1e-8);
  ExpectConsistentMultipliers(solver, y, 1e-8);
}

// The KKT check itself: at a point that is feasible but not optimal the residual is large and
// the status is not kSolved (one evaluation allowed, so NLopt stops at the start point).
TEST(LeastDistanceQp, MaxIterationsIsAFailureWithAMessage) {
  QpOptions options;
  options.max_iterations = 1;
  LeastDistanceQpSolver solver(2, 0, 1, options);
  QpProblem& p = solver.problem();
  p.A_in << 1.0, 0.0;
  p.b_in << 1.0;
  p.target << 3.0, 3.0;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2);
  const QpResult result = solver.solve(y);
  EXPECT_EQ(result.status, QpStatus::kFailed);
  EXPECT_EQ(result.nlopt_code, NLOPT_MAXEVAL_REACHED);
  EXPECT_EQ(result.iterations, 1);
  EXPECT_NE(result.message.find("MAXEVAL"), std::string::npos) << result.message;
  EXPECT_GT(result.stationarity_residual, 1.0);
}

// (4) Random feasible problems of the controller's size, cold and warm started.
TEST(LeastDistanceQp, RandomFeasibleProblemsOfTheControllersSize) {
  std::mt19937 rng(2024);
  LeastDistanceQpSolver solver(kN, kMeq, kMin);
  constexpr int kProblems = 200;
  int max_cold = 0;
  int max_warm = 0;
  long sum_cold = 0;
  long sum_warm = 0;
  long sum_cold_perturbed = 0;
  double max_stationarity = 0.0;
  double max_complementarity = 0.0;
  double max_equality = 0.0;
  double max_violation = 0.0;
  double sum_active = 0.0;
  int roundoff = 0;
  const auto check = [&](const QpResult& result, const Eigen::VectorXd& y,
                         const Eigen::VectorXd& y_feasible) {
    ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;
    EXPECT_LT(result.equality_residual, 1e-6);
    EXPECT_LT(result.inequality_violation, 1e-6);
    EXPECT_LT(result.stationarity_residual, 1e-6);
    EXPECT_LT(result.complementarity, 1e-6);
    EXPECT_LE(Objective(y, solver.problem().target),
              Objective(y_feasible, solver.problem().target) + 1e-12);
    ExpectConsistentMultipliers(solver, y, 1e-6);
    max_stationarity = std::max(max_stationarity, result.stationarity_residual);
    max_complementarity = std::max(max_complementarity, result.complementarity);
    max_equality = std::max(max_equality, result.equality_residual);
    max_violation = std::max(max_violation, result.inequality_violation);
    if (result.nlopt_code == NLOPT_ROUNDOFF_LIMITED) ++roundoff;
  };
  for (int k = 0; k < kProblems; ++k) {
    const RandomProblem random = MakeRandomProblem(rng);
    CopyInto(random.problem, solver.problem());
    Eigen::VectorXd y = Eigen::VectorXd::Zero(kN);
    const QpResult cold = solver.solve(y);
    check(cold, y, random.y_feasible);
    if (HasFatalFailure()) return;
    max_cold = std::max(max_cold, cold.iterations);
    sum_cold += cold.iterations;
    sum_active += static_cast<double>((solver.inequalityMultipliers().array() > 0.0).count());

    // A slightly different next control period: target moved by ~1e-3, start at the last solution.
    solver.problem().target += RandomVector(kN, 1e-3, rng);
    const QpResult warm = solver.solve(y);
    check(warm, y, random.y_feasible);
    if (HasFatalFailure()) return;
    max_warm = std::max(max_warm, warm.iterations);
    sum_warm += warm.iterations;

    Eigen::VectorXd y_cold = Eigen::VectorXd::Zero(kN);
    const QpResult cold_perturbed = solver.solve(y_cold);
    check(cold_perturbed, y_cold, random.y_feasible);
    if (HasFatalFailure()) return;
    sum_cold_perturbed += cold_perturbed.iterations;
    EXPECT_LT((y_cold - y).cwiseAbs().maxCoeff(), 1e-7);
  }
  std::printf(
      "[ info ] %d random problems (n %d, m_eq %d, m_in %d): evaluations cold mean %.2f max %d, "
      "warm mean %.2f max %d (cold on the same perturbed problems: mean %.2f); positive "
      "multipliers mean %.1f; max KKT residuals: equality %.2e, violation %.2e, stationarity "
      "%.2e, complementarity %.2e; NLOPT_ROUNDOFF_LIMITED %d times\n",
      kProblems, kN, kMeq, kMin, static_cast<double>(sum_cold) / kProblems, max_cold,
      static_cast<double>(sum_warm) / kProblems, max_warm,
      static_cast<double>(sum_cold_perturbed) / kProblems, sum_active / kProblems, max_equality,
      max_violation, max_stationarity, max_complementarity, roundoff);
  RecordProperty("max_cold_evaluations", max_cold);
  RecordProperty("max_warm_evaluations", max_warm);
  EXPECT_LE(max_cold, 20);
  EXPECT_LE(max_warm, 20);
}

// (5) No feasible point: not kSolved, with a message.
TEST(LeastDistanceQp, InfeasibleProblemIsNotSolved) {
  {  // y_0 <= -1 and y_0 >= 1.
    LeastDistanceQpSolver solver(2, 0, 2);
    QpProblem& p = solver.problem();
    p.A_in << 1.0, 0.0, -1.0, 0.0;
    p.b_in << -1.0, -1.0;
    p.target << 0.5, 0.5;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(2);
    const QpResult result = solver.solve(y);
    EXPECT_NE(result.status, QpStatus::kSolved);
    EXPECT_GT(result.inequality_violation, 0.5);
    EXPECT_FALSE(result.message.empty());
    std::printf("[ info ] infeasible inequalities: %s\n", result.message.c_str());
  }
  {  // y_0 + y_1 = 5 with both <= 1.
    LeastDistanceQpSolver solver(2, 1, 0);
    QpProblem& p = solver.problem();
    p.A_eq << 1.0, 1.0;
    p.b_eq << 5.0;
    p.upper << 1.0, 1.0;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(2);
    const QpResult result = solver.solve(y);
    EXPECT_NE(result.status, QpStatus::kSolved);
    EXPECT_FALSE(result.message.empty());
    EXPECT_GT(std::max(result.equality_residual, result.inequality_violation), 1.0);
    std::printf("[ info ] infeasible equality and bounds: %s\n", result.message.c_str());
  }
  {  // lower > upper is caught before NLopt.
    LeastDistanceQpSolver solver(2, 0, 0);
    solver.problem().lower << 0.0, 2.0;
    solver.problem().upper << 1.0, 1.0;
    Eigen::VectorXd y = Eigen::VectorXd::Zero(2);
    const QpResult result = solver.solve(y);
    EXPECT_EQ(result.status, QpStatus::kFailed);
    EXPECT_EQ(result.nlopt_code, 0);
    EXPECT_NE(result.message.find("lower[1]"), std::string::npos) << result.message;
  }
}

TEST(LeastDistanceQp, NonFiniteDataFailNamingTheArray) {
  const auto solve_with = [](const char* name, double value) {
    LeastDistanceQpSolver solver(3, 1, 1);
    QpProblem& p = solver.problem();
    p.A_eq << 1.0, 1.0, 1.0;
    p.A_in << 1.0, 0.0, 0.0;
    p.b_in << 1.0;
    const std::string which = name;
    if (which == "target") p.target(1) = value;
    if (which == "A_eq") p.A_eq(0, 2) = value;
    if (which == "b_eq") p.b_eq(0) = value;
    if (which == "A_in") p.A_in(0, 1) = value;
    if (which == "b_in") p.b_in(0) = value;
    if (which == "lower") p.lower(2) = value;
    if (which == "upper") p.upper(0) = value;
    Eigen::VectorXd y(3);
    y << 0.25, 0.5, 0.75;
    const Eigen::VectorXd start = y;
    const QpResult result = solver.solve(y);
    EXPECT_EQ(result.status, QpStatus::kFailed) << name;
    EXPECT_EQ(result.nlopt_code, 0) << name;
    EXPECT_NE(result.message.find(which), std::string::npos) << name << ": " << result.message;
    EXPECT_EQ(y, start) << name;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  solve_with("target", nan);
  solve_with("target", kInf);
  solve_with("A_eq", nan);
  solve_with("b_eq", -kInf);
  solve_with("A_in", nan);
  solve_with("b_in", nan);
  solve_with("lower", nan);
  solve_with("lower", kInf);
  solve_with("upper", nan);
  solve_with("upper", -kInf);
}

// A start point outside the bounds or not finite is not an error.
TEST(LeastDistanceQp, BadStartPointsAreRepaired) {
  LeastDistanceQpSolver solver(2, 0, 1);
  QpProblem& p = solver.problem();
  p.A_in << 1.0, 1.0;
  p.b_in << 1.0;
  p.lower << 0.0, 0.0;
  p.upper << 2.0, 2.0;
  p.target << 2.0, 0.0;
  for (const Eigen::Vector2d& start :
       {Eigen::Vector2d(-5.0, 7.0),
        Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0)}) {
    Eigen::VectorXd y = start;
    const QpResult result = solver.solve(y);
    ASSERT_EQ(result.status, QpStatus::kSolved) << result.message;
    EXPECT_NEAR(y(0), 1.0, 1e-8);
    EXPECT_NEAR(y(1), 0.0, 1e-8);
    // y_1 sits on its lower bound: (1 - 2) + mu_in = 0, (0 - 0) + mu_in - mu_lower_1 = 0.
    EXPECT_NEAR(solver.inequalityMultipliers()(0), 1.0, 1e-8);
    EXPECT_NEAR(solver.inequalityMultipliers()(1 + 1), 1.0, 1e-8);
  }
}

// (6) Four solvers in four threads, each going through the problems in its own order, agree bit
// for bit with one solver going through them serially.
TEST(LeastDistanceQp, ParallelSolversMatchSerialBitForBit) {
  constexpr int kProblems = 24;
  constexpr int kThreads = 4;
  std::mt19937 rng(99);
  std::vector<RandomProblem> problems;
  for (int k = 0; k < kProblems; ++k) problems.push_back(MakeRandomProblem(rng));

  struct Outcome {
    Eigen::VectorXd y;
    QpStatus status = QpStatus::kFailed;
    int iterations = 0;
    double stationarity = 0.0;
  };
  const auto solve_one = [&](LeastDistanceQpSolver& solver, int k) {
    CopyInto(problems[k].problem, solver.problem());
    Outcome outcome;
    outcome.y = Eigen::VectorXd::Zero(kN);
    const QpResult result = solver.solve(outcome.y);
    outcome.status = result.status;
    outcome.iterations = result.iterations;
    outcome.stationarity = result.stationarity_residual;
    return outcome;
  };

  std::vector<Outcome> serial(kProblems);
  {
    LeastDistanceQpSolver solver(kN, kMeq, kMin);
    for (int k = 0; k < kProblems; ++k) serial[k] = solve_one(solver, k);
  }
  std::vector<std::vector<Outcome>> parallel(kThreads, std::vector<Outcome>(kProblems));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      LeastDistanceQpSolver solver(kN, kMeq, kMin);
      for (int i = 0; i < kProblems; ++i) {
        const int k = (i + 5 * t) % kProblems;
        parallel[t][k] = solve_one(solver, k);
      }
    });
  }
  for (auto& thread : threads) thread.join();

  for (int k = 0; k < kProblems; ++k) {
    EXPECT_EQ(serial[k].status, QpStatus::kSolved) << k;
    for (int t = 0; t < kThreads; ++t) {
      EXPECT_EQ(parallel[t][k].status, serial[k].status) << t << " " << k;
      EXPECT_EQ(parallel[t][k].iterations, serial[k].iterations) << t << " " << k;
      EXPECT_EQ(parallel[t][k].stationarity, serial[k].stationarity) << t << " " << k;
      EXPECT_TRUE(parallel[t][k].y == serial[k].y) << t << " " << k;
    }
  }
}

}  // namespace
}  // namespace vh
