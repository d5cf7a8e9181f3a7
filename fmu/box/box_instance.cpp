#include "fmu/box/box_instance.hpp"

#include <cmath>

#include "serialization/snapshot_archive.hpp"

namespace vh::fmu::box {

BoxInstance::BoxInstance(std::string name, Logger logger, bool logging_on, const Dialect& dialect)
    : Component(std::move(name), std::move(logger), logging_on, dialect), values_(startValues()) {
  log(Status::kOK, LogCategory::kEvents, "instantiated: the box");
}

Status BoxInstance::setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                                    bool stop_time_defined, double stop_time) {
  const Status checked =
      checkExperiment(tolerance_defined, tolerance, start_time, stop_time_defined, stop_time);
  if (checked != Status::kOK) return checked;
  if (tolerance_defined)
    log(Status::kOK, LogCategory::kEvents,
        "tolerance = " + formatNumber(tolerance) +
            " not used: RK4 substeps of at most solver.max_substep integrate the box");
  startExperiment(start_time, stop_time_defined, stop_time);
  return Status::kOK;
}

vh::box::BoxSimulation BoxInstance::startedSimulation() const {
  vh::box::BoxSimulation simulation(parametersOf(values_));
  simulation.initialize(handsOf(values_));
  return simulation;
}

Status BoxInstance::exitInitializationMode() {
  if (!allowed(name(Call::kExitInitializationMode), kInitialization)) return Status::kError;
  const std::string problem = vh::box::substepProblem(parametersOf(values_), handsOf(values_));
  if (!problem.empty()) {
    phase_ = kError;  // as the body: Reset or an FMU state from before brings it back
    return refuse(std::string(name(Call::kExitInitializationMode)) + ": " + problem);
  }
  simulation_ = startedSimulation();
  phase_ = kStepComplete;
  terminated_ = false;
  last_successful_time_ = time();
  log(Status::kOK, LogCategory::kEvents,
      "initialized at t = " + formatNumber(time()) + ": the box at rest in the hands, " +
          formatNumber(simulation_->sag()) + " m below them");
  return Status::kOK;
}

Status BoxInstance::reset() {
  if (!allowed(name(Call::kReset), kAnyLive)) return Status::kError;
  values_ = startValues();
  startExperiment(0.0, false, 0.0);
  terminated_ = false;
  phase_ = kInstantiated;
  simulation_.reset();
  log(Status::kOK, LogCategory::kEvents, "reset: back to the state after instantiation");
  return Status::kOK;
}

bool BoxInstance::countMatches(const char* function, size_t n, size_t n_values) const {
  if (!dialect_.arrays || n == n_values) return true;
  refuse(std::string(function) + ": nValues = " + std::to_string(n_values) + ", but the " +
         std::to_string(n) + " value reference(s) hold " + std::to_string(n) +
         " value(s) (this FMU has no arrays)");
  return false;
}

const BoxVariable* BoxInstance::lookup(ValueReference vr, const char* function,
                                       const std::string& value) const {
  const std::string shown = value.empty() ? "" : " (value " + value + ")";
  if (dialect_.arrays && vr == timeReference()) return &timeVariable();
  if (vr >= variables().size()) {
    refuse(std::string(function) + ": value reference " + std::to_string(vr) + shown +
           " does not exist (0.." + std::to_string(variables().size() - 1) + ")");
    return nullptr;
  }
  return &variables()[vr];
}

Status BoxInstance::noneOfType(Call call, int type, const ValueReference vr[], size_t n,
                               size_t n_values) const {
  const char* function = name(call);
  const bool get =
      call == Call::kGetInteger || call == Call::kGetBoolean || call == Call::kGetString;
  if (!allowed(function, get ? kReadable : kSettable)) return Status::kError;
  if (!countMatches(function, n, n_values)) return Status::kError;
  if (n == 0) return Status::kOK;
  if (vr == nullptr) return refuse(std::string(function) + ": NULL argument");
  const BoxVariable* v = lookup(vr[0], function, "");
  if (v == nullptr) return Status::kError;
  return refuse(std::string(function) + ": value reference " + std::to_string(vr[0]) + " is '" +
                v->name + "', a " + dialect_.type_names[0] + " variable, not " +
                dialect_.type_names[type] + " (the box has " + dialect_.type_names[0] +
                " variables only)");
}

const vh::box::BoxSimulation* BoxInstance::simulationNow() {
  if (phase_ == kInitialization) simulation_ = startedSimulation();
  return simulation_ ? &*simulation_ : nullptr;
}

Status BoxInstance::getReal(const ValueReference vr[], size_t n, double value[], size_t n_values) {
  const char* function = name(Call::kGetReal);
  if (!allowed(function, kReadable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, n, n_values)) return Status::kError;
  std::vector<double> outputs;  // computed once, if an output is asked for
  for (size_t i = 0; i < n; ++i) {
    const BoxVariable* v = lookup(vr[i], function, "");
    if (v == nullptr) return Status::kError;
    if (v == &timeVariable()) {
      value[i] = time();
    } else if (v->settable()) {
      value[i] = values_[vr[i]];
    } else {
      if (outputs.empty()) {
        const vh::box::BoxSimulation* simulation = simulationNow();
        if (simulation == nullptr)
          return refuse(std::string(function) + ": '" + v->name +
                        "' is not available: no simulation (initialization failed)");
        outputs = outputsOf(*simulation, handsOf(values_));
      }
      value[i] = outputs[vr[i] - kFirstOutput];
    }
  }
  return Status::kOK;
}

Status BoxInstance::setReal(const ValueReference vr[], size_t n, const double value[],
                            size_t n_values) {
  const char* function = name(Call::kSetReal);
  if (!allowed(function, kSettable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, n, n_values)) return Status::kError;
  // All values are checked before any is applied: a refused call changes nothing.
  for (size_t i = 0; i < n; ++i) {
    const std::string shown = formatNumber(value[i]);
    const BoxVariable* v = lookup(vr[i], function, shown);
    if (v == nullptr) return Status::kError;
    const std::string what = std::string(function) + ": '" + v->name + "' = " + shown;
    if (!v->settable())
      return refuse(what + " refused: '" + v->name + "' is " +
                    (v == &timeVariable()                              ? "the independent variable"
                     : v->causality == Causality::kCalculatedParameter ? "a calculated parameter"
                                                                       : "an output") +
                    " and cannot be set");
    if (v->causality == Causality::kParameter && v->variability == Variability::kFixed &&
        !(phase_ & (kInstantiated | kInitialization)))
      return refuse(what + " refused: '" + v->name +
                    "' is a fixed parameter: it can only be set before " +
                    name(Call::kExitInitializationMode));
    if (!std::isfinite(value[i])) return refuse(what + " is not a finite number");
    if (!acceptable(*v, value[i])) return refuse(what + " is out of its range " + rangeText(*v));
  }
  for (size_t i = 0; i < n; ++i) values_[vr[i]] = value[i];
  if (simulation_) simulation_->setDamping(values_[kDamping], values_[kDampingRot]);
  return Status::kOK;
}

Status BoxInstance::doStep(double communication_point, double step_size) {
  double end = 0.0;
  const Status checked = checkStep(communication_point, step_size, &end);
  if (checked != Status::kOK) return checked;
  // A damping tuned up or hands set far apart since initialization may make the box's modes too
  // fast for the shortest substep: the step is not taken (as a failed integration of the body).
  const std::string problem = vh::box::substepProblem(parametersOf(values_), handsOf(values_));
  if (!problem.empty()) {
    phase_ = kStepFailed;
    terminated_ = true;
    log(Status::kDiscard, LogCategory::kWarning,
        std::string(name(Call::kDoStep)) + ": at t = " + formatNumber(time()) + ", " + problem +
            "; the step is discarded and the FMU cannot continue: the results up to t = " +
            formatNumber(time()) + " stand");
    return Status::kDiscard;
  }
  // The simulation's clock starts at 0 at startTime.
  const double dt = (end - start_time_) - simulation_->time();
  // The step's start, so that a step that fails leaves the box where the last good one did:
  // what the master reads, and a state it saves, are those results (a non-finite state could
  // not be restored).
  const vh::box::BoxSimulation step_start = *simulation_;
  if (dt > 0.0) simulation_->advance(dt, handsOf(values_));
  if (!simulation_->finite()) {
    *simulation_ = step_start;
    phase_ = kStepFailed;
    terminated_ = true;
    log(Status::kDiscard, LogCategory::kWarning,
        std::string(name(Call::kDoStep)) +
            ": the box's state is no longer finite after t = " + formatNumber(time()) +
            " (the hands' inputs moved too fast for the grips?); the step "
            "is discarded and the FMU cannot continue: the results up to t = " +
            formatNumber(time()) + " stand");
    return Status::kDiscard;
  }
  last_successful_time_ = communication_time_ = end;
  return Status::kOK;
}

// The FMU state: the instance's times and phase, every settable variable by name, then the
// simulation's memory; one list for writer and reader.
template <class Archive>
void BoxInstance::visitState(Archive& a, long long& phase, bool& running) {
  visitTimes(a, phase);
  const std::vector<BoxVariable>& table = variables();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].settable()) a(table[i].name.c_str(), values_[i]);
  a("fmu.running", running);
}

std::vector<std::uint8_t> BoxInstance::saveState() {
  SnapshotWriter a;
  a("fmu.interface", interfaceGuid());
  long long phase = phase_;
  bool running = simulation_.has_value() && phase_ != kInitialization;
  visitState(a, phase, running);
  if (running) simulation_->visit(a);
  return a.bytes();
}

void BoxInstance::restoreState(const std::uint8_t* bytes, size_t size) {
  SnapshotReader a(bytes, size);
  readStateToken(a);
  long long phase = 0;
  bool running = false;
  visitState(a, phase, running);
  // A state read from bytes may be damaged: the values must pass the checks SetReal makes.
  const std::vector<BoxVariable>& table = variables();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].settable() && !acceptable(table[i], values_[i]))
      throw SnapshotError("the state holds '" + table[i].name + "' = " + formatNumber(values_[i]) +
                          ", out of its range " + rangeText(table[i]));
  checkRestoredTimes(phase);
  phase_ = static_cast<unsigned>(phase);
  if (running) {
    vh::box::BoxSimulation simulation(parametersOf(values_));
    simulation.visit(a);
    if (!simulation.finite()) throw SnapshotError("the state's box is not finite");
    const double lag = start_time_ + simulation.time() - communication_time_;
    if (!(std::fabs(lag) <= 1e-9 * std::max(1.0, std::fabs(communication_time_))))
      throw SnapshotError(
          "the state's box is at t = " + formatNumber(start_time_ + simulation.time()) +
          ", the FMU at t = " + formatNumber(communication_time_));
    simulation_ = simulation;
  } else {
    simulation_.reset();
    if (phase_ & (kStepComplete | kStepFailed | kTerminated))
      throw SnapshotError("the state is past initialization but holds no box");
  }
  a.expectEnd();
}

}  // namespace vh::fmu::box
