#include "fmu/instance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "multibody/model_error.hpp"
#include "multibody/urdf_file.hpp"

namespace vh::fmu {
namespace {

constexpr unsigned kAnyLive =
    kInstantiated | kInitialization | kStepComplete | kStepFailed | kTerminated | kError;
constexpr unsigned kReadable = kInitialization | kStepComplete | kStepFailed | kTerminated | kError;

const char* kCategoryNames[4] = {"logStatusError", "logStatusWarning", "logEvents", "logAll"};

std::string rangeText(const Variable& v) {
  return std::string(v.min_exclusive ? "(" : "[") + formatNumber(v.min) + ", " +
         (std::isinf(v.max) ? std::string("inf)") : formatNumber(v.max) + "]");
}

// Finite and inside the variable's range: what fmi2SetReal and fmi2SetInteger accept.
bool acceptable(const Variable& v, double x) {
  const bool below = v.min_exclusive ? !(x > v.min) : !(x >= v.min);
  return std::isfinite(x) && !below && !(x > v.max);
}

// A settable Real or Integer variable's value, for the range check of a restored state.
bool holdsNumber(const Variable& v) {
  return v.settable() && (v.real || v.integer);
}
double numberOf(const Variable& v, FmuValues& values) {
  return v.real ? v.real(values, v.index) : static_cast<double>(v.integer(values));
}

// The fixed settings, which need a new simulation when they change.
bool sameFixedSettings(const CoSimulationSettings& a, const CoSimulationSettings& b) {
  return a.urdf_path == b.urdf_path && a.plant.contact.friction == b.plant.contact.friction &&
         a.plant.contact.stiffness == b.plant.contact.stiffness &&
         a.plant.contact.damping == b.plant.contact.damping &&
         a.plant.body_contact_stiffness == b.plant.body_contact_stiffness &&
         a.plant.fall_duration == b.plant.fall_duration && a.control.period == b.control.period &&
         a.control.posture_frequency == b.control.posture_frequency &&
         a.control.qp_engine == b.control.qp_engine && a.rtol == b.rtol && a.atol == b.atol &&
         a.max_steps == b.max_steps;
}

// The FMU state handed to the master: the serialized bytes (one format for both uses).
struct StateBlob {
  std::vector<std::uint8_t> bytes;
};

// Serialized states end in a 64-bit FNV-1a checksum of the snapshot, little-endian, so that a
// truncated or damaged copy is refused as such at fmi2DeSerializeFMUstate.
constexpr std::size_t kChecksumBytes = 8;
std::uint64_t stateChecksum(const std::uint8_t* bytes, std::size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

}  // namespace

Instance::Instance(std::string name, std::string resource_directory,
                   const fmi2CallbackFunctions& callbacks, bool logging_on)
    : name_(std::move(name)),
      resource_directory_(std::move(resource_directory)),
      callbacks_(callbacks),
      assigned_(variables().size(), false) {
  if (logging_on) category_on_[2] = category_on_[3] = true;
  CoSimulationSettings settings;
  settings.urdf_path = resource_directory_ + "/virtual_human.urdf";
  simulation_ = std::make_unique<CoSimulation>(settings);
  defaults_ = defaultValues(settings.urdf_path, *simulation_);
  values_ = defaults_;
  log(fmi2OK, LogCategory::kEvents, "instantiated: body from " + settings.urdf_path);
}

void Instance::log(fmi2Status status, LogCategory category, const std::string& message) const {
  if (callbacks_.logger == nullptr || !category_on_[static_cast<int>(category)]) return;
  std::string escaped;
  for (char c : message) {
    escaped += c;
    if (c == '%') escaped += '%';
  }
  callbacks_.logger(callbacks_.componentEnvironment, name_.c_str(), status,
                    kCategoryNames[static_cast<int>(category)], escaped.c_str());
}

fmi2Status Instance::refuse(const std::string& message) const {
  log(fmi2Error, LogCategory::kError, message);
  return fmi2Error;
}

bool Instance::allowed(const char* function, unsigned phases) const {
  if (phase_ & phases) {
    if (category_on_[static_cast<int>(LogCategory::kAll)])
      log(fmi2OK, LogCategory::kAll, std::string(function) + " called");
    return true;
  }
  const char* state = phase_ == kInstantiated     ? "instantiated"
                      : phase_ == kInitialization ? "initialization mode"
                      : phase_ == kStepComplete   ? "step complete"
                      : phase_ == kStepFailed     ? "step failed"
                      : phase_ == kTerminated     ? "terminated"
                                                  : "error";
  refuse(std::string("illegal call: ") + function + " is not allowed in state '" + state + "'");
  return false;
}

double Instance::time() const {
  return communication_time_;
}

fmi2Status Instance::setDebugLogging(bool logging_on, size_t count, const fmi2String categories[]) {
  if (!allowed("fmi2SetDebugLogging", kAnyLive)) return fmi2Error;
  if (count == 0) {
    for (bool& on : category_on_) on = logging_on;
    return fmi2OK;
  }
  if (categories == nullptr) return refuse("fmi2SetDebugLogging: categories is NULL");
  // All names are checked before any category is switched: a refused call changes nothing.
  bool wanted[4] = {false, false, false, false};
  for (size_t i = 0; i < count; ++i) {
    const std::string name = categories[i] ? categories[i] : "";
    const auto known = std::find(std::begin(kCategoryNames), std::end(kCategoryNames), name);
    if (known == std::end(kCategoryNames))
      return refuse("fmi2SetDebugLogging: unknown log category '" + name +
                    "' (known: logStatusError, logStatusWarning, logEvents, logAll)");
    wanted[known - std::begin(kCategoryNames)] = true;
  }
  for (int k = 0; k < 4; ++k)
    if (wanted[k]) category_on_[k] = logging_on;
  return fmi2OK;
}

fmi2Status Instance::setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                                     bool stop_time_defined, double stop_time) {
  if (!allowed("fmi2SetupExperiment", kInstantiated)) return fmi2Error;
  if (!std::isfinite(start_time))
    return refuse("fmi2SetupExperiment: startTime = " + formatNumber(start_time) +
                  " is not finite");
  if (stop_time_defined && !(stop_time >= start_time))
    return refuse("fmi2SetupExperiment: stopTime = " + formatNumber(stop_time) +
                  " is before startTime = " + formatNumber(start_time));
  if (tolerance_defined && !(tolerance > 0.0 && tolerance < 1.0))
    return refuse("fmi2SetupExperiment: tolerance = " + formatNumber(tolerance) +
                  " is out of its range (0, 1)");
  fmi2Status status = fmi2OK;
  if (tolerance_defined) {
    // The master's tolerance is a wish (OMSimulator always passes 1e-4): one outside what
    // solver.rtol allows is clamped into it, and the master is told.
    const Variable& rtol = variableNamed("solver.rtol");
    const double used = std::clamp(tolerance, rtol.min, rtol.max);
    if (used != tolerance) {
      log(fmi2Warning, LogCategory::kWarning,
          "fmi2SetupExperiment: tolerance = " + formatNumber(tolerance) + " is outside " +
              rangeText(rtol) + ", solver.rtol's range; using " + formatNumber(used));
      status = fmi2Warning;
    }
    values_.settings.rtol = used;
    log(fmi2OK, LogCategory::kEvents, "solver.rtol = " + formatNumber(used) + " (tolerance)");
  }
  start_time_ = start_time;
  stop_time_defined_ = stop_time_defined;
  stop_time_ = stop_time;
  last_successful_time_ = communication_time_ = start_time;
  return status;
}

CoSimulationSettings Instance::wantedSettings() const {
  CoSimulationSettings wanted = values_.settings;
  wanted.urdf_path = values_.urdf.empty() ? defaults_.settings.urdf_path : values_.urdf;
  wanted.control.friction = wanted.plant.contact.friction;
  wanted.control.qp_engine = static_cast<QpEngine>(values_.qp_solver);  // checked when set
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
    simulation_ = std::move(built);
    log(fmi2OK, LogCategory::kEvents, "simulation built: body from " + wanted.urdf_path);
    // Targets the master did not set follow this body's standing pose.
    FmuValues fresh = defaultValues(wanted.urdf_path, *simulation_);
    const std::vector<Variable>& table = variables();
    for (std::size_t i = 0; i < table.size(); ++i)
      if (table[i].causality == Causality::kInput && table[i].real && !assigned_[i])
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

fmi2Status Instance::enterInitializationMode() {
  if (!allowed("fmi2EnterInitializationMode", kInstantiated)) return fmi2Error;
  phase_ = kInitialization;
  return fmi2OK;
}

fmi2Status Instance::exitInitializationMode() {
  if (!allowed("fmi2ExitInitializationMode", kInitialization)) return fmi2Error;
  try {
    ensureSimulation();
  } catch (const std::exception& e) {
    phase_ = kError;
    return refuse(std::string("fmi2ExitInitializationMode: ") + e.what());
  }
  phase_ = kStepComplete;
  terminated_ = false;
  last_successful_time_ = time();
  log(fmi2OK, LogCategory::kEvents, "initialized at t = " + formatNumber(time()));
  return fmi2OK;
}

fmi2Status Instance::terminate() {
  if (!allowed("fmi2Terminate", kStepComplete | kStepFailed)) return fmi2Error;
  phase_ = kTerminated;
  return fmi2OK;
}

fmi2Status Instance::reset() {
  if (!allowed("fmi2Reset", kAnyLive)) return fmi2Error;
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
    return refuse(std::string("fmi2Reset: ") + e.what());
  }
  log(fmi2OK, LogCategory::kEvents, "reset: back to the state after instantiation");
  return fmi2OK;
}

const Variable* Instance::lookup(fmi2ValueReference vr, VariableType type, const char* function,
                                 const std::string& value) const {
  const std::vector<Variable>& table = variables();
  if (vr >= table.size()) {
    refuse(std::string(function) + ": value reference " + std::to_string(vr) +
           (value.empty() ? "" : " (value " + value + ")") + " does not exist (0.." +
           std::to_string(table.size() - 1) + ")");
    return nullptr;
  }
  const Variable& v = table[vr];
  if (v.type != type) {
    const char* names[] = {"Real", "Integer", "Boolean", "String"};
    refuse(std::string(function) + ": value reference " + std::to_string(vr) +
           (value.empty() ? "" : " (value " + value + ")") + " is '" + v.name + "', a " +
           names[static_cast<int>(v.type)] + " variable, not " + names[static_cast<int>(type)]);
    return nullptr;
  }
  return &v;
}

bool Instance::readable(const Variable& v, const char* function) {
  if (v.output == nullptr) return true;
  try {
    if (phase_ == kInitialization) ensureSimulation();
  } catch (const std::exception& e) {
    refuse(std::string(function) + ": '" + v.name + "' cannot be computed: " + e.what());
    return false;
  }
  if (!simulation_) {
    refuse(std::string(function) + ": '" + v.name + "' is not available: no simulation");
    return false;
  }
  return true;
}

fmi2Status Instance::getReal(const fmi2ValueReference vr[], size_t n, fmi2Real value[]) {
  if (!allowed("fmi2GetReal", kReadable)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2GetReal: NULL argument");
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = lookup(vr[i], VariableType::kReal, "fmi2GetReal");
    if (v == nullptr || !readable(*v, "fmi2GetReal")) return fmi2Error;
    if (v->output) {
      const OutputView view{*simulation_, simulation_->outputs(), simulation_->control()};
      value[i] = v->output(view, v->index);
    } else {
      value[i] = v->real(values_, v->index);
    }
  }
  return fmi2OK;
}

fmi2Status Instance::getInteger(const fmi2ValueReference vr[], size_t n, fmi2Integer value[]) {
  if (!allowed("fmi2GetInteger", kReadable)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2GetInteger: NULL argument");
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = lookup(vr[i], VariableType::kInteger, "fmi2GetInteger");
    if (v == nullptr || !readable(*v, "fmi2GetInteger")) return fmi2Error;
    if (v->output) {
      const OutputView view{*simulation_, simulation_->outputs(), simulation_->control()};
      value[i] = static_cast<fmi2Integer>(v->output(view, v->index));
    } else {
      value[i] = v->integer(values_);
    }
  }
  return fmi2OK;
}

fmi2Status Instance::getBoolean(const fmi2ValueReference vr[], size_t n, fmi2Boolean value[]) {
  if (!allowed("fmi2GetBoolean", kReadable)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2GetBoolean: NULL argument");
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = lookup(vr[i], VariableType::kBoolean, "fmi2GetBoolean");
    if (v == nullptr || !readable(*v, "fmi2GetBoolean")) return fmi2Error;
    if (v->output) {
      const OutputView view{*simulation_, simulation_->outputs(), simulation_->control()};
      value[i] = v->output(view, v->index) != 0.0 ? fmi2True : fmi2False;
    } else {
      value[i] = v->boolean(values_, v->index) ? fmi2True : fmi2False;
    }
  }
  return fmi2OK;
}

fmi2Status Instance::getString(const fmi2ValueReference vr[], size_t n, fmi2String value[]) {
  if (!allowed("fmi2GetString", kReadable)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2GetString: NULL argument");
  for (size_t i = 0; i < n; ++i)
    if (lookup(vr[i], VariableType::kString, "fmi2GetString") == nullptr) return fmi2Error;
  // One copy per value asked for (the same variable may be asked twice); the pointers stay
  // valid until the next call, as FMI 2.0 allows.
  string_buffers_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    string_buffers_[i] = v.string(values_);
    value[i] = string_buffers_[i].c_str();
  }
  return fmi2OK;
}

fmi2Status Instance::checkSettable(const Variable& v, const char* function,
                                   const std::string& value) const {
  const std::string what = std::string(function) + ": '" + v.name + "' = " + value;
  if (!v.settable())
    return refuse(what + " refused: '" + v.name + "' is " +
                  (v.causality == Causality::kOutput ? "an output" : "a calculated parameter") +
                  " and cannot be set");
  const bool fixed = v.causality == Causality::kParameter && v.variability == Variability::kFixed;
  const unsigned phases =
      fixed ? (kInstantiated | kInitialization) : (kInstantiated | kInitialization | kStepComplete);
  if (!(phase_ & phases))
    return refuse(what + " refused: '" + v.name + "' is " +
                  (fixed ? "a fixed parameter: it can only be set before "
                           "fmi2ExitInitializationMode"
                         : "not settable in this state (only before or between steps)"));
  return fmi2OK;
}

void Instance::applyToSimulation(const Variable& v) {
  if (phase_ != kStepComplete || !simulation_) return;  // before: ensureSimulation applies all
  if (v.causality == Causality::kInput)
    simulation_->setInputs(values_.inputs);
  else
    simulation_->setControllerParameters(values_.settings.control);
}

fmi2Status Instance::setReal(const fmi2ValueReference vr[], size_t n, const fmi2Real value[]) {
  if (!allowed("fmi2SetReal", kInstantiated | kInitialization | kStepComplete)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2SetReal: NULL argument");
  // All values are checked before any is applied: a refused call changes nothing.
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = lookup(vr[i], VariableType::kReal, "fmi2SetReal", formatNumber(value[i]));
    if (v == nullptr || checkSettable(*v, "fmi2SetReal", formatNumber(value[i])) != fmi2OK)
      return fmi2Error;
    const double x = value[i];
    if (!std::isfinite(x))
      return refuse("fmi2SetReal: '" + v->name + "' = " + formatNumber(x) +
                    " is not a finite number");
    if (!acceptable(*v, x))
      return refuse("fmi2SetReal: '" + v->name + "' = " + formatNumber(x) +
                    " is out of its range " + rangeText(*v));
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    v.real(values_, v.index) = value[i];
    assigned_[vr[i]] = true;
    applyToSimulation(v);
  }
  return fmi2OK;
}

fmi2Status Instance::setInteger(const fmi2ValueReference vr[], size_t n,
                                const fmi2Integer value[]) {
  if (!allowed("fmi2SetInteger", kInstantiated | kInitialization | kStepComplete)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2SetInteger: NULL argument");
  // All values are checked before any is applied: a refused call changes nothing.
  for (size_t i = 0; i < n; ++i) {
    const std::string shown = std::to_string(value[i]);
    const Variable* v = lookup(vr[i], VariableType::kInteger, "fmi2SetInteger", shown);
    if (v == nullptr || checkSettable(*v, "fmi2SetInteger", shown) != fmi2OK) return fmi2Error;
    if (!acceptable(*v, value[i]))
      return refuse("fmi2SetInteger: '" + v->name + "' = " + shown + " is out of its range " +
                    rangeText(*v));
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    v.integer(values_) = value[i];
    assigned_[vr[i]] = true;
  }
  return fmi2OK;
}

fmi2Status Instance::setBoolean(const fmi2ValueReference vr[], size_t n,
                                const fmi2Boolean value[]) {
  if (!allowed("fmi2SetBoolean", kInstantiated | kInitialization | kStepComplete)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2SetBoolean: NULL argument");
  for (size_t i = 0; i < n; ++i) {
    const std::string shown = std::to_string(value[i]);
    const Variable* v = lookup(vr[i], VariableType::kBoolean, "fmi2SetBoolean", shown);
    if (v == nullptr || checkSettable(*v, "fmi2SetBoolean", shown) != fmi2OK) return fmi2Error;
    if (value[i] != fmi2True && value[i] != fmi2False)
      return refuse("fmi2SetBoolean: '" + v->name + "' = " + std::to_string(value[i]) +
                    " is neither fmi2True (1) nor fmi2False (0)");
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    v.boolean(values_, v.index) = value[i] == fmi2True;
    assigned_[vr[i]] = true;
    applyToSimulation(v);
  }
  return fmi2OK;
}

fmi2Status Instance::setString(const fmi2ValueReference vr[], size_t n, const fmi2String value[]) {
  if (!allowed("fmi2SetString", kInstantiated | kInitialization | kStepComplete)) return fmi2Error;
  if (n > 0 && (vr == nullptr || value == nullptr)) return refuse("fmi2SetString: NULL argument");
  for (size_t i = 0; i < n; ++i) {
    const std::string shown = value[i] ? std::string("'") + value[i] + "'" : "NULL";
    const Variable* v = lookup(vr[i], VariableType::kString, "fmi2SetString", shown);
    if (v == nullptr || checkSettable(*v, "fmi2SetString", shown) != fmi2OK) return fmi2Error;
    if (value[i] == nullptr) return refuse("fmi2SetString: '" + v->name + "' = NULL");
    const std::string path = value[i];
    const std::string problem = path.empty() ? std::string() : urdfFileProblem(path);
    if (!problem.empty())
      return refuse("fmi2SetString: '" + v->name + "' = '" + path + "': " + problem);
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    v.string(values_) = value[i];
    assigned_[vr[i]] = true;
  }
  return fmi2OK;
}

// The FMU state: the instance's own fields, every settable variable by its FMI name (so a
// state names what it holds), then the simulation's memory. One list serves the writer and the
// reader, so that they cannot drift apart.
template <class Archive>
void Instance::visitState(Archive& a, long long& phase, bool& running) {
  a("fmu.phase", phase);
  a("fmu.start_time", start_time_);
  a("fmu.stop_time_defined", stop_time_defined_);
  a("fmu.stop_time", stop_time_);
  a("fmu.last_successful_time", last_successful_time_);
  a("fmu.time", communication_time_);
  a("fmu.terminated", terminated_);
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
  std::string interface;
  a("fmu.interface", interface);
  if (interface != interfaceGuid())
    throw SnapshotError("the state is of another FMU interface (" + interface + ", this is " +
                        interfaceGuid() + ")");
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
  const unsigned known[] = {kInstantiated, kInitialization, kStepComplete,
                            kStepFailed,   kTerminated,     kError};
  if (std::find(std::begin(known), std::end(known), static_cast<unsigned>(phase)) ==
      std::end(known))
    throw SnapshotError("the state holds an unknown FMU phase " + std::to_string(phase));
  const auto finite = [](double t) { return std::isfinite(t); };
  if (!finite(start_time_) || !finite(communication_time_) || !finite(last_successful_time_) ||
      (stop_time_defined_ && !(stop_time_ >= start_time_)) ||  // +inf: fmi2SetupExperiment's
      communication_time_ < start_time_ || last_successful_time_ < start_time_ ||
      last_successful_time_ > communication_time_)
    throw SnapshotError("the state holds inconsistent times: startTime " +
                        formatNumber(start_time_) + ", t " + formatNumber(communication_time_) +
                        ", last successful " + formatNumber(last_successful_time_) +
                        (stop_time_defined_ ? ", stopTime " + formatNumber(stop_time_) : ""));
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

fmi2Status Instance::getState(fmi2FMUstate* state) {
  if (!allowed("fmi2GetFMUstate", kAnyLive)) return fmi2Error;
  if (state == nullptr) return refuse("fmi2GetFMUstate: FMUstate is NULL");
  StateBlob* blob = static_cast<StateBlob*>(*state);
  if (blob == nullptr) blob = new StateBlob;  // else overwrite the one the master passes back
  blob->bytes = saveState();
  *state = blob;
  log(fmi2OK, LogCategory::kEvents, "FMU state saved at t = " + formatNumber(time()));
  return fmi2OK;
}

fmi2Status Instance::setState(fmi2FMUstate state) {
  if (!allowed("fmi2SetFMUstate", kAnyLive)) return fmi2Error;
  if (state == nullptr) return refuse("fmi2SetFMUstate: FMUstate is NULL");
  const StateBlob& blob = *static_cast<StateBlob*>(state);
  // A state that turns out unreadable half-way must not leave this instance half-restored.
  const std::vector<std::uint8_t> backup = saveState();
  try {
    restoreState(blob.bytes.data(), blob.bytes.size());
  } catch (const std::exception& e) {
    try {
      restoreState(backup.data(), backup.size());
    } catch (const std::exception& again) {
      phase_ = kError;  // cannot happen for a state this instance wrote, but never half-restored
      return refuse(std::string("fmi2SetFMUstate: ") + e.what() +
                    "; restoring the previous state failed too: " + again.what());
    }
    return refuse(std::string("fmi2SetFMUstate: ") + e.what());
  }
  log(fmi2OK, LogCategory::kEvents, "FMU state restored at t = " + formatNumber(time()));
  return fmi2OK;
}

fmi2Status Instance::freeState(fmi2FMUstate* state) {
  if (!allowed("fmi2FreeFMUstate", kAnyLive)) return fmi2Error;
  if (state == nullptr) return refuse("fmi2FreeFMUstate: FMUstate is NULL");
  delete static_cast<StateBlob*>(*state);
  *state = nullptr;
  return fmi2OK;
}

fmi2Status Instance::serializedStateSize(fmi2FMUstate state, size_t* size) {
  if (!allowed("fmi2SerializedFMUstateSize", kAnyLive)) return fmi2Error;
  if (state == nullptr || size == nullptr)
    return refuse("fmi2SerializedFMUstateSize: NULL argument");
  *size = static_cast<StateBlob*>(state)->bytes.size() + kChecksumBytes;
  return fmi2OK;
}

fmi2Status Instance::serializeState(fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  if (!allowed("fmi2SerializeFMUstate", kAnyLive)) return fmi2Error;
  if (state == nullptr || bytes == nullptr) return refuse("fmi2SerializeFMUstate: NULL argument");
  const StateBlob& blob = *static_cast<StateBlob*>(state);
  const std::size_t needed = blob.bytes.size() + kChecksumBytes;
  if (size < needed)
    return refuse("fmi2SerializeFMUstate: size = " + std::to_string(size) + ", the state needs " +
                  std::to_string(needed) + " bytes");
  for (size_t i = 0; i < blob.bytes.size(); ++i) bytes[i] = static_cast<fmi2Byte>(blob.bytes[i]);
  const std::uint64_t checksum = stateChecksum(blob.bytes.data(), blob.bytes.size());
  for (std::size_t k = 0; k < kChecksumBytes; ++k)
    bytes[blob.bytes.size() + k] = static_cast<fmi2Byte>((checksum >> (8 * k)) & 0xff);
  return fmi2OK;
}

fmi2Status Instance::deserializeState(const fmi2Byte bytes[], size_t size, fmi2FMUstate* state) {
  if (!allowed("fmi2DeSerializeFMUstate", kAnyLive)) return fmi2Error;
  if (bytes == nullptr || state == nullptr) return refuse("fmi2DeSerializeFMUstate: NULL argument");
  if (size < kChecksumBytes)
    return refuse("fmi2DeSerializeFMUstate: size = " + std::to_string(size) +
                  ": too short to be a state of this FMU");
  std::vector<std::uint8_t> copy(size - kChecksumBytes);
  for (size_t i = 0; i < copy.size(); ++i) copy[i] = static_cast<std::uint8_t>(bytes[i]);
  std::uint64_t stored = 0;
  for (std::size_t k = 0; k < kChecksumBytes; ++k)
    stored |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(bytes[copy.size() + k]))
              << (8 * k);
  if (stored != stateChecksum(copy.data(), copy.size()))
    return refuse("fmi2DeSerializeFMUstate: the " + std::to_string(size) +
                  " bytes fail their checksum: the state is truncated or damaged");
  try {
    SnapshotReader header(copy.data(), copy.size());  // magic and version, checked now
    std::string interface;
    header("fmu.interface", interface);
    if (interface != interfaceGuid())
      throw SnapshotError("the state is of another FMU interface (" + interface + ")");
  } catch (const std::exception& e) {
    return refuse(std::string("fmi2DeSerializeFMUstate: ") + e.what());
  }
  StateBlob* blob = static_cast<StateBlob*>(*state);
  if (blob == nullptr) blob = new StateBlob;
  blob->bytes = std::move(copy);
  *state = blob;
  return fmi2OK;
}

fmi2Status Instance::doStep(double communication_point, double step_size) {
  if (!allowed("fmi2DoStep", kStepComplete)) return fmi2Error;
  const double now = time();
  if (!std::isfinite(communication_point) || !std::isfinite(step_size) || !(step_size > 0.0))
    return refuse("fmi2DoStep: currentCommunicationPoint = " + formatNumber(communication_point) +
                  ", communicationStepSize = " + formatNumber(step_size) +
                  ": the step size must be a finite number > 0");
  if (std::fabs(communication_point - now) > 1e-9 * std::max(1.0, std::fabs(now)))
    return refuse("fmi2DoStep: currentCommunicationPoint = " + formatNumber(communication_point) +
                  ", but the FMU is at t = " + formatNumber(now));
  const double end = communication_point + step_size;
  // The communication point may differ from the FMU's time by rounding; the step must still
  // end after it, and be resolvable at this time (1e-5 s is below a double's spacing at 1e11 s):
  // the FMU advances by end - now, which must be the step asked for within half of it.
  if (!(end > now) || std::fabs((end - now) - step_size) > 0.5 * step_size)
    return refuse(
        "fmi2DoStep: the step from currentCommunicationPoint = " +
        formatNumber(communication_point) + " by communicationStepSize = " +
        formatNumber(step_size) + " ends at t = " + formatNumber(end) +
        (end > now ? ", " + formatNumber(end - now) + " s after" : ", not after") +
        " the FMU's time " + formatNumber(now) +
        (end - communication_point != step_size ? " (the step is below the resolution of t)" : ""));
  if (stop_time_defined_ && end > stop_time_ + 1e-9 * std::max(1.0, std::fabs(stop_time_)))
    return refuse("fmi2DoStep: the step ends at t = " + formatNumber(end) +
                  ", after stopTime = " + formatNumber(stop_time_));
  // The simulation's clock starts at 0 at startTime; it may end a step up to 1e-9 periods off
  // `end` (it does not integrate slivers), while the FMU's time is the master's.
  const IntegrationStatus status = simulation_->advanceTo(end - start_time_);
  if (!status.ok) {
    phase_ = kStepFailed;
    terminated_ = true;
    last_successful_time_ = communication_time_ = start_time_ + simulation_->time();
    const bool work_cap = status.message.rfind("CV_TOO_MUCH_WORK", 0) == 0;
    log(fmi2Discard, LogCategory::kWarning,
        "fmi2DoStep: the integration failed at t = " + formatNumber(time()) + " (" +
            status.message +
            (work_cap ? "; solver.max_steps = " + std::to_string(values_.settings.max_steps) : "") +
            "); the step is discarded and the FMU cannot continue: the results up to t = " +
            formatNumber(time()) + " stand");
    return fmi2Discard;
  }
  last_successful_time_ = communication_time_ = end;
  return fmi2OK;
}

fmi2Status Instance::getStatus(int kind, fmi2Status* value) {
  if (!allowed("fmi2GetStatus", kStepComplete | kStepFailed | kTerminated)) return fmi2Error;
  if (value == nullptr) return refuse("fmi2GetStatus: value is NULL");
  if (kind != fmi2DoStepStatus) return notProvided("fmi2GetStatus", kind, "fmi2DoStepStatus");
  *value = phase_ == kStepFailed ? fmi2Discard : fmi2OK;
  return fmi2OK;
}

fmi2Status Instance::getRealStatus(int kind, fmi2Real* value) {
  if (!allowed("fmi2GetRealStatus", kStepComplete | kStepFailed | kTerminated)) return fmi2Error;
  if (value == nullptr) return refuse("fmi2GetRealStatus: value is NULL");
  if (kind != fmi2LastSuccessfulTime)
    return notProvided("fmi2GetRealStatus", kind, "fmi2LastSuccessfulTime");
  *value = last_successful_time_;
  return fmi2OK;
}

fmi2Status Instance::getBooleanStatus(int kind, fmi2Boolean* value) {
  if (!allowed("fmi2GetBooleanStatus", kStepComplete | kStepFailed | kTerminated)) return fmi2Error;
  if (value == nullptr) return refuse("fmi2GetBooleanStatus: value is NULL");
  if (kind != fmi2Terminated) return notProvided("fmi2GetBooleanStatus", kind, "fmi2Terminated");
  *value = terminated_ ? fmi2True : fmi2False;
  return fmi2OK;
}

fmi2Status Instance::notProvided(const char* function, int kind, const char* provided) {
  // FMI 2.0, 4.2.3: a status the slave cannot give is answered with fmi2Discard.
  log(fmi2Discard, LogCategory::kWarning,
      std::string(function) + ": status kind " + std::to_string(kind) + " is not provided" +
          (provided[0] ? std::string(" (only ") + provided + ")" : std::string()));
  return fmi2Discard;
}

fmi2Status Instance::getIntegerStatus(int kind, fmi2Integer* value) {
  if (!allowed("fmi2GetIntegerStatus", kStepComplete | kStepFailed | kTerminated)) return fmi2Error;
  if (value == nullptr) return refuse("fmi2GetIntegerStatus: value is NULL");
  return notProvided("fmi2GetIntegerStatus", kind, "");
}

fmi2Status Instance::getStringStatus(int kind, fmi2String* value) {
  if (!allowed("fmi2GetStringStatus", kStepComplete | kStepFailed | kTerminated)) return fmi2Error;
  if (value == nullptr) return refuse("fmi2GetStringStatus: value is NULL");
  return notProvided("fmi2GetStringStatus", kind, "");  // fmi2PendingStatus: never pending
}

fmi2Status Instance::unsupported(const char* function, const char* why) {
  return refuse(std::string(function) + " is not supported: " + why);
}

}  // namespace vh::fmu
