// One fuzzed sequence: the instances, the FMU states and serialized bytes it holds, and one
// operation per FMI function. Each operation draws its arguments from the PRNG and the oracle's
// model, makes the call, checks the returned status (and what it returned, and that an error
// came with a logged message) against the oracle, and moves the model by the returned status.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "fmi_functions.hpp"
#include "log_sink.hpp"
#include "model_description.hpp"
#include "oracle.hpp"
#include "prng.hpp"
#include "urdf_files.hpp"

namespace vh::fuzz {

// Calls made, by function and returned status.
using CallCounts = std::array<std::array<long, 6>, static_cast<std::size_t>(Fn::kCount)>;

// What every sequence of a run shares (read or made once, before the children fork).
struct Context {
  FmiFunctions fmi;
  ModelDescription md;
  std::string resources_directory;  // the FMU's resources (absolute)
  UrdfFiles urdf_files;
  bool verbose = false;
};

// Findings, written to the parent's pipe as they happen (so that a crash keeps them): lines
// "M key<TAB>detail" (status mismatch), "S kind<TAB>detail" (suspicious), "P function<TAB>call"
// (before each call), "K function status count" and "C calls" (at the end).
class Report {
 public:
  explicit Report(int fd) : fd_(fd) {}
  void mismatch(const std::string& key, const std::string& detail);
  void suspicious(const std::string& kind, const std::string& detail);
  void finish(long calls, const CallCounts& counts);
  // "P fn" before each call: the parent names the call a child hangs or crashes in.
  void calling(const char* function, const std::string& call = "");
  long mismatches() const { return mismatches_; }

 private:
  void write(const std::string& line);
  int fd_;
  long mismatches_ = 0, suspicious_ = 0;
};

struct StateRecord {
  fmi2FMUstate state = nullptr;
  bool known = true;  // got from this instance, or deserialized from intact bytes
  InstanceModel snapshot;
  Fingerprint fingerprint;
  bool error_log_on = true, warning_log_on = true;  // when it was saved
};

struct BytesRecord {
  std::vector<fmi2Byte> bytes;
  bool known = true;  // serialized from a known state
  bool error_log_on = true, warning_log_on = true;
  InstanceModel snapshot;
  Fingerprint fingerprint;
};

struct Instance {
  std::string label;  // "A", "B": the trace's name of it
  fmi2Component c = nullptr;
  std::unique_ptr<LogSink> sink;
  std::unique_ptr<fmi2CallbackFunctions> callbacks;
  bool has_logger = true;
  InstanceModel m;
  // Logging categories as the master switched them (errors and warnings on by default);
  // unknown after a restored state, which may or may not bring its own.
  bool error_log_on = true, warning_log_on = true, logging_known = true;
  std::vector<StateRecord> states;
  // Set after a refusal that may have moved the FMU anyway (an fmi2Error where the oracle
  // expected fmi2OK from a call that changes the state): the next mismatch is reported as
  // following it, and then the oracle stops checking this instance until it knows its state.
  std::string suspect;
};

class Session {
 public:
  Session(const Context& context, Report& report, std::uint64_t seed);
  ~Session();  // finish(), if not done yet
  // Frees every state and instance through the FMU (checked, part of the sequence).
  void finish();
  // An fmi2Fatal was returned: no further call may be made.
  bool fatal() const { return fatal_; }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  long calls() const { return calls_; }
  const CallCounts& counts() const { return counts_; }
  double budget() const { return budget_; }
  Prng& prng() { return prng_; }
  std::vector<std::unique_ptr<Instance>>& instances() { return instances_; }
  const std::vector<BytesRecord>& bytes() const { return bytes_; }
  // The instance an operation acts on (A mostly, B if there is one).
  Instance& target();

  // Lifecycle and instances (session.cpp).
  void opInstantiateValid(const std::string& label);
  void opInstantiateOdd();  // arguments that are refused, or odd ones that may be accepted
  void opFreeInstance(Instance& instance);
  // A second instance if there is one only, else this one freed.
  void opSecondInstanceOrFree(Instance& instance);
  void opNullComponent();  // a function with c = NULL
  void opPlatformAndVersion();
  // ops_lifecycle.cpp
  void opSetDebugLogging(Instance& i);
  void opSetupExperiment(Instance& i);
  void opEnterInitializationMode(Instance& i);
  void opExitInitializationMode(Instance& i);
  void opDoStep(Instance& i);
  void opTerminate(Instance& i);
  void opReset(Instance& i);
  void opStatus(Instance& i);  // one of fmi2Get{,Real,Integer,Boolean,String}Status
  void opUnsupported(Instance& i);
  // ops_values.cpp
  void opGetReal(Instance& i);
  void opGetInteger(Instance& i);
  void opGetBoolean(Instance& i);
  void opGetString(Instance& i);
  void opSetReal(Instance& i);
  void opSetInteger(Instance& i);
  void opSetBoolean(Instance& i);
  void opSetString(Instance& i);
  // ops_states.cpp
  void opGetFMUstate(Instance& i);
  void opSetFMUstate(Instance& i, bool latest = false);  // latest: the last state got
  void opFreeFMUstate(Instance& i);
  void opSerializedSize(Instance& i);
  void opSerialize(Instance& i);
  void opDeSerialize(Instance& i, bool latest = false);  // latest: the last bytes, to set
  // Get (if none), serialize, deserialize (intact or damaged, here or in the other instance)
  // and set: a state's whole way through bytes.
  void opStateRoundTrip(Instance& i);

 private:
  // Before each FMI call: tells the parent which one is under way.
  void calling(Fn fn, const std::string& call = "") { report_.calling(fnName(fn), call); }
  // The call's text in the trace and the report; counts the call.
  void trace(const Instance* i, Fn fn, const std::string& call, fmi2Status status);
  void note(const std::string& text);  // a trace line that is not a call
  // Checks a returned status; false if it was not one of `expected` (already reported).
  bool check(Instance* i, Fn fn, const std::string& call, fmi2Status got, unsigned expected,
             const std::string& rule, long messages_before);
  void mismatch(Instance* i, Fn fn, const std::string& key, const std::string& detail);
  // A refused build (fmi2ExitInitializationMode, an output in initialization mode, a restored
  // state): accepted if the body may not build, else reported as suspicious.
  void buildRefused(Instance& i, const std::string& call);
  // The known task levels put neither the CoM nor the waist on level 1: building the
  // simulation must be refused (a rule between variables, which no declared range says).
  bool levelsBreakTheRule(const InstanceModel& m) const;
  void suspicious(Instance& i, const std::string& kind, const std::string& detail);

  // fmi2Get<type> with drawn references, checked; true if it returned values to compare.
  template <class T, class Call>
  bool getValues(Instance& i, Fn fn, Type type, Call call, std::vector<fmi2ValueReference>& refs,
                 std::vector<T>& values);
  // A settable variable's value as read: it must be what was set (if the oracle knows it).
  void readBack(Instance& i, Fn fn, fmi2ValueReference vr, double got);
  // fmi2Set<type> with drawn references and values (draw says why a value is refused).
  template <class T, class Draw, class Call>
  void setValues(Instance& i, Fn fn, Type type, Draw draw, Call call);
  // Value references: of this type (any causality), settable ones, or wrong ones.
  std::vector<fmi2ValueReference> drawReferences(Type type, bool settable_only);
  const DeclaredVariable* variable(fmi2ValueReference vr) const;
  std::size_t indexOf(fmi2ValueReference vr) const;
  // Reads every Real output and the last successful time (saved with a state).
  Fingerprint fingerprint(Instance& i);
  void compareFingerprint(Instance& i, const Fingerprint& expected, const std::string& origin);
  void freeAllStates(Instance& i);
  std::string describeSettings(const InstanceModel& m) const;
  void noteSetting(InstanceModel& m, const DeclaredVariable& v, const std::string& value);
  // A fixed parameter changed: the FMU builds another simulation, whose standing pose the
  // targets the master did not set follow (so the oracle does not know them any more).
  void fixedSettingChanged(InstanceModel& m);

  const Context& ctx_;
  Report& report_;
  std::uint64_t seed_;
  Prng prng_;
  std::vector<std::unique_ptr<Instance>> instances_;
  std::vector<BytesRecord> bytes_;
  long calls_ = 0;
  CallCounts counts_{};
  bool fatal_ = false, finished_ = false;
  double budget_ = 1.0;  // simulated seconds left for this sequence
  int damaged_files_ = 0;
  std::vector<std::string> damaged_paths_;
  std::vector<fmi2ValueReference> real_outputs_;
};

}  // namespace vh::fuzz
