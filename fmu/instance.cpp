#include "fmu/instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "multibody/model_error.hpp"
#include "multibody/urdf_file.hpp"

namespace vh::fmu {
namespace {

// A settable Real or Integer variable's value, for the range check of a restored state.
bool holdsNumber(const Variable& v) {
  return v.settable() && (v.real || v.integer);
}
double numberOf(const Variable& v, FmuValues& values) {
  return v.real ? v.real(values, v.index) : static_cast<double>(v.integer(values));
}

// The fixed settings, which need a new simulation when they change.
bool sameFixedSettings(const CoSimulationSettings& a, const CoSimulationSettings& b) {
  return a.urdf_path == b.urdf_path && a.start_pose == b.start_pose &&
         a.plant.contact.friction == b.plant.contact.friction &&
         a.plant.contact.stiffness == b.plant.contact.stiffness &&
         a.plant.contact.damping == b.plant.contact.damping &&
         a.plant.body_contact_stiffness == b.plant.body_contact_stiffness &&
         a.plant.fall_duration == b.plant.fall_duration && a.control.period == b.control.period &&
         a.control.posture_frequency == b.control.posture_frequency &&
         a.control.qp_engine == b.control.qp_engine &&
         a.control.task_levels == b.control.task_levels && a.rtol == b.rtol && a.atol == b.atol &&
         a.max_steps == b.max_steps;
}

}  // namespace

Instance::Instance(std::string name, std::string resource_directory, Logger logger, bool logging_on,
                   const Dialect& dialect)
    : Component(std::move(name), std::move(logger), logging_on, dialect),
      resource_directory_(std::move(resource_directory)),
      assigned_(variables().size(), false) {
  CoSimulationSettings settings;
  settings.urdf_path = resource_directory_ + "/virtual_human.urdf";
  simulation_ = std::make_unique<CoSimulation>(settings);
  defaults_ = defaultValues(settings.urdf_path, *simulation_);
  values_ = defaults_;
  log(Status::kOK, LogCategory::kEvents, "instantiated: body from " + settings.urdf_path);
}

Status Instance::setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                                 bool stop_time_defined, double stop_time) {
  const Status checked =
      checkExperiment(tolerance_defined, tolerance, start_time, stop_time_defined, stop_time);
  if (checked != Status::kOK) return checked;
  Status status = Status::kOK;
  if (tolerance_defined) {
    // The master's tolerance is a wish (OMSimulator always passes 1e-4): one outside what
    // solver.rtol allows is clamped into it, and the master is told.
    const Variable& rtol = variableNamed("solver.rtol");
    const double used = std::clamp(tolerance, rtol.min, rtol.max);
    if (used != tolerance) {
      log(Status::kWarning, LogCategory::kWarning,
          std::string(name(Call::kSetupExperiment)) + ": tolerance = " + formatNumber(tolerance) +
              " is outside " + rangeText(rtol) + ", solver.rtol's range; using " +
              formatNumber(used));
      status = Status::kWarning;
    }
    values_.settings.rtol = used;
    log(Status::kOK, LogCategory::kEvents, "solver.rtol = " + formatNumber(used) + " (tolerance)");
  }
  startExperiment(start_time, stop_time_defined, stop_time);
  return status;
}

CoSimulationSettings Instance::wantedSettings() const {
  CoSimulationSettings wanted = values_.settings;
  wanted.urdf_path = values_.urdf.empty() ? defaults_.settings.urdf_path : values_.urdf;
  wanted.control.friction = wanted.plant.contact.friction;
  wanted.control.qp_engine = static_cast<QpEngine>(values_.qp_solver);  // checked when set
  wanted.start_pose = values_.hold_pose ? StartPose::kHolding : StartPose::kArmsDown;
  return wanted;
}

void Instance::ensureSimulation() {
  const CoSimulationSettings wanted = wantedSettings();
  if (!simulation_ || !sameFixedSettings(simulation_->settings(), wanted)) {
    simulation_.reset();
    auto built = std::make_unique<CoSimulation>(wanted);
    const Model& model = built->plant().model;
    if (model.nq != kInterfaceNq || model.nv != kInterfaceNv)
      throw ModelError("model.urdf = '" + wanted.urdf_path + "': the body has nq = " +
                       std::to_string(model.nq) + ", nv = " + std::to_string(model.nv) +
                       "; this FMU's interface is for nq = 46, nv = 45 (6 root + 39 joints)");
    // Targets the master did not set follow this body's standing pose, which must lie within
    // their ranges (a URDF may put a hand frame anywhere): else no value of theirs is valid.
    FmuValues fresh = defaultValues(wanted.urdf_path, *built);
    const std::vector<Variable>& table = variables();
    const auto follows_pose = [&](std::size_t i) {
      return table[i].causality == Causality::kInput && table[i].real && !assigned_[i];
    };
    for (std::size_t i = 0; i < table.size(); ++i) {
      const double standing = follows_pose(i) ? table[i].real(fresh, table[i].index) : 0.0;
      if (follows_pose(i) && !acceptable(table[i], standing))
        throw ModelError("model.urdf = '" + wanted.urdf_path +
                         "': the body's standing pose gives '" + table[i].name + "' = " +
                         formatNumber(standing) + ", outside its range " + rangeText(table[i]));
    }
    simulation_ = std::move(built);
    log(Status::kOK, LogCategory::kEvents, "simulation built: body from " + wanted.urdf_path);
    for (std::size_t i = 0; i < table.size(); ++i)
      if (follows_pose(i))
        table[i].real(values_, table[i].index) = table[i].real(fresh, table[i].index);
  }
  simulation_->setControllerParameters(values_.settings.control);
  simulation_->setInputs(values_.inputs);
}

void Instance::startSimulationOver() {
  ensureSimulation();  // the same simulation if its fixed settings did not change
  simulation_->reset();
  simulation_->setControllerParameters(values_.settings.control);
  simulation_->setInputs(values_.inputs);
}

Status Instance::exitInitializationMode() {
  if (!allowed(name(Call::kExitInitializationMode), kInitialization)) return Status::kError;
  try {
    ensureSimulation();
  } catch (const std::exception& e) {
    phase_ = kError;
    return refuse((std::string(name(Call::kExitInitializationMode)) + ": ") + e.what());
  }
  phase_ = kStepComplete;
  terminated_ = false;
  last_successful_time_ = time();
  log(Status::kOK, LogCategory::kEvents, "initialized at t = " + formatNumber(time()));
  return Status::kOK;
}

Status Instance::reset() {
  if (!allowed(name(Call::kReset), kAnyLive)) return Status::kError;
  values_ = defaults_;
  assigned_.assign(assigned_.size(), false);
  start_time_ = 0.0;
  stop_time_defined_ = false;
  last_successful_time_ = communication_time_ = 0.0;
  terminated_ = false;
  phase_ = kInstantiated;
  try {
    startSimulationOver();
  } catch (const std::exception& e) {
    phase_ = kError;
    return refuse((std::string(name(Call::kReset)) + ": ") + e.what());
  }
  log(Status::kOK, LogCategory::kEvents, "reset: back to the state after instantiation");
  return Status::kOK;
}

// The FMU state: the instance's own fields, every settable variable by its FMI name (so a
// state names what it holds), then the simulation's memory. One list serves the writer and the
// reader, so that they cannot drift apart.
template <class Archive>
void Instance::visitState(Archive& a, long long& phase, bool& running) {
  visitTimes(a, phase);
  const std::vector<Variable>& table = variables();
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (!v.settable()) continue;
    if (v.real) a(v.name.c_str(), v.real(values_, v.index));
    if (v.integer) a(v.name.c_str(), v.integer(values_));
    if (v.boolean) a(v.name.c_str(), v.boolean(values_, v.index));
    if (v.string) a(v.name.c_str(), v.string(values_));
    bool assigned = assigned_[i];
    a((v.name + "/assigned").c_str(), assigned);
    assigned_[i] = assigned;
  }
  a("fmu.running", running);
}

std::vector<std::uint8_t> Instance::saveState() {
  SnapshotWriter a;
  a("fmu.interface", interfaceGuid());
  long long phase = phase_;
  bool running = (phase_ & (kStepComplete | kStepFailed | kTerminated)) && simulation_;
  visitState(a, phase, running);
  if (running) simulation_->save(a);
  return a.bytes();
}

void Instance::restoreState(const std::uint8_t* bytes, size_t size) {
  SnapshotReader a(bytes, size);
  readStateToken(a);
  long long phase = 0;
  bool running = false;
  visitState(a, phase, running);
  // A state read from bytes may be damaged: the values must pass the checks fmi2SetReal makes.
  for (const Variable& v : variables()) {
    if (holdsNumber(v) && !acceptable(v, numberOf(v, values_)))
      throw SnapshotError("the state holds '" + v.name +
                          "' = " + formatNumber(numberOf(v, values_)) + ", out of its range " +
                          rangeText(v));
  }
  checkRestoredTimes(phase);
  phase_ = static_cast<unsigned>(phase);
  if (running) {
    ensureSimulation();
    simulation_->restore(a);
    const double lag = start_time_ + simulation_->time() - communication_time_;
    if (!(std::fabs(lag) <= 1e-9 * std::max(1.0, std::fabs(communication_time_)) +
                                1e-9 * simulation_->settings().control.period))
      throw SnapshotError(
          "the state's simulation is at t = " + formatNumber(start_time_ + simulation_->time()) +
          ", the FMU at t = " + formatNumber(communication_time_));
  } else if (simulation_ && sameFixedSettings(simulation_->settings(), wantedSettings())) {
    startSimulationOver();
  } else {
    // Built when first needed (initialization mode's outputs, fmi2ExitInitializationMode): a
    // state saved before initialization or in the error state may hold settings that cannot
    // build a simulation, and restoring it must not fail for that.
    simulation_.reset();
  }
  a.expectEnd();
}

Status Instance::doStep(double communication_point, double step_size) {
  double end = 0.0;
  const Status checked = checkStep(communication_point, step_size, &end);
  if (checked != Status::kOK) return checked;
  // The simulation's clock starts at 0 at startTime; it may end a step up to 1e-9 periods off
  // `end` (it does not integrate slivers), while the FMU's time is the master's.
  const IntegrationStatus status = simulation_->advanceTo(end - start_time_);
  if (!status.ok) {
    phase_ = kStepFailed;
    terminated_ = true;
    last_successful_time_ = communication_time_ = start_time_ + simulation_->time();
    const bool work_cap = status.message.rfind("CV_TOO_MUCH_WORK", 0) == 0;
    log(Status::kDiscard, LogCategory::kWarning,
        std::string(name(Call::kDoStep)) +
            ": the integration failed at t = " + formatNumber(time()) + " (" + status.message +
            (work_cap ? "; solver.max_steps = " + std::to_string(values_.settings.max_steps) : "") +
            "); the step is discarded and the FMU cannot continue: the results up to t = " +
            formatNumber(time()) + " stand");
    return Status::kDiscard;
  }
  last_successful_time_ = communication_time_ = end;
  return Status::kOK;
}

}  // namespace vh::fmu
