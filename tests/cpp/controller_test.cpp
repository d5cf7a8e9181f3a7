// The energy-based two-level controller: the motion constraint's algebra, standing still, and
// the paper's scenarios (acceptance; each scenario runs once per test binary, 10 s).
#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include "model_fixture.hpp"
#include "scenario_metrics.hpp"
#include "simulation/scenario.hpp"

namespace vh::test {
namespace {

// Energies of the bounded tasks from (task, U) pairs, with the CoM's admissible maximum.
TaskEnergies energiesOf(std::initializer_list<std::pair<BoundedTask, double>> potentials,
                        double U_com_max, double U_waist_max = 1e300) {
  TaskEnergies e;
  for (const auto& [task, U] : potentials) e.U[static_cast<int>(task)] = U;
  e.U_max[static_cast<int>(BoundedTask::kCom)] = U_com_max;
  e.U_max[static_cast<int>(BoundedTask::kWaist)] = U_waist_max;
  return e;
}

TEST(MotionConstraint, ShrinksAllLowTargetsByOneAlphaToTheBound) {
  const Eigen::Vector3d com(0, 0, 1), com_target(0.01, 0, 1);
  const Eigen::Vector3d lhand(0, 0.2, 1), lhand_target(2, 0.2, 1.4);
  const Eigen::Vector3d rhand(0, -0.2, 1), rhand_target(2, -0.2, 1.4);
  const double E = 0.1, k_com = 1000.0, k_hand = 400.0, r = 0.05;
  const double U_com = 0.5 * k_com * (com_target - com).squaredNorm();
  const double U_hand = 0.5 * k_hand * (lhand_target - lhand).squaredNorm();
  const MotionConstraintResult c =
      motionConstraint(E,
                       energiesOf({{BoundedTask::kCom, U_com},
                                   {BoundedTask::kLhandPosition, U_hand},
                                   {BoundedTask::kRhandPosition, U_hand}},
                                  0.5 * k_com * r * r),
                       paperTaskLevels(), true);
  EXPECT_NEAR(c.U_com, 0.5 * 1000.0 * 1e-4, 1e-12);
  EXPECT_NEAR(c.U_com_max, 0.5 * 1000.0 * 0.0025, 1e-12);
  EXPECT_NEAR(c.bound, c.U_com_max - E - c.U_com, 1e-12);
  EXPECT_EQ(c.levels, 2);
  ASSERT_TRUE(c.active);
  EXPECT_NEAR(c.alpha, std::sqrt(c.bound / c.U_low), 1e-12);
  EXPECT_EQ(c.level_alpha[0], 1.0) << "the top level is never shrunk";
  EXPECT_EQ(c.level_alpha[1], c.alpha);
  EXPECT_NEAR(c.U_low_constrained, c.bound, 1e-12) << "shrunk targets sit exactly on the bound";
  const Eigen::Vector3d shrunk = shrunkTarget(lhand, lhand_target, c.alpha);
  EXPECT_NEAR(0.5 * k_hand * (shrunk - lhand).squaredNorm() * 2.0, c.bound, 1e-12);
  EXPECT_NEAR(c.level_bound[1], 0.0, 1e-12) << "nothing left below the hands";
  EXPECT_EQ(c.task_alpha[static_cast<int>(BoundedTask::kLhandOrientation)], 1.0)
      << "orientations stay outside the paper's bound";
}

TEST(MotionConstraint, InactiveDoneDisabledAndExhausted) {
  const TaskLevels paper = paperTaskLevels();
  const auto hands = [](double U) { return energiesOf({{BoundedTask::kLhandPosition, U}}, 1.25); };
  EXPECT_EQ(motionConstraint(0.0, hands(0.001), paper, true).alpha, 1.0) << "within the bound";
  EXPECT_EQ(motionConstraint(5.0, hands(0.0), paper, true).alpha, 1.0) << "low tasks done";
  EXPECT_EQ(motionConstraint(0.0, hands(800.0), paper, false).alpha, 1.0) << "disabled";
  const MotionConstraintResult exhausted = motionConstraint(10.0, hands(800.0), paper, true);
  EXPECT_LT(exhausted.bound, 0.0);
  EXPECT_EQ(exhausted.alpha, 0.0) << "no energy left: the hands hold still";
}

TEST(MotionConstraint, ThreeLevelsShrinkInOrderUnderEveryDomainAbove) {
  // CoM > waist > hands and posture: the waist is shrunk to keep the CoM's bound, the hands to
  // keep both the CoM's and the waist's (EB-6 to EB-8).
  TaskLevels levels = paperTaskLevels();
  levels[static_cast<int>(BoundedTask::kWaist)] = 2;
  levels[static_cast<int>(BoundedTask::kLhandPosition)] = 3;
  levels[static_cast<int>(BoundedTask::kRhandPosition)] = 3;
  levels[static_cast<int>(BoundedTask::kPosture)] = 3;
  const double E = 0.05, U_com = 0.2, U_com_max = 1.25, U_waist_max = 0.5;
  for (double U_waist : {0.1, 3.0}) {
    const MotionConstraintResult c =
        motionConstraint(E,
                         energiesOf({{BoundedTask::kCom, U_com},
                                     {BoundedTask::kWaist, U_waist},
                                     {BoundedTask::kLhandPosition, 10.0},
                                     {BoundedTask::kPosture, 0.5}},
                                    U_com_max, U_waist_max),
                         levels, true);
    EXPECT_EQ(c.levels, 3);
    EXPECT_NEAR(c.level_theta[0], E + U_com, 1e-15);
    EXPECT_NEAR(c.level_bound[0], U_com_max - E - U_com, 1e-15);
    const double alpha2 = U_waist > c.level_bound[0] ? std::sqrt(c.level_bound[0] / U_waist) : 1.0;
    EXPECT_NEAR(c.level_alpha[1], alpha2, 1e-15);
    EXPECT_NEAR(c.level_theta[1], E + U_com + alpha2 * alpha2 * U_waist, 1e-15);
    EXPECT_NEAR(c.level_bound[1], std::min(U_com_max, U_waist_max) - c.level_theta[1], 1e-15);
    EXPECT_NEAR(c.level_alpha[2], std::sqrt(std::max(c.level_bound[1], 0.0) / 10.5), 1e-15);
    // Each level's shrunk potentials fit in what the levels above left (EB-10).
    for (int k = 1; k < 3; ++k)
      EXPECT_LE(c.level_U_constrained[k], std::max(c.level_bound[k - 1], 0.0) + 1e-15)
          << "level " << k + 1;
    if (U_waist == 0.1) {
      // Nothing shrunk above the hands: every level's storage under every maximum above it.
      EXPECT_EQ(c.level_alpha[1], 1.0);
      for (int k = 0; k < 3; ++k) EXPECT_GE(c.level_bound[k], -1e-15) << "level " << k + 1;
    } else {
      // The waist yields to the CoM and ends beyond its own domain: the hands hold still.
      EXPECT_LT(c.level_alpha[1], 1.0);
      EXPECT_LT(c.level_bound[1], 0.0);
      EXPECT_EQ(c.level_alpha[2], 0.0);
    }
    EXPECT_EQ(c.task_alpha[static_cast<int>(BoundedTask::kPosture)], c.level_alpha[2]);
    EXPECT_EQ(c.task_alpha[static_cast<int>(BoundedTask::kWaist)], c.level_alpha[1]);
    EXPECT_EQ(c.alpha, c.level_alpha.minCoeff());
    // Unused levels carry the last one's figures.
    EXPECT_EQ(c.level_theta[4], c.level_theta[2]);
    EXPECT_EQ(c.level_alpha[4], 1.0);
  }
}

TEST(MotionConstraint, LevelsNeedADomainOnLevelOneAndStayInRange) {
  EXPECT_EQ(taskLevelsError(paperTaskLevels()), "");
  TaskLevels levels = paperTaskLevels();
  levels[static_cast<int>(BoundedTask::kCom)] = 2;
  EXPECT_NE(taskLevelsError(levels).find("level 1 holds neither the CoM"), std::string::npos);
  levels[static_cast<int>(BoundedTask::kWaist)] = 1;
  EXPECT_EQ(taskLevelsError(levels), "") << "the waist's admissible angle can carry level 1";
  levels[static_cast<int>(BoundedTask::kPosture)] = kMaxPriorityLevels + 1;
  EXPECT_NE(taskLevelsError(levels).find("level.posture = 6"), std::string::npos);
  const Plant plant(virtualHuman(), PlantParameters());
  ControllerParameters p;
  p.task_levels = levels;
  EXPECT_THROW(Controller(plant, p, Eigen::VectorXd::Zero(plant.layout.size)),
               std::invalid_argument);
}

// One closed-loop run per (scenario, constraint), shared by the tests below.
struct Run {
  ScenarioResult result;
  double wall_seconds = 0.0;
};

const Run& scenarioRun(Scenario scenario, bool constraint) {
  static std::map<std::pair<int, bool>, std::unique_ptr<Run>> runs;
  auto& slot = runs[{static_cast<int>(scenario), constraint}];
  if (!slot) {
    static const Plant plant(virtualHuman(), PlantParameters());
    ClosedLoop loop(plant, ControllerParameters(), PlantSimulatorOptions());
    slot = std::make_unique<Run>();
    ScenarioOptions options;
    options.scenario = scenario;
    options.constraint = constraint;
    options.stop_after_fall = 1.0;  // the unconstrained VH falls; 1 s of its fall is enough
    const auto start = std::chrono::steady_clock::now();
    slot->result = runScenario(loop, options);
    slot->wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("[scenario %s %s: %.2f s wall for %.1f s, %s]\n", scenarioName(scenario),
                constraint ? "constrained" : "unconstrained", slot->wall_seconds, options.duration,
                slot->result.ok ? "ok" : slot->result.message.c_str());
  }
  return *slot;
}

double meanHandForce(const ScenarioResult& r) {
  double sum = 0.0;
  for (const ScenarioRow& row : r.rows) sum += 0.5 * (row.lhand_force + row.rhand_force);
  return sum / static_cast<double>(r.rows.size());
}

// One test per scenario (ctest runs every test in a process of its own: separate tests would
// run the same 10 s scenario again).
class ConstrainedScenario : public ::testing::TestWithParam<Scenario> {};

TEST_P(ConstrainedScenario, AcceptanceOfThePaper) {
  const ScenarioResult& r = scenarioRun(GetParam(), true).result;
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.rows.size(), 1001u);
  // The CoM stays inside the sphere at every control instant, no fall, every contact loaded.
  double min_normal = 1e300;
  for (const ScenarioRow& row : r.rows) {
    ASSERT_LE((row.com - row.com_target).norm(), row.radius) << "t = " << row.time;
    ASSERT_FALSE(row.fallen) << "t = " << row.time;
    for (double f : row.normal_force) min_normal = std::min(min_normal, f);
  }
  EXPECT_GT(min_normal, 0.0);
  EXPECT_LT(r.rows.back().slip_max, 5e-3);
  std::printf("max CoM excursion %.4f m (radius %.3f), min normal force %.1f N, slip %.2e m\n",
              maxCoMExcursion(r), r.rows.back().radius, min_normal, r.rows.back().slip_max);
  // eq. 16: U_com + sum U_low(shrunk) <= U_com_max - E whenever there is energy left.
  for (const ScenarioRow& row : r.rows) {
    const MotionConstraintResult& c = row.constraint;
    if (c.bound >= 0.0)
      ASSERT_LE(c.U_low_constrained, c.bound * (1.0 + 1e-12) + 1e-15) << "t = " << row.time;
    else
      ASSERT_EQ(c.U_low_constrained, 0.0) << "t = " << row.time;
  }
  // Every QP solved, with small KKT residuals.
  int worst_iterations = 0;
  double worst_stationarity = 0.0, worst_equality = 0.0;
  for (const ScenarioRow& row : r.rows) {
    ASSERT_EQ(row.qp_status, 0) << "t = " << row.time;
    worst_iterations = std::max(worst_iterations, row.qp_iterations);
    worst_stationarity = std::max(worst_stationarity, row.qp_stationarity);
    worst_equality = std::max(worst_equality, row.qp_equality);
  }
  EXPECT_LT(worst_stationarity, 1e-6);
  EXPECT_LT(worst_equality, 1e-8);
  std::printf("QP: at most %d iterations, stationarity %.1e, equality %.1e\n", worst_iterations,
              worst_stationarity, worst_equality);
}

INSTANTIATE_TEST_SUITE_P(Paper, ConstrainedScenario,
                         ::testing::Values(Scenario::kFront, Scenario::kRight, Scenario::kGround),
                         [](const auto& info) { return std::string(scenarioName(info.param)); });

class UnconstrainedScenario : public ::testing::TestWithParam<Scenario> {};

TEST_P(UnconstrainedScenario, CoMLeavesTheSphereAndTheHandsPullThreeTimesHarder) {
  // The paper's Fig. 6 and 7: without the constraint the out-of-reach hands pull the CoM out.
  const ScenarioResult& r = scenarioRun(GetParam(), false).result;
  bool fell = false;
  for (const ScenarioRow& row : r.rows) fell = fell || row.fallen;
  std::printf("unconstrained: max CoM excursion %.3f m, fell: %s, integration %s\n",
              maxCoMExcursion(r), fell ? "yes" : "no", r.ok ? "ok" : r.message.c_str());
  EXPECT_GT(maxCoMExcursion(r), r.rows.front().radius);
  // The hand task force with the constraint, averaged over the run, is at most a third of it
  // without (the unconstrained run averaged until 1 s after its fall, or until CVODE gave up).
  const double constrained = meanHandForce(scenarioRun(GetParam(), true).result);
  const double unconstrained = meanHandForce(r);
  std::printf("mean hand force: constrained %.2f N, unconstrained %.2f N (ratio %.3f)\n",
              constrained, unconstrained, constrained / unconstrained);
  EXPECT_LE(constrained, unconstrained / 3.0);
}

TEST_P(UnconstrainedScenario, FallsLandsAndComesToRestWithTheEnergyBookkeepingClosed) {
  // The whole 10 s at rtol 1e-6: the body falls, lands on its spheres, lies still, and the
  // energy balance closes within 0.1 % of m g (1 m) through the fall. (At the default rtol 1e-4
  // the tumbling second before S2's fall leaves 1.6 J, tests/benchmarks/fall_benchmark.py.)
  static const Plant plant(virtualHuman(), PlantParameters());
  PlantSimulatorOptions accurate;
  accurate.integrator.rtol = 1e-6;
  accurate.integrator.atol = 1e-8;
  ClosedLoop loop(plant, ControllerParameters(), accurate);
  ScenarioOptions options;
  options.scenario = GetParam();
  options.constraint = false;
  const ScenarioResult r = runScenario(loop, options);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.rows.size(), 1001u);
  double deepest = 0.0, worst_balance = 0.0;
  for (const ScenarioRow& row : r.rows) {
    deepest = std::max(deepest, row.depth_max);
    worst_balance = std::max(worst_balance, std::abs(row.balance_error));
  }
  const ScenarioRow& end = r.rows.back();
  std::printf(
      "fell at %.2f s, at 10 s: kinetic energy %.2e J, %d spheres on the ground carrying %.0f N; "
      "deepest contact %.1f mm, largest energy balance error %.3f J\n",
      end.fall_time, end.kinetic_energy, end.body_contacts, end.body_load, 1e3 * deepest,
      worst_balance);
  EXPECT_TRUE(end.fallen);
  EXPECT_GE(end.fall_time, 0.1);
  EXPECT_LE(end.fall_time, 3.0);
  EXPECT_LT(end.kinetic_energy, 1.0);
  EXPECT_GT(end.body_contacts, 0);
  EXPECT_LT(deepest, 0.02);
  EXPECT_LT(worst_balance, 1e-3 * plant.model.total_mass * 9.81);
  EXPECT_EQ(end.qp_status, static_cast<int>(QpStatus::kNotRun));
}

INSTANTIATE_TEST_SUITE_P(Paper, UnconstrainedScenario,
                         ::testing::Values(Scenario::kFront, Scenario::kRight),
                         [](const auto& info) { return std::string(scenarioName(info.param)); });

TEST(StandingStill, TenSecondsWithTargetsAtTheInitialPose) {
  const Plant plant(virtualHuman(), PlantParameters());
  ClosedLoop loop(plant, ControllerParameters(), PlantSimulatorOptions());
  const ControllerTargets targets = loop.controller().initial_targets;
  const Eigen::Vector3d com0 = targets.com;
  const double weight = plant.model.total_mass * 9.81;
  double worst_com = 0.0, worst_weight_error = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const ControllerOutput& c = loop.control(targets, true);
    ASSERT_EQ(c.qp.status, QpStatus::kSolved) << "t = " << loop.time();
    double support = 0.0;  // the ground's push on the VH: -F_c
    for (const auto& f : c.contact_forces) support -= f.z();
    worst_weight_error = std::max(worst_weight_error, std::abs(support - weight) / weight);
    worst_com = std::max(worst_com, (c.com - com0).norm());
    const IntegrationStatus status = loop.advance();
    ASSERT_TRUE(status.ok) << status.message;
  }
  EXPECT_LT(worst_com, 1e-3);
  EXPECT_LT(worst_weight_error, 1e-3);
  EXPECT_FALSE(loop.plant().balance().fallen);
  std::printf("standing 10 s: CoM moved %.2e m, QP support vs weight %.2e relative\n", worst_com,
              worst_weight_error);
}

}  // namespace
}  // namespace vh::test

namespace vh::test {
namespace {

TEST(EnergyStorage, DoesNotRiseBetweenInstantsWithHeldTargets) {
  // The paper's argument (eq. 10-16): with the targets held over a period, the storage
  // S = E + U_com + sum U_low(shrunk targets) cannot rise: the task damping dissipates and the
  // contacts do no work while they hold. Checked between control instants of S1 (front), with
  // the shrunk targets (hands and posture) of the period's start.
  const Plant plant(virtualHuman(), PlantParameters());
  const ControllerParameters params;
  ClosedLoop loop(plant, params, PlantSimulatorOptions());
  const ControllerTargets targets = scenarioTargets(Scenario::kFront, loop);
  const Eigen::VectorXd& kp_posture = loop.controller().posture_gains.stiffness;
  const int n = plant.model.nActuated();
  double worst_rise = -1e300, scale = 0.0, worst_time = 0.0, worst_later = -1e300;
  ControllerOutput held(n);
  for (int k = 0; k < 1000; ++k) {
    const ControllerOutput& c = loop.control(targets, true);
    if (k > 0) {
      // storage now, with the targets held since the last instant
      const auto theta = loop.state().segment(Model::kRootNq, n);
      const double posture =
          0.5 * (held.posture_reference - theta)
                    .dot(kp_posture.cwiseProduct(held.posture_reference - theta));
      const double now = c.kinetic_energy + c.constraint.U_com +
                         0.5 * params.hand_kp *
                             ((held.lhand_constrained - c.lhand).squaredNorm() +
                              (held.rhand_constrained - c.rhand).squaredNorm()) +
                         posture;
      const double before =
          held.kinetic_energy + held.constraint.U_com + held.constraint.U_low_constrained;
      if (now - before > worst_rise) worst_time = loop.time();
      worst_rise = std::max(worst_rise, now - before);
      if (k > 1) worst_later = std::max(worst_later, now - before);
      scale = std::max(scale, before);
    }
    held = c;
    ASSERT_TRUE(loop.advance().ok);
  }
  std::printf(
      "storage: largest rise between instants %.3e J at t = %.2f s, after the first period %.3e J "
      "(largest storage %.3f J, U_com_max %.3f J)\n",
      worst_rise, worst_time, worst_later, scale,
      0.5 * params.com_kp * params.domain_radius * params.domain_radius);
  // Tolerance: 1 % of the admissible energy U_com_max (0.0125 J): what the sampled (zero-order
  // hold) torques and the compliant contacts may add against the continuous-time argument.
  // The first period, where the hand tasks switch on as a step, is the only one that rises
  // (measured: 0.011 J); after it the storage must not rise by more than 1e-4 J.
  EXPECT_LT(worst_rise, 0.01 * 0.5 * params.com_kp * params.domain_radius * params.domain_radius);
  EXPECT_LT(worst_later, 1e-4);
}

}  // namespace
}  // namespace vh::test

namespace vh::test {
namespace {

TEST(ControllerFailures, NonFiniteTargetFallsBackToFiniteGravityCompensation) {
  const Plant plant(virtualHuman(), PlantParameters());
  ClosedLoop loop(plant, ControllerParameters(), PlantSimulatorOptions());
  ControllerTargets targets = loop.controller().initial_targets;
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(loop.step(targets, true).ok);
  std::array<Eigen::Vector3d, kSoleContactCount> feasible = loop.lastControl().contact_forces;
  targets.lhand.x() = std::numeric_limits<double>::quiet_NaN();
  const ControllerOutput& c = loop.control(targets, true);
  EXPECT_TRUE(c.fallback);
  EXPECT_EQ(c.qp.status, QpStatus::kFailed);
  EXPECT_FALSE(c.qp.message.empty());
  EXPECT_TRUE(c.tau.allFinite());
  for (int j = 0; j < kSoleContactCount; ++j)
    EXPECT_EQ(c.contact_forces[j], feasible[j]) << "last feasible forces";
  ASSERT_TRUE(loop.advance().ok);
  EXPECT_FALSE(loop.plant().balance().fallen);
}

TEST(ControllerFailures, InfeasibleQpIsDetectedAndTheTorquesStayFinite) {
  // A friction margin no contact can meet (1e5 N per face): the QP cannot be solved.
  ControllerParameters params;
  params.contact_margin = 1e5;
  const Plant plant(virtualHuman(), PlantParameters());
  ClosedLoop loop(plant, params, PlantSimulatorOptions());
  const ControllerOutput& c = loop.control(loop.controller().initial_targets, true);
  EXPECT_NE(c.qp.status, QpStatus::kSolved);
  EXPECT_TRUE(c.fallback);
  EXPECT_FALSE(c.qp.message.empty());
  EXPECT_TRUE(c.tau.allFinite());
}

// The tunable parameters the QP's constant parts hold (contact.margin, the weights) take effect
// when changed between periods, not only when the controller is built.
TEST(ControllerFailures, TunedContactMarginReachesTheQp) {
  const Plant plant(virtualHuman(), PlantParameters());
  ClosedLoop loop(plant, ControllerParameters(), PlantSimulatorOptions());
  const ControllerTargets targets = loop.controller().initial_targets;
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(loop.step(targets, true).ok);
  EXPECT_EQ(loop.lastControl().qp.status, QpStatus::kSolved);
  ControllerParameters params;
  params.contact_margin = 1e5;  // no contact can meet it
  loop.setControllerParameters(params);
  ASSERT_TRUE(loop.step(targets, true).ok);
  EXPECT_TRUE(loop.lastControl().fallback);
  EXPECT_NE(loop.lastControl().qp.status, QpStatus::kSolved);
  params.contact_margin = 40.0;  // feasible standing, but more than the default asks
  loop.setControllerParameters(params);
  ASSERT_TRUE(loop.step(targets, true).ok);
  ASSERT_EQ(loop.lastControl().qp.status, QpStatus::kSolved);
  const std::array<Eigen::Vector3d, 4> faces = frictionFaceNormals(params.friction);
  for (const Eigen::Vector3d& F : loop.lastControl().contact_forces)
    for (const Eigen::Vector3d& n : faces) EXPECT_GE(n.dot(-F), 40.0 - 1e-6);
}

// Frictionless contacts: the friction cone's faces -F_x >= d and F_x >= d (d = 5 N) contradict
// each other, so the QP is infeasible; both engines say so (kFailed, with a message) and the
// controller falls back.
TEST(ControllerFailures, FrictionlessContactsMakeTheQpInfeasibleForBothEngines) {
  const Plant plant(virtualHuman(), PlantParameters());
  for (QpEngine engine : {QpEngine::kActiveSet, QpEngine::kSlsqp}) {
    ControllerParameters params;
    params.friction = 0.0;
    params.qp_engine = engine;
    ClosedLoop loop(plant, params, PlantSimulatorOptions());
    const ControllerOutput& c = loop.control(loop.controller().initial_targets, true);
    EXPECT_EQ(c.qp.status, QpStatus::kFailed) << qpEngineName(engine);
    EXPECT_NE(c.qp.message.find("no feasible point"), std::string::npos) << c.qp.message;
    EXPECT_TRUE(c.fallback);
    EXPECT_TRUE(c.tau.allFinite());
  }
}

}  // namespace
}  // namespace vh::test
