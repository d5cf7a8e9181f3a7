// One fuzzed sequence: the instances, the FMU states and serialized bytes it holds, and one
// operation per FMI function. Each operation draws its arguments from the PRNG and the oracle's
// model, makes the call, checks the returned status (and what it returned, and that an error
// came with a logged message) against the oracle, and moves the model by the returned status.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "fmi3_functions.hpp"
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
  Fmi3Functions fmi3;
  bool fmi3_interface = false;  // fuzz the FMI 3.0 functions (fmi3), else FMI 2.0's (fmi)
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

// What a call of Get<type>/Set<type> with these references is, before the values: the
// expected statuses, the rule, and whether a build of the simulation may refuse it.
struct Admission {
  unsigned expected = 0;
  std::string rule;
  bool may_need_build = false;
};
Admission admit(const ModelDescription& md, const InstanceModel& m, Fn fn, Type type,
                const std::vector<fmi2ValueReference>& refs, bool null_arrays, bool setting);

// The values a getter's or setter's references hold: `right` in all, the first of each
// reference at first[k]; `given` is the nValues passed (FMI 3.0; FMI 2.0: right).
struct Counts {
  std::vector<std::size_t> first;
  std::size_t right = 0, given = 0;
};

// fmi2SetupExperiment's arguments (fmi3EnterInitializationMode's).
struct Experiment {
  bool tolerance_defined = false;
  double tolerance = 0.0;
  double start = 0.0;
  bool stop_defined = false;
  double stop = 0.0;
  std::string text() const;  // "1, 0.0001, 0, 0, 1"
};

// A step's arguments, drawn with what the oracle expects of them.
struct Step {
  double point = 0.0, step = 0.0;
  unsigned expected = 0;
  std::string why;
  bool counted = false;  // a step the FMU may take: its length counts against the budget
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
  void* c = nullptr;  // fmi2Component or fmi3Instance
  std::unique_ptr<LogSink> sink;
  std::unique_ptr<fmi2CallbackFunctions> callbacks;  // FMI 2.0's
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

// The FMI 2.0 session; Session3 (session3.hpp) derives the FMI 3.0 one from it, sharing every
// operation whose logic is the same (logging, exit from initialization, terminate, reset, the
// FMU states) through the call hooks below, and the checks.
class Session {
 public:
  Session(const Context& context, Report& report, std::uint64_t seed);
  virtual ~Session();  // finish(), if not done yet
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

 protected:
  // The calls of the interface. `as` names a call by its FMI 2.0 counterpart, for the operations
  // both interfaces share; the hooks make those calls (FMI 3.0's statuses have FMI 2.0's
  // numbers, so they come back as fmi2Status).
  virtual Fn as(Fn fmi2) const { return fmi2; }
  std::string named(Fn fmi2) const { return fnName(as(fmi2)); }
  virtual fmi2Status callSetDebugLogging(Instance& i, bool on, size_t n,
                                         const fmi2String categories[]);
  virtual fmi2Status callExitInitializationMode(Instance& i);
  virtual fmi2Status callTerminate(Instance& i);
  virtual fmi2Status callReset(Instance& i);
  virtual fmi2Status callGetState(Instance& i, fmi2FMUstate* state);
  virtual fmi2Status callSetState(Instance& i, fmi2FMUstate state);
  virtual fmi2Status callFreeState(Instance& i, fmi2FMUstate* state);
  virtual fmi2Status callStateSize(Instance& i, fmi2FMUstate state, size_t* size);
  virtual fmi2Status callSerialize(Instance& i, fmi2FMUstate state, fmi2Byte bytes[], size_t size);
  virtual fmi2Status callDeserialize(Instance& i, const fmi2Byte bytes[], size_t size,
                                     fmi2FMUstate* state);
  virtual void callFreeInstance(void* c);
  virtual void instantiateValid(const std::string& label) { opInstantiateValid(label); }
  // The getters and setters; n_values is FMI 3.0's nValues (FMI 2.0: n). Booleans are FMI 2.0's
  // ints here (FMI 3.0's bools are converted).
  virtual fmi2Status callGetReal(Instance& i, const fmi2ValueReference vr[], size_t n,
                                 double values[], size_t n_values);
  virtual fmi2Status callGetInteger(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    int values[], size_t n_values);
  virtual fmi2Status callGetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    int values[], size_t n_values);
  virtual fmi2Status callGetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   fmi2String values[], size_t n_values);
  virtual fmi2Status callSetReal(Instance& i, const fmi2ValueReference vr[], size_t n,
                                 const double values[], size_t n_values);
  virtual fmi2Status callSetInteger(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    const int values[], size_t n_values);
  virtual fmi2Status callSetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    const int values[], size_t n_values);
  virtual fmi2Status callSetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   const fmi2String values[], size_t n_values);
  // Reads every Real output and the last successful time (saved with a state).
  virtual Fingerprint fingerprint(Instance& i);
  // The instance's time after a damaged state was accepted (to carry on from), if it can say.
  virtual bool timeAfterDamagedState(Instance& i, double& t);

  // The experiment's and the steps' arguments, for both interfaces: drawn, what the oracle
  // expects of them in the instance's state (fn: the call that carries them), and the model
  // moved by the status returned.
  Experiment drawExperiment();
  unsigned expectedOf(const Experiment& e, Fn fn, Phase phase, std::string& why) const;
  void startExperiment(Instance& i, const Experiment& e);
  Step drawStep(Instance& i, Fn fn);
  void stepped(Instance& i, const Step& d, fmi2Status s, const std::string& call);

  // Instantiation, for both interfaces: a new instance with its log sink; the instantiation's
  // checks, and the instance kept if there is one; an odd instantiation's checks (can_log: the
  // FMU had a logger to say why it refused).
  enum class Oddity { kNull, kEither, kInstance };  // what odd arguments must give
  std::unique_ptr<Instance> newInstance(const std::string& label, bool has_logger);
  void keepInstance(std::unique_ptr<Instance> instance, Fn fn, const std::string& call);
  void checkOdd(Fn fn, bool instance, Oddity outcome, const LogSink& sink, bool can_log,
                const std::string& call);
  LogSink oddSink() const;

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

  // How many values the references hold (FMI 3.0's nValues: an array's elements each) and
  // the first value of each; FMI 3.0 is given a wrong count sometimes (then `a` is refused).
  Counts drawCounts(const std::vector<fmi2ValueReference>& refs, Admission& a);
  std::string valuesCall(Fn fn, const std::vector<fmi2ValueReference>& refs, bool null_refs,
                         const std::string& values, bool null_values, const Counts& counts) const;
  // Get<type> with drawn references, checked; true if it returned values to compare. A getter
  // must not write past the values it was given.
  template <class T, class Call>
  bool getValues(Instance& i, Fn fn, Type type, Call call, std::vector<fmi2ValueReference>& refs,
                 std::vector<T>& values, Counts& counts);
  // A settable variable's value as read: it must be what was set (if the oracle knows it).
  void readBack(Instance& i, Fn fn, fmi2ValueReference vr, double got);
  // Set<type> with drawn references and values (draw says why a value is refused).
  template <class T, class Draw, class Call>
  void setValues(Instance& i, Fn fn, Type type, Draw draw, Call call);
  // Value references: of this type (any causality), settable ones, or wrong ones.
  std::vector<fmi2ValueReference> drawReferences(Type type, bool settable_only);
  const DeclaredVariable* variable(fmi2ValueReference vr) const;
  std::size_t indexOf(fmi2ValueReference vr) const;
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
  bool fmi3_ = false;  // the statuses' names in the report
};

}  // namespace vh::fuzz
