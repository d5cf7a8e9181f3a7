// The FMI core every unit of this project shares (the body, fmu/instance.*; the box,
// fmu/box/box_instance.*): the co-simulation state machine, logging, the checks of the
// experiment and of each step, and the FMU states as checksummed snapshot bytes. A unit derives
// from Component and provides its variables' values, initialization, stepping and the snapshot
// of its simulation. The FMI 2.0 and FMI 3.0 glue (fmu/fmi2/, fmu/fmi3/) call only this
// interface; each FMU binary links one unit, whose instantiateComponent() they call. No FMI type
// appears here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "fmu/core/model_description_text.hpp"

namespace vh::fmu {

// The states of the co-simulation state machine, as bits for masks. FMI 2.0's (section 4.2.4);
// FMI 3.0's co-simulation without event mode has the same ones (Step Mode is kStepComplete).
enum Phase : unsigned {
  kInstantiated = 1u << 0,
  kInitialization = 1u << 1,
  kStepComplete = 1u << 2,
  kStepFailed = 1u << 3,
  kTerminated = 1u << 4,
  kError = 1u << 5,
};
inline constexpr unsigned kAnyLive =
    kInstantiated | kInitialization | kStepComplete | kStepFailed | kTerminated | kError;
// Where the getters and the setters (of every type, also those without variables) are allowed.
inline constexpr unsigned kReadable =
    kInitialization | kStepComplete | kStepFailed | kTerminated | kError;
inline constexpr unsigned kSettable = kInstantiated | kInitialization | kStepComplete;

enum class LogCategory { kError, kWarning, kEvents, kAll };

// Version-neutral statuses: FMI 2.0 and 3.0 give OK..Fatal the same numbers, and each glue file
// maps them (static_asserts there).
enum class Status { kOK = 0, kWarning = 1, kDiscard = 2, kError = 3, kFatal = 4 };

// fmi2ValueReference and fmi3ValueReference are both 32-bit unsigned.
using ValueReference = std::uint32_t;

// The calls the core names in its messages; each glue file says what they are called in its
// version (fmi2GetReal, fmi3GetFloat64, ...).
enum class Call {
  kSetDebugLogging,
  kSetupExperiment,
  kEnterInitializationMode,
  kExitInitializationMode,
  kTerminate,
  kReset,
  kGetReal,
  kGetInteger,
  kGetBoolean,
  kGetString,
  kSetReal,
  kSetInteger,
  kSetBoolean,
  kSetString,
  kGetFMUstate,
  kSetFMUstate,
  kFreeFMUstate,
  kSerializedFMUstateSize,
  kSerializeFMUstate,
  kDeSerializeFMUstate,
  kDoStep,
  kCount
};

// What differs between the FMI versions for the core: the names of the calls, and whether an
// array variable is one value reference holding all its elements (FMI 3.0) or each element is
// a scalar of its own (FMI 2.0).
struct Dialect {
  const char* const* call_names;  // kCount names, indexed by Call
  const char* const* type_names;  // the names of the Real, Integer, Boolean, String types
  bool arrays;
};

// The master's logger: status, category, message (already formatted; no '%' directives).
using Logger = std::function<void(Status, const char* category, const char* message)>;

// A GUID-shaped 128-bit hash (two FNV-1a variants) of an interface's text: a unit's
// instantiation token, which changes when its interface does.
std::string guidOf(const std::string& text);

class Component {
 public:
  Component(std::string name, Logger logger, bool logging_on, const Dialect& dialect);
  virtual ~Component() = default;
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  // The unit's part: initialization, values, stepping.
  virtual Status setupExperiment(bool tolerance_defined, double tolerance, double start_time,
                                 bool stop_time_defined, double stop_time) = 0;
  virtual Status exitInitializationMode() = 0;
  virtual Status reset() = 0;
  // n_values counts the values (FMI 3.0's nValues: an array reference holds all its elements);
  // with scalars only (FMI 2.0) it is n. Boolean is int in FMI 2.0 and bool in FMI 3.0.
  virtual Status getReal(const ValueReference vr[], size_t n, double value[], size_t n_values) = 0;
  virtual Status getInteger(const ValueReference vr[], size_t n, int value[], size_t n_values) = 0;
  virtual Status getBoolean(const ValueReference vr[], size_t n, int value[], size_t n_values) = 0;
  virtual Status getBoolean(const ValueReference vr[], size_t n, bool value[], size_t n_values) = 0;
  virtual Status getString(const ValueReference vr[], size_t n, const char* value[],
                           size_t n_values) = 0;
  virtual Status setReal(const ValueReference vr[], size_t n, const double value[],
                         size_t n_values) = 0;
  virtual Status setInteger(const ValueReference vr[], size_t n, const int value[],
                            size_t n_values) = 0;
  virtual Status setBoolean(const ValueReference vr[], size_t n, const int value[],
                            size_t n_values) = 0;
  virtual Status setBoolean(const ValueReference vr[], size_t n, const bool value[],
                            size_t n_values) = 0;
  virtual Status setString(const ValueReference vr[], size_t n, const char* const value[],
                           size_t n_values) = 0;
  virtual Status doStep(double communication_point, double step_size) = 0;

  // The shared part: the state machine's plain transitions, logging, FMU states.
  Status enterInitializationMode();
  // FMI 3.0's fmi3EnterInitializationMode, which carries fmi2SetupExperiment's arguments: the
  // unit's setupExperiment checks the state (and logs the call, once), then the transition.
  Status enterInitializationMode(bool tolerance_defined, double tolerance, double start_time,
                                 bool stop_time_defined, double stop_time);
  Status terminate();
  Status setDebugLogging(bool logging_on, size_t count, const char* const categories[]);
  Status getState(void** state);
  Status setState(void* state);
  Status freeState(void** state);
  Status serializedStateSize(void* state, size_t* size);
  Status serializeState(void* state, std::uint8_t bytes[], size_t size);
  Status deserializeState(const std::uint8_t bytes[], size_t size, void** state);

  // What a step left, for the status queries (FMI 2.0) and fmi3DoStep's out arguments.
  unsigned phase() const { return phase_; }
  double lastSuccessfulTime() const { return last_successful_time_; }
  bool terminated() const { return terminated_; }  // the FMU cannot continue
  // Every function this FMU does not provide.
  Status unsupported(const char* function, const char* why);

  // Logs through the master's callback if the category is on (errors and warnings are on unless
  // switched off by SetDebugLogging). The message is formatted here, whole.
  void log(Status status, LogCategory category, const std::string& message) const;
  // Logs and returns Status::kError (the instance stays in its state: the call changed nothing).
  Status refuse(const std::string& message) const;
  // Checks the call is allowed in the current state; logs "<function> called" (logAll) if so,
  // "illegal call" if not. Each FMI call passes here once.
  bool allowed(const char* function, unsigned phases) const;
  // "<function> called" (logAll), for the calls that have no state to check (instantiation, free).
  void logCalled(const char* function) const;
  const char* name(Call call) const { return dialect_.call_names[static_cast<int>(call)]; }

 protected:
  // The unit's FMU state: its snapshot (SnapshotWriter bytes starting with the record
  // "fmu.interface" = stateToken()), and reading one back; restoreState throws SnapshotError &
  // co. and may leave the instance half-restored (setState restores the previous state then).
  virtual std::vector<std::uint8_t> saveState() = 0;
  virtual void restoreState(const std::uint8_t* bytes, size_t size) = 0;
  virtual std::string stateToken() const = 0;

  // fmi2SetupExperiment's checks of the times and the tolerance (in (0, 1)); kOK or refused.
  Status checkExperiment(bool tolerance_defined, double tolerance, double start_time,
                         bool stop_time_defined, double stop_time) const;
  // Stores the experiment's times (after checkExperiment).
  void startExperiment(double start_time, bool stop_time_defined, double stop_time);
  // fmi2DoStep's checks: the state, a finite step > 0 from the FMU's time, before stopTime;
  // kOK (with the step's end in *end) or refused.
  Status checkStep(double communication_point, double step_size, double* end) const;
  // The experiment's times and the phase in a snapshot (one list for writer and reader), and
  // the checks a restored snapshot's times must pass (throws SnapshotError).
  template <class Archive>
  void visitTimes(Archive& a, long long& phase) {
    a("fmu.phase", phase);
    a("fmu.start_time", start_time_);
    a("fmu.stop_time_defined", stop_time_defined_);
    a("fmu.stop_time", stop_time_);
    a("fmu.last_successful_time", last_successful_time_);
    a("fmu.time", communication_time_);
    a("fmu.terminated", terminated_);
  }
  void checkRestoredTimes(long long phase) const;
  // Reads a snapshot's first record, "fmu.interface", and throws SnapshotError unless it is
  // stateToken(): a state of another FMU (or another interface of this one) is refused whole.
  template <class Reader>
  void readStateToken(Reader& a) const {
    std::string interface;
    a("fmu.interface", interface);
    if (interface != stateToken()) refuseStateToken(interface);
  }
  double time() const { return communication_time_; }
  [[noreturn]] void refuseStateToken(const std::string& interface) const;

  std::string name_;
  Logger logger_;
  Dialect dialect_;
  bool category_on_[4] = {true, true, false, false};
  unsigned phase_ = kInstantiated;
  double start_time_ = 0.0;
  bool stop_time_defined_ = false;
  double stop_time_ = 0.0;
  double last_successful_time_ = 0.0;
  double communication_time_ = 0.0;  // the FMU's time: startTime, then each step's end
  bool terminated_ = false;          // the FMU cannot continue (fmi2Terminated, fmi3DoStep's
                                     // terminateSimulation), after a failed step
};

// What each FMU binary's unit defines (one per binary: fmu/body_component.cpp,
// fmu/box/box_component.cpp): its instantiation token (FMI 2.0's GUID) and a new instance.
// instantiateComponent throws what building the unit throws; the glue logs it.
std::string componentToken();
Component* instantiateComponent(const std::string& name, const std::string& resource_directory,
                                Logger logger, bool logging_on, const Dialect& dialect);

}  // namespace vh::fmu
