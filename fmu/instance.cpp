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

const char* kCategoryNames[4] = {"logStatusError", "logStatusWarning", "logEvents", "logAll"};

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
         a.control.qp_engine == b.control.qp_engine &&
         a.control.task_levels == b.control.task_levels && a.rtol == b.rtol && a.atol == b.atol &&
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

Instance::Instance(std::string name, std::string resource_directory, Logger logger, bool logging_on,
                   const Dialect& dialect)
    : name_(std::move(name)),
      resource_directory_(std::move(resource_directory)),
      logger_(std::move(logger)),
      dialect_(dialect),
      assigned_(variables().size(), false) {
  if (logging_on) category_on_[2] = category_on_[3] = true;
  CoSimulationSettings settings;
  settings.urdf_path = resource_directory_ + "/virtual_human.urdf";
  simulation_ = std::make_unique<CoSimulation>(settings);
  defaults_ = defaultValues(settings.urdf_path, *simulation_);
  values_ = defaults_;
  log(Status::kOK, LogCategory::kEvents, "instantiated: body from " + settings.urdf_path);
}

void Instance::log(Status status, LogCategory category, const std::string& message) const {
  if (!logger_ || !category_on_[static_cast<int>(category)]) return;
  logger_(status, kCategoryNames[static_cast<int>(category)], message.c_str());
}

Status Instance::refuse(const std::string& message) const {
  log(Status::kError, LogCategory::kError, message);
  return Status::kError;
}

bool Instance::allowed(const char* function, unsigned phases) const {
  if (phase_ & phases) {
    if (category_on_[static_cast<int>(LogCategory::kAll)])
      log(Status::kOK, LogCategory::kAll, std::string(function) + " called");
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

Status Instance::setDebugLogging(bool logging_on, size_t count, const char* const categories[]) {
  if (!allowed(name(Call::kSetDebugLogging), kAnyLive)) return Status::kError;
  if (count == 0) {
    for (bool& on : category_on_) on = logging_on;
    return Status::kOK;
  }
  if (categories == nullptr)
    return refuse(std::string(name(Call::kSetDebugLogging)) + ": categories is NULL");
  // All names are checked before any category is switched: a refused call changes nothing.
  bool wanted[4] = {false, false, false, false};
  for (size_t i = 0; i < count; ++i) {
    const std::string category = categories[i] ? categories[i] : "";
    const auto known = std::find(std::begin(kCategoryNames), std::end(kCategoryNames), category);
    if (known == std::end(kCategoryNames))
      return refuse(std::string(name(Call::kSetDebugLogging)) + ": unknown log category '" +
                    category + "' (known: logStatusError, logStatusWarning, logEvents, logAll)");
    wanted[known - std::begin(kCategoryNames)] = true;
  }
  for (int k = 0; k < 4; ++k)
    if (wanted[k]) category_on_[k] = logging_on;
  return Status::kOK;
}

Status Instance::setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                                 bool stop_time_defined, double stop_time) {
  if (!allowed(name(Call::kSetupExperiment), kInstantiated)) return Status::kError;
  if (!std::isfinite(start_time))
    return refuse(std::string(name(Call::kSetupExperiment)) +
                  ": startTime = " + formatNumber(start_time) + " is not finite");
  if (stop_time_defined && !(stop_time >= start_time))
    return refuse(std::string(name(Call::kSetupExperiment)) + ": stopTime = " +
                  formatNumber(stop_time) + " is before startTime = " + formatNumber(start_time));
  if (tolerance_defined && !(tolerance > 0.0 && tolerance < 1.0))
    return refuse(std::string(name(Call::kSetupExperiment)) +
                  ": tolerance = " + formatNumber(tolerance) + " is out of its range (0, 1)");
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
    log(Status::kOK, LogCategory::kEvents, "simulation built: body from " + wanted.urdf_path);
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

Status Instance::enterInitializationMode() {
  if (!allowed(name(Call::kEnterInitializationMode), kInstantiated)) return Status::kError;
  phase_ = kInitialization;
  return Status::kOK;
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

Status Instance::terminate() {
  if (!allowed(name(Call::kTerminate), kStepComplete | kStepFailed)) return Status::kError;
  phase_ = kTerminated;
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

Status Instance::getState(void** state) {
  if (!allowed(name(Call::kGetFMUstate), kAnyLive)) return Status::kError;
  if (state == nullptr) return refuse(std::string(name(Call::kGetFMUstate)) + ": FMUstate is NULL");
  StateBlob* blob = static_cast<StateBlob*>(*state);
  if (blob == nullptr) blob = new StateBlob;  // else overwrite the one the master passes back
  blob->bytes = saveState();
  *state = blob;
  log(Status::kOK, LogCategory::kEvents, "FMU state saved at t = " + formatNumber(time()));
  return Status::kOK;
}

Status Instance::setState(void* state) {
  if (!allowed(name(Call::kSetFMUstate), kAnyLive)) return Status::kError;
  if (state == nullptr) return refuse(std::string(name(Call::kSetFMUstate)) + ": FMUstate is NULL");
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
      return refuse((std::string(name(Call::kSetFMUstate)) + ": ") + e.what() +
                    "; restoring the previous state failed too: " + again.what());
    }
    return refuse((std::string(name(Call::kSetFMUstate)) + ": ") + e.what());
  }
  log(Status::kOK, LogCategory::kEvents, "FMU state restored at t = " + formatNumber(time()));
  return Status::kOK;
}

Status Instance::freeState(void** state) {
  if (!allowed(name(Call::kFreeFMUstate), kAnyLive)) return Status::kError;
  if (state == nullptr)
    return refuse(std::string(name(Call::kFreeFMUstate)) + ": FMUstate is NULL");
  delete static_cast<StateBlob*>(*state);
  *state = nullptr;
  return Status::kOK;
}

Status Instance::serializedStateSize(void* state, size_t* size) {
  if (!allowed(name(Call::kSerializedFMUstateSize), kAnyLive)) return Status::kError;
  if (state == nullptr || size == nullptr)
    return refuse(std::string(name(Call::kSerializedFMUstateSize)) + ": NULL argument");
  *size = static_cast<StateBlob*>(state)->bytes.size() + kChecksumBytes;
  return Status::kOK;
}

Status Instance::serializeState(void* state, std::uint8_t bytes[], size_t size) {
  if (!allowed(name(Call::kSerializeFMUstate), kAnyLive)) return Status::kError;
  if (state == nullptr || bytes == nullptr)
    return refuse(std::string(name(Call::kSerializeFMUstate)) + ": NULL argument");
  const StateBlob& blob = *static_cast<StateBlob*>(state);
  const std::size_t needed = blob.bytes.size() + kChecksumBytes;
  if (size < needed)
    return refuse(std::string(name(Call::kSerializeFMUstate)) + ": size = " + std::to_string(size) +
                  ", the state needs " + std::to_string(needed) + " bytes");
  for (size_t i = 0; i < blob.bytes.size(); ++i)
    bytes[i] = static_cast<std::uint8_t>(blob.bytes[i]);
  const std::uint64_t checksum = stateChecksum(blob.bytes.data(), blob.bytes.size());
  for (std::size_t k = 0; k < kChecksumBytes; ++k)
    bytes[blob.bytes.size() + k] = static_cast<std::uint8_t>((checksum >> (8 * k)) & 0xff);
  return Status::kOK;
}

Status Instance::deserializeState(const std::uint8_t bytes[], size_t size, void** state) {
  if (!allowed(name(Call::kDeSerializeFMUstate), kAnyLive)) return Status::kError;
  if (bytes == nullptr || state == nullptr)
    return refuse(std::string(name(Call::kDeSerializeFMUstate)) + ": NULL argument");
  if (size < kChecksumBytes)
    return refuse(std::string(name(Call::kDeSerializeFMUstate)) +
                  ": size = " + std::to_string(size) + ": too short to be a state of this FMU");
  std::vector<std::uint8_t> copy(size - kChecksumBytes);
  for (size_t i = 0; i < copy.size(); ++i) copy[i] = static_cast<std::uint8_t>(bytes[i]);
  std::uint64_t stored = 0;
  for (std::size_t k = 0; k < kChecksumBytes; ++k)
    stored |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(bytes[copy.size() + k]))
              << (8 * k);
  if (stored != stateChecksum(copy.data(), copy.size()))
    return refuse(std::string(name(Call::kDeSerializeFMUstate)) + ": the " + std::to_string(size) +
                  " bytes fail their checksum: the state is truncated or damaged");
  try {
    SnapshotReader header(copy.data(), copy.size());  // magic and version, checked now
    std::string interface;
    header("fmu.interface", interface);
    if (interface != interfaceGuid())
      throw SnapshotError("the state is of another FMU interface (" + interface + ")");
  } catch (const std::exception& e) {
    return refuse((std::string(name(Call::kDeSerializeFMUstate)) + ": ") + e.what());
  }
  StateBlob* blob = static_cast<StateBlob*>(*state);
  if (blob == nullptr) blob = new StateBlob;
  blob->bytes = std::move(copy);
  *state = blob;
  return Status::kOK;
}

Status Instance::doStep(double communication_point, double step_size) {
  if (!allowed(name(Call::kDoStep), kStepComplete)) return Status::kError;
  const double now = time();
  if (!std::isfinite(communication_point) || !std::isfinite(step_size) || !(step_size > 0.0))
    return refuse(std::string(name(Call::kDoStep)) +
                  ": currentCommunicationPoint = " + formatNumber(communication_point) +
                  ", communicationStepSize = " + formatNumber(step_size) +
                  ": the step size must be a finite number > 0");
  if (std::fabs(communication_point - now) > 1e-9 * std::max(1.0, std::fabs(now)))
    return refuse(std::string(name(Call::kDoStep)) +
                  ": currentCommunicationPoint = " + formatNumber(communication_point) +
                  ", but the FMU is at t = " + formatNumber(now));
  const double end = communication_point + step_size;
  // The communication point may differ from the FMU's time by rounding; the step must still
  // end after it, and be resolvable at this time (1e-5 s is below a double's spacing at 1e11 s):
  // the FMU advances by end - now, which must be the step asked for within half of it.
  if (!(end > now) || std::fabs((end - now) - step_size) > 0.5 * step_size)
    return refuse(
        std::string(name(Call::kDoStep)) +
        ": the step from currentCommunicationPoint = " + formatNumber(communication_point) +
        " by communicationStepSize = " + formatNumber(step_size) +
        " ends at t = " + formatNumber(end) +
        (end > now ? ", " + formatNumber(end - now) + " s after" : ", not after") +
        " the FMU's time " + formatNumber(now) +
        (end - communication_point != step_size ? " (the step is below the resolution of t)" : ""));
  if (stop_time_defined_ && end > stop_time_ + 1e-9 * std::max(1.0, std::fabs(stop_time_)))
    return refuse(std::string(name(Call::kDoStep)) + ": the step ends at t = " + formatNumber(end) +
                  ", after stopTime = " + formatNumber(stop_time_));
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

Status Instance::unsupported(const char* function, const char* why) {
  return refuse(std::string(function) + " is not supported: " + why);
}

}  // namespace vh::fmu
