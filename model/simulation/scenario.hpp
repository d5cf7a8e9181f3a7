// The paper's acceptance scenarios (DESIGN.md): S1 front, S2 right, S3 ground, run in closed
// loop for a duration, one row of results per control instant.
#pragma once

#include <iosfwd>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "simulation/closed_loop.hpp"

namespace vh {

// S1-S3 are the paper's; S4 and S5 show what orientation in the energy bound and N priority
// levels change (docs/energy_bound.md).
enum class Scenario { kFront, kRight, kGround, kPalm, kUpright };

// "front", "right", "ground", "palm", "upright"
std::optional<Scenario> scenarioFromName(const std::string& name);
const char* scenarioName(Scenario scenario);

// CoM target = the initial CoM. Hands: S1 2.0 m in front at shoulder height; S2 at y = -2.0 m
// (to the right) at shoulder height; S3 on the ground (z = 0.05 m) 0.35 m in front. Each hand
// keeps its own initial lateral (S1, S3) or forward (S2) coordinate. S4 (palm): the right hand
// reaches kPalmReach in front of the CoM at shoulder height (its own lateral coordinate) and
// turns its palm by 180 deg about the forward axis; the left hand holds. S5 (upright): S2's
// targets, which turn the trunk (its lean there is 0.078 rad with the paper's levels).
ControllerTargets scenarioTargets(Scenario scenario, const ClosedLoop& loop);
inline constexpr double kPalmReach = 0.45;  // m, within the arm's reach

// The controller's parameters for a scenario: the defaults (S4: stiffer hand rotation, see
// scenario.cpp), with `extended` the task levels the scenario is about. S4: the hands'
// orientations on level 2 with their positions (orientation in the bound). S5: three levels,
// CoM > waist (trunk upright) > hands and posture. S1-S3, or `extended` false: the paper's levels.
ControllerParameters scenarioControllerParameters(Scenario scenario, bool extended);

struct ScenarioRow {
  double time = 0.0;
  Eigen::Vector3d com, com_target;
  double radius = 0.0;
  double lhand_force = 0.0, rhand_force = 0.0, com_force = 0.0;  // optimal task force norms
  MotionConstraintResult constraint;
  double waist_angle = 0.0;  // the trunk's (pelvis's) lean from upright, rad
  double kinetic_energy = 0.0, balance_error = 0.0;
  std::array<double, kSoleContactCount> normal_force{};
  double slip_max = 0.0;
  double body_load = 0.0;  // normal forces on the body's parts other than the soles
  int body_contacts = 0;
  double depth_max = 0.0;  // the deepest any contact point is below the ground now
  bool fallen = false;
  double fall_time = -1.0;
  int qp_status = 0;  // 0 solved, 1 inaccurate, 2 failed
  int qp_iterations = 0;
  double qp_stationarity = 0.0, qp_equality = 0.0;
};

struct ScenarioResult {
  bool ok = true;  // false if the integration failed; rows hold what was computed
  std::string message;
  std::vector<ScenarioRow> rows;
};

struct ScenarioOptions {
  Scenario scenario = Scenario::kFront;
  bool constraint = true;
  double duration = 10.0;
  // Stop this long after the VH is seen fallen (a tumbling body is slow to integrate and tells
  // nothing more); infinity runs the whole duration.
  double stop_after_fall = std::numeric_limits<double>::infinity();
  // Optional: every `qp_record_every`-th QP (problem and solution) written to this stream,
  // in the layout of writeQpRecord.
  std::ostream* qp_record = nullptr;
  int qp_record_every = 5;
};

ScenarioResult runScenario(ClosedLoop& loop, const ScenarioOptions& options);

// One QP as ScenarioOptions::qp_record writes it: the problem, and the solution and status
// (QpStatus as an int) of the run that recorded it.
struct QpRecord {
  QpProblem problem;
  Eigen::VectorXd solution;
  int status = 0;
};

// Every record of such a stream, to its end. Throws std::runtime_error for a truncated record
// or impossible sizes.
std::vector<QpRecord> readQpRecords(std::istream& in);

// The rows as CSV with a header line (the column names are the FMU's output names).
void writeScenarioCsv(const ScenarioResult& result, std::ostream& out);

}  // namespace vh
