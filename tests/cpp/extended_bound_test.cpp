// The energy bound with orientation potentials and N priority levels
// (docs/energy_bound.md). At every control instant of S1-S5 each level's shrunk potentials fit
// in the energy the levels above left (EB-10), and between instants the storage of the bounded
// levels, with the period's shrunk targets held, does not rise beyond the work of the plant's
// contacts and joint stops (EB-11). S4 and S5 show what the
// extensions change against the paper's levels.
#include <cstdio>
#include <map>
#include <memory>

#include "dynamics/center_of_mass.hpp"
#include "dynamics/kinematics.hpp"
#include "model_fixture.hpp"
#include "scenario_metrics.hpp"
#include "simulation/scenario.hpp"

namespace vh::test {
namespace {

const Plant& plantOnce() {
  static const Plant plant(virtualHuman(), PlantParameters());
  return plant;
}

struct Checked {
  ScenarioResult result;
  double worst_rise = -1e300;        // storage rise between instants, J
  double worst_rise_later = -1e300;  // ... after the first period
  double worst_time = 0.0;           // where the largest rise after the first period ends
  int body_contact_periods = 0;      // periods with the body (not the soles) on the ground
  double worst_overdraw = -1e300;    // max over k of alpha_k^2 U_k - max(B_{k-1}, 0), J
};

// Runs a scenario for 10 s with the given levels and checks every instant as it goes.
const Checked& checkedRun(Scenario scenario, bool extended) {
  static std::map<std::pair<int, bool>, std::unique_ptr<Checked>> runs;
  auto& slot = runs[{static_cast<int>(scenario), extended}];
  if (slot) return *slot;
  slot = std::make_unique<Checked>();
  Checked& c = *slot;
  const Plant& plant = plantOnce();
  ClosedLoop loop(plant, scenarioControllerParameters(scenario, extended), PlantSimulatorOptions());
  const Controller& controller = loop.controller();
  const ControllerTargets targets = scenarioTargets(scenario, loop);
  Data kinematics(plant.model);
  TaskState state;
  TaskGoals held;
  double storage_before = 0.0, stop_work_before = 0.0;
  bool body_contact_before = false;
  const auto stop_work = [&] { return loop.state()[plant.layout.work + kJointStopWork]; };
  for (int k = 0; k <= 1000; ++k) {
    const ControllerOutput& out = loop.control(targets, true);
    const MotionConstraintResult& m = out.constraint;
    for (int level = 2; level <= kMaxPriorityLevels; ++level)
      c.worst_overdraw = std::max(c.worst_overdraw, m.level_U_constrained[level - 1] -
                                                        std::max(m.level_bound[level - 2], 0.0) -
                                                        1e-12 * std::abs(m.level_bound[level - 2]));
    if (k > 0) {  // the storage now with the targets held since the last instant
      const Eigen::VectorXd q = loop.state().head(plant.model.nq).eval();
      Eigen::VectorXd q_unit = q;
      q_unit.segment<4>(3).normalize();
      forwardKinematics(plant.model, kinematics, q_unit);
      updateFramePlacements(plant.model, kinematics);
      kinematics.com = centerOfMass(plant.model, kinematics, q_unit);
      fillTaskState(controller, kinematics, q_unit, state);
      // The paper's joints have no limits; the plant's joint stops (stiff springs) can give
      // back energy they stored (S3's crouch at 3.09 s: +2.7 mJ of stop work in one period,
      // and the storage rose 1.5 mJ). What they give is not the controller's.
      const double stop_energy_returned = std::max(0.0, stop_work() - stop_work_before);
      const double rise = boundedStorage(controller, out.kinetic_energy, state, held) -
                          storage_before - stop_energy_returned;
      c.worst_rise = std::max(c.worst_rise, rise);
      // The paper's argument takes contacts that do no work while they hold. A part of the body
      // other than the soles touching the ground (the hands landing in S3) breaks that premise:
      // such periods are counted, not checked.
      const bool body_contact = loop.plant().balance().body_load > 0.0;
      if (body_contact || body_contact_before) {
        ++c.body_contact_periods;
      } else if (k > 1 && rise > c.worst_rise_later) {
        c.worst_rise_later = rise;
        c.worst_time = loop.time();
      }
    }
    fillHeldGoals(out, held);
    storage_before = m.level_theta[m.levels - 1];
    body_contact_before = loop.plant().balance().body_load > 0.0;
    stop_work_before = stop_work();
    ScenarioRow row;
    row.time = loop.time();
    row.com = out.com;
    row.com_target = targets.com;
    row.constraint = m;
    row.waist_angle = out.waist_angle;
    row.rhand_force = out.rhand_wrench.head<3>().norm();
    row.fallen = loop.plant().balance().fallen;
    c.result.rows.push_back(row);
    if (k == 1000) break;
    const IntegrationStatus status = loop.advance();
    if (!status.ok) {
      c.result.ok = false;
      c.result.message = status.message;
      break;
    }
  }
  std::printf(
      "[%s, %s levels: storage rise between instants at most %.2e J (%.2e J after the first "
      "period, at t = %.2f s; %d periods with body contact not checked), overdraw %.1e J]\n",
      scenarioName(scenario), extended ? "extended" : "paper", c.worst_rise, c.worst_rise_later,
      c.worst_time, c.body_contact_periods, c.worst_overdraw);
  return c;
}

double maxWaistAngle(const ScenarioResult& r) {
  return largestOver(r, [](const ScenarioRow& row) { return row.waist_angle; });
}

double minFirstBound(const ScenarioResult& r) {
  double m = 1e300;
  for (const ScenarioRow& row : r.rows) m = std::min(m, row.constraint.bound);
  return m;
}

struct Case {
  Scenario scenario;
  bool extended;
};

class EveryLevel : public ::testing::TestWithParam<Case> {};

TEST_P(EveryLevel, StorageStaysUnderTheBoundAtAndBetweenInstants) {
  const Checked& c = checkedRun(GetParam().scenario, GetParam().extended);
  ASSERT_TRUE(c.result.ok) << c.result.message;
  ASSERT_EQ(c.result.rows.size(), 1001u);
  // EB-10 at every instant, every level (as the paper's eq. 16 test, to rounding).
  EXPECT_LE(c.worst_overdraw, 1e-15);
  // EB-11 between instants. After the first period, EnergyStorage.DoesNotRiseBetweenInstants'
  // 1e-4 J. The first period, where the targets switch on as a step held for 10 ms, rises by
  // what the zero-order hold adds: measured 1.1 % of U_com_max in S1 (that test's bound is
  // 1 %), 2.2 % in S2; here 3 %.
  const ControllerParameters p;
  EXPECT_LT(c.worst_rise, 0.03 * 0.5 * p.com_kp * p.domain_radius * p.domain_radius);
  EXPECT_LT(c.worst_rise_later, 1e-4);
  EXPECT_LT(c.body_contact_periods, 200) << "most of the run is checked";
}

INSTANTIATE_TEST_SUITE_P(
    Scenarios, EveryLevel,
    ::testing::Values(Case{Scenario::kFront, false}, Case{Scenario::kRight, false},
                      Case{Scenario::kGround, false}, Case{Scenario::kPalm, true},
                      Case{Scenario::kUpright, true}),
    [](const auto& info) { return std::string(scenarioName(info.param.scenario)); });

TEST(ExtendedBound, PalmTurnWithOrientationInTheBoundKeepsTheCoMsMargin) {
  // S4: the right hand reaches and turns its palm by 180 deg, which stores 49 J of rotation
  // potential. Outside the bound (the paper) that energy reaches the body unchecked: the
  // storage exceeds U_com_max (B_1 < 0, the guarantee is gone) and the CoM moves further.
  const Checked& paper = checkedRun(Scenario::kPalm, false);
  const Checked& extended = checkedRun(Scenario::kPalm, true);
  ASSERT_TRUE(paper.result.ok && extended.result.ok);
  const double radius = ControllerParameters().domain_radius;
  const double e_paper = maxCoMExcursion(paper.result),
               e_extended = maxCoMExcursion(extended.result);
  std::printf(
      "S4: CoM excursion %.4f m (paper's levels) vs %.4f m (orientation in the bound); "
      "smallest B_1 %.3f J vs %.3f J\n",
      e_paper, e_extended, minFirstBound(paper.result), minFirstBound(extended.result));
  EXPECT_LT(e_extended, radius);
  EXPECT_LT(minFirstBound(paper.result), 0.0);
  EXPECT_GE(minFirstBound(extended.result), 0.0);
  EXPECT_LT(2.0 * e_extended, e_paper) << "the margin left in the sphere";
}

TEST(ExtendedBound, ThreeLevelsKeepTheTrunkInItsAdmissibleAngle) {
  // S5: CoM > waist (trunk upright) > hands, the hands 2 m to the right (out of reach). With
  // the paper's levels the waist is unbounded and the trunk turns beyond the admissible angle.
  const Checked& paper = checkedRun(Scenario::kUpright, false);
  const Checked& extended = checkedRun(Scenario::kUpright, true);
  ASSERT_TRUE(paper.result.ok && extended.result.ok);
  const double admissible = ControllerParameters().waist_domain_angle;
  const double w_paper = maxWaistAngle(paper.result), w_extended = maxWaistAngle(extended.result);
  double mean_force = 0.0;
  for (const ScenarioRow& row : extended.result.rows) mean_force += row.rhand_force;
  mean_force /= static_cast<double>(extended.result.rows.size());
  std::printf(
      "S5: trunk angle at most %.4f rad (paper's levels) vs %.4f rad (three levels), "
      "admissible %.3f rad; CoM excursion %.4f vs %.4f m; mean right hand force %.1f N\n",
      w_paper, w_extended, admissible, maxCoMExcursion(paper.result),
      maxCoMExcursion(extended.result), mean_force);
  EXPECT_GT(w_paper, admissible);
  for (const ScenarioRow& row : extended.result.rows)
    ASSERT_LE(row.waist_angle, admissible) << "t = " << row.time;
  EXPECT_GT(mean_force, 1.0) << "the hands still reach";
  EXPECT_LT(maxCoMExcursion(extended.result), ControllerParameters().domain_radius);
}

}  // namespace
}  // namespace vh::test
