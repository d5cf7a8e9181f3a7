#include "simulation/scenario.hpp"

#include <cmath>
#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>

#include "dynamics/kinematics.hpp"

namespace vh {

std::optional<Scenario> scenarioFromName(const std::string& name) {
  if (name == "front") return Scenario::kFront;
  if (name == "right") return Scenario::kRight;
  if (name == "ground") return Scenario::kGround;
  if (name == "palm") return Scenario::kPalm;
  if (name == "upright") return Scenario::kUpright;
  return std::nullopt;
}

const char* scenarioName(Scenario scenario) {
  switch (scenario) {
    case Scenario::kFront:
      return "front";
    case Scenario::kRight:
      return "right";
    case Scenario::kGround:
      return "ground";
    case Scenario::kPalm:
      return "palm";
    case Scenario::kUpright:
      return "upright";
  }
  return "unknown";
}

ControllerTargets scenarioTargets(Scenario scenario, const ClosedLoop& loop) {
  const Controller& c = loop.controller();
  const Model& model = c.plant.model;
  Data data(model);
  Eigen::VectorXd q = loop.initialState().head(model.nq);
  forwardKinematics(model, data, q);
  updateFramePlacements(model, data);
  const double shoulder_height = data.oMf[model.frameId("l_shoulder_flex_link")].p.z();
  ControllerTargets t = c.initial_targets;
  switch (scenario) {
    case Scenario::kPalm:
      t.rhand = {t.com.x() + kPalmReach, t.rhand.y(), shoulder_height};
      t.rhand_rotation = Eigen::Vector3d(EIGEN_PI, 0.0, 0.0);  // 180 deg about the forward axis
      break;
    case Scenario::kFront:
      t.lhand = {t.com.x() + 2.0, t.lhand.y(), shoulder_height};
      t.rhand = {t.com.x() + 2.0, t.rhand.y(), shoulder_height};
      break;
    case Scenario::kUpright:
    case Scenario::kRight:
      t.lhand = {t.lhand.x(), -2.0, shoulder_height};
      t.rhand = {t.rhand.x(), -2.0, shoulder_height};
      break;
    case Scenario::kGround:
      t.lhand = {t.com.x() + 0.35, t.lhand.y(), 0.05};
      t.rhand = {t.com.x() + 0.35, t.rhand.y(), 0.05};
      break;
  }
  return t;
}

ControllerParameters scenarioControllerParameters(Scenario scenario, bool extended) {
  ControllerParameters p;
  if (scenario == Scenario::kPalm) {
    // 5 times the ICRA 2011 rotational stiffness: turning the palm by 180 deg then stores
    // 1/2 k pi^2 = 49 J, 40 times U_com_max (at the default 2 N m/rad, 9.9 J, and the CoM
    // moves within 1 cm either way). Damping 2 times the default: more (0.5, 1.0 N m s/rad)
    // makes the light hand, torqued at 10 ms samples, gain energy between instants (measured:
    // 0.17 J and 0.47 J per period), which the continuous-time bound cannot see.
    p.hand_kp_rot = 10.0;
    p.hand_kd_rot = 0.2;
  }
  if (!extended) return p;
  const auto set = [&](BoundedTask task, int level) {
    p.task_levels[static_cast<int>(task)] = level;
  };
  switch (scenario) {
    case Scenario::kPalm:
      set(BoundedTask::kLhandOrientation, 2);
      set(BoundedTask::kRhandOrientation, 2);
      break;
    case Scenario::kUpright:
      set(BoundedTask::kWaist, 2);
      set(BoundedTask::kLhandPosition, 3);
      set(BoundedTask::kRhandPosition, 3);
      set(BoundedTask::kPosture, 3);
      break;
    default:
      break;
  }
  return p;
}

namespace {

template <class T>
void writeRaw(std::ostream& out, const T& value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

void writeRowMajor(std::ostream& out, const Eigen::MatrixXd& m) {
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) writeRaw(out, m(i, j));
}

// One QP: int32 n, m_eq, m_in, status; then doubles: target (n), A_eq (m_eq x n, row-major),
// b_eq, A_in (m_in x n), b_in, lower (n), upper (n), solution (n).
void writeQpRecord(std::ostream& out, const QpProblem& p, const Eigen::VectorXd& solution,
                   int status) {
  for (std::int32_t v :
       {static_cast<std::int32_t>(p.target.size()), static_cast<std::int32_t>(p.b_eq.size()),
        static_cast<std::int32_t>(p.b_in.size()), static_cast<std::int32_t>(status)})
    writeRaw(out, v);
  writeRowMajor(out, p.target);
  writeRowMajor(out, p.A_eq);
  writeRowMajor(out, p.b_eq);
  writeRowMajor(out, p.A_in);
  writeRowMajor(out, p.b_in);
  writeRowMajor(out, p.lower);
  writeRowMajor(out, p.upper);
  writeRowMajor(out, solution);
}

template <class T>
void readRaw(std::istream& in, T& value) {
  if (!in.read(reinterpret_cast<char*>(&value), sizeof(T)))
    throw std::runtime_error("QP record: truncated");
}

void readRowMajor(std::istream& in, Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols) {
  m.resize(rows, cols);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) readRaw(in, m(i, j));
}

void readVector(std::istream& in, Eigen::VectorXd& v, Eigen::Index size) {
  v.resize(size);
  for (Eigen::Index i = 0; i < size; ++i) readRaw(in, v(i));
}

ScenarioRow sample(ClosedLoop& loop, const ControllerTargets& targets) {
  const ControllerOutput& c = loop.lastControl();
  PlantSimulator& plant = loop.plant();
  ScenarioRow row;
  row.time = loop.time();
  row.com = c.com;
  row.com_target = targets.com;
  row.radius = loop.controller().params.domain_radius;
  row.lhand_force = c.lhand_wrench.head<3>().norm();
  row.rhand_force = c.rhand_wrench.head<3>().norm();
  row.com_force = c.com_force.norm();
  row.constraint = c.constraint;
  row.waist_angle = c.waist_angle;
  row.kinetic_energy = c.kinetic_energy;
  row.balance_error = plant.energyBalanceError();
  const PlantData& data = plant.evaluated();
  for (int j = 0; j < kSoleContactCount; ++j) row.normal_force[j] = data.contacts[j].normal_force;
  const BalanceStatus& balance = plant.balance();
  row.slip_max = balance.slip_max;
  row.body_load = balance.body_load;
  row.body_contacts = balance.body_contacts;
  row.depth_max = deepestContact(plant.plant(), data);
  row.fallen = balance.fallen;
  row.fall_time = balance.fall_time;
  row.qp_status = static_cast<int>(c.qp.status);
  row.qp_iterations = c.qp.iterations;
  row.qp_stationarity = c.qp.stationarity_residual;
  row.qp_equality = c.qp.equality_residual;
  return row;
}

}  // namespace

ScenarioResult runScenario(ClosedLoop& loop, const ScenarioOptions& options) {
  loop.reset();
  const ControllerTargets targets = scenarioTargets(options.scenario, loop);
  ScenarioResult result;
  const int periods = static_cast<int>(std::lround(options.duration / loop.period()));
  result.rows.reserve(periods + 1);
  double fallen_at = -1.0;
  for (int k = 0; k <= periods; ++k) {
    loop.control(targets, options.constraint);
    result.rows.push_back(sample(loop, targets));
    if (options.qp_record && k % options.qp_record_every == 0) {
      const ControllerData& d = loop.controlData();
      writeQpRecord(*options.qp_record, d.qp.problem(), d.y, result.rows.back().qp_status);
    }
    if (k == periods) break;
    if (result.rows.back().fallen) {
      if (fallen_at < 0.0) fallen_at = result.rows.back().time;
      if (result.rows.back().time - fallen_at >= options.stop_after_fall) break;
    }
    const IntegrationStatus status = loop.advance();
    if (!status.ok) {
      result.ok = false;
      result.message = status.message + " (t = " + std::to_string(status.t_reached) + ")";
      break;
    }
  }
  return result;
}

std::vector<QpRecord> readQpRecords(std::istream& in) {
  std::vector<QpRecord> records;
  while (in.peek() != std::istream::traits_type::eof()) {
    std::int32_t n = 0, m_eq = 0, m_in = 0, status = 0;
    readRaw(in, n);
    readRaw(in, m_eq);
    readRaw(in, m_in);
    readRaw(in, status);
    if (n < 1 || m_eq < 0 || m_in < 0 || n > 100000 || m_eq > 100000 || m_in > 100000)
      throw std::runtime_error("QP record " + std::to_string(records.size()) +
                               ": impossible sizes n = " + std::to_string(n) + ", m_eq = " +
                               std::to_string(m_eq) + ", m_in = " + std::to_string(m_in));
    QpRecord r;
    r.status = status;
    readVector(in, r.problem.target, n);
    readRowMajor(in, r.problem.A_eq, m_eq, n);
    readVector(in, r.problem.b_eq, m_eq);
    readRowMajor(in, r.problem.A_in, m_in, n);
    readVector(in, r.problem.b_in, m_in);
    readVector(in, r.problem.lower, n);
    readVector(in, r.problem.upper, n);
    readVector(in, r.solution, n);
    records.push_back(std::move(r));
  }
  return records;
}

void writeScenarioCsv(const ScenarioResult& result, std::ostream& out) {
  out << "time,com.x,com.y,com.z,target.com.x,target.com.y,target.com.z,domain.radius,com.distance,"
         "force.lhand.norm,force.rhand.norm,force.com.norm,constraint.alpha,constraint.active,"
         "energy.kinetic,energy.U_com,energy.U_hands,energy.U_hands_constrained,energy.theta1,"
         "energy.bound,energy.balance_error";
  for (int j = 1; j <= kSoleContactCount; ++j) out << ",contact.fn[" << j << "]";
  out << ",contact.slip_max,contact.body.fn_total,contact.body.count,contact.depth_max,"
         "status.fallen,status.fall_time,qp.status,qp.iterations,qp.stationarity,qp.equality,"
         "waist.angle";
  for (const char* figure : {"constraint.alpha", "energy.theta", "energy.bound"})
    for (int k = 1; k <= kMaxPriorityLevels; ++k) out << ',' << figure << '[' << k << ']';
  out << '\n';
  out.precision(10);
  for (const ScenarioRow& r : result.rows) {
    out << r.time << ',' << r.com.x() << ',' << r.com.y() << ',' << r.com.z() << ','
        << r.com_target.x() << ',' << r.com_target.y() << ',' << r.com_target.z() << ',' << r.radius
        << ',' << (r.com - r.com_target).norm() << ',' << r.lhand_force << ',' << r.rhand_force
        << ',' << r.com_force << ',' << r.constraint.alpha << ',' << r.constraint.active << ','
        << r.kinetic_energy << ',' << r.constraint.U_com << ',' << r.constraint.U_low << ','
        << r.constraint.U_low_constrained << ',' << r.constraint.theta1 << ',' << r.constraint.bound
        << ',' << r.balance_error;
    for (double f : r.normal_force) out << ',' << f;
    out << ',' << r.slip_max << ',' << r.body_load << ',' << r.body_contacts << ',' << r.depth_max
        << ',' << r.fallen << ',' << r.fall_time << ',' << r.qp_status << ',' << r.qp_iterations
        << ',' << r.qp_stationarity << ',' << r.qp_equality << ',' << r.waist_angle;
    for (const LevelVector* figures :
         {&r.constraint.level_alpha, &r.constraint.level_theta, &r.constraint.level_bound})
      for (int k = 0; k < kMaxPriorityLevels; ++k) out << ',' << (*figures)[k];
    out << '\n';
  }
}

}  // namespace vh
