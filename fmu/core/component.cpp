#include "fmu/core/component.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>

#include "serialization/snapshot_archive.hpp"

namespace vh::fmu {
namespace {

const char* kCategoryNames[4] = {"logStatusError", "logStatusWarning", "logEvents", "logAll"};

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

std::string guidOf(const std::string& text) {
  std::uint64_t h1 = 14695981039346656037ull, h2 = 1099511628211ull * 31;
  for (unsigned char c : text) {
    h1 = (h1 ^ c) * 1099511628211ull;
    h2 = (h2 ^ c) * 1099511628211ull + 0x9e3779b97f4a7c15ull;
  }
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "{%08x-%04x-%04x-%04x-%012llx}",
                static_cast<unsigned>(h1 >> 32), static_cast<unsigned>((h1 >> 16) & 0xffff),
                static_cast<unsigned>(h1 & 0xffff), static_cast<unsigned>(h2 >> 48),
                static_cast<unsigned long long>(h2 & 0xffffffffffffull));
  return buffer;
}

Component::Component(std::string name, Logger logger, bool logging_on, const Dialect& dialect)
    : name_(std::move(name)), logger_(std::move(logger)), dialect_(dialect) {
  if (logging_on) category_on_[2] = category_on_[3] = true;
}

void Component::log(Status status, LogCategory category, const std::string& message) const {
  if (!logger_ || !category_on_[static_cast<int>(category)]) return;
  logger_(status, kCategoryNames[static_cast<int>(category)], message.c_str());
}

Status Component::refuse(const std::string& message) const {
  log(Status::kError, LogCategory::kError, message);
  return Status::kError;
}

void Component::logCalled(const char* function) const {
  if (category_on_[static_cast<int>(LogCategory::kAll)])
    log(Status::kOK, LogCategory::kAll, std::string(function) + " called");
}

bool Component::allowed(const char* function, unsigned phases) const {
  if (phase_ & phases) {
    logCalled(function);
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

Status Component::unsupported(const char* function, const char* why) {
  return refuse(std::string(function) + " is not supported: " + why);
}

Status Component::enterInitializationMode() {
  if (!allowed(name(Call::kEnterInitializationMode), kInstantiated)) return Status::kError;
  phase_ = kInitialization;
  return Status::kOK;
}

Status Component::enterInitializationMode(bool tolerance_defined, double tolerance,
                                          double start_time, bool stop_time_defined,
                                          double stop_time) {
  // setupExperiment checked the state (Instantiated) as name(Call::kSetupExperiment), which is
  // this call's name in FMI 3.0: checking it again would log the call twice.
  const Status setup =
      setupExperiment(tolerance_defined, tolerance, start_time, stop_time_defined, stop_time);
  if (setup != Status::kOK && setup != Status::kWarning) return setup;
  phase_ = kInitialization;
  return setup;  // a clamped tolerance stays a warning
}

Status Component::terminate() {
  if (!allowed(name(Call::kTerminate), kStepComplete | kStepFailed)) return Status::kError;
  phase_ = kTerminated;
  return Status::kOK;
}

Status Component::setDebugLogging(bool logging_on, size_t count, const char* const categories[]) {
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

Status Component::checkExperiment(bool tolerance_defined, double tolerance, double start_time,
                                  bool stop_time_defined, double stop_time) const {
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
  return Status::kOK;
}

void Component::startExperiment(double start_time, bool stop_time_defined, double stop_time) {
  start_time_ = start_time;
  stop_time_defined_ = stop_time_defined;
  stop_time_ = stop_time;
  last_successful_time_ = communication_time_ = start_time;
}

Status Component::checkStep(double communication_point, double step_size, double* end) const {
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
  *end = communication_point + step_size;
  // The communication point may differ from the FMU's time by rounding; the step must still
  // end after it, and be resolvable at this time (1e-5 s is below a double's spacing at 1e11 s):
  // the FMU advances by end - now, which must be the step asked for within half of it.
  if (!(*end > now) || std::fabs((*end - now) - step_size) > 0.5 * step_size)
    return refuse(
        std::string(name(Call::kDoStep)) +
        ": the step from currentCommunicationPoint = " + formatNumber(communication_point) +
        " by communicationStepSize = " + formatNumber(step_size) +
        " ends at t = " + formatNumber(*end) +
        (*end > now ? ", " + formatNumber(*end - now) + " s after" : ", not after") +
        " the FMU's time " + formatNumber(now) +
        (*end - communication_point != step_size ? " (the step is below the resolution of t)"
                                                 : ""));
  if (stop_time_defined_ && *end > stop_time_ + 1e-9 * std::max(1.0, std::fabs(stop_time_)))
    return refuse(std::string(name(Call::kDoStep)) + ": the step ends at t = " +
                  formatNumber(*end) + ", after stopTime = " + formatNumber(stop_time_));
  return Status::kOK;
}

void Component::checkRestoredTimes(long long phase) const {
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
}

void Component::refuseStateToken(const std::string& interface) const {
  throw SnapshotError("the state is of another FMU interface (" + interface + ", this is " +
                      stateToken() + ")");
}

Status Component::getState(void** state) {
  if (!allowed(name(Call::kGetFMUstate), kAnyLive)) return Status::kError;
  if (state == nullptr) return refuse(std::string(name(Call::kGetFMUstate)) + ": FMUstate is NULL");
  StateBlob* blob = static_cast<StateBlob*>(*state);
  if (blob == nullptr) blob = new StateBlob;  // else overwrite the one the master passes back
  blob->bytes = saveState();
  *state = blob;
  log(Status::kOK, LogCategory::kEvents, "FMU state saved at t = " + formatNumber(time()));
  return Status::kOK;
}

Status Component::setState(void* state) {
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

Status Component::freeState(void** state) {
  if (!allowed(name(Call::kFreeFMUstate), kAnyLive)) return Status::kError;
  if (state == nullptr)
    return refuse(std::string(name(Call::kFreeFMUstate)) + ": FMUstate is NULL");
  delete static_cast<StateBlob*>(*state);
  *state = nullptr;
  return Status::kOK;
}

Status Component::serializedStateSize(void* state, size_t* size) {
  if (!allowed(name(Call::kSerializedFMUstateSize), kAnyLive)) return Status::kError;
  if (state == nullptr || size == nullptr)
    return refuse(std::string(name(Call::kSerializedFMUstateSize)) + ": NULL argument");
  *size = static_cast<StateBlob*>(state)->bytes.size() + kChecksumBytes;
  return Status::kOK;
}

Status Component::serializeState(void* state, std::uint8_t bytes[], size_t size) {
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

Status Component::deserializeState(const std::uint8_t bytes[], size_t size, void** state) {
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
    readStateToken(header);
  } catch (const std::exception& e) {
    return refuse((std::string(name(Call::kDeSerializeFMUstate)) + ": ") + e.what());
  }
  StateBlob* blob = static_cast<StateBlob*>(*state);
  if (blob == nullptr) blob = new StateBlob;
  blob->bytes = std::move(copy);
  *state = blob;
  return Status::kOK;
}

}  // namespace vh::fmu
