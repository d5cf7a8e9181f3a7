#include "session3.hpp"

#include <cmath>
#include <cstring>
#include <exception>
#include <memory>

#include "values.hpp"

namespace vh::fuzz {

namespace {

std::string quoted(const char* s) {
  if (s == nullptr) return "NULL";
  const std::string text = s;
  return "\"" + (text.size() <= 80 ? text : text.substr(0, 60) + "...") + "\"";
}

// FMI 3.0's bools as FMI 2.0's ints, and back (the session's Booleans are ints).
std::unique_ptr<bool[]> toBools(const int values[], size_t n) {
  std::unique_ptr<bool[]> bools(new bool[std::max<size_t>(n, 1)]);
  for (size_t k = 0; values != nullptr && k < n; ++k) bools[k] = values[k] != 0;
  return bools;
}

}  // namespace

Session3::Session3(const Context& context, Report& report, std::uint64_t seed)
    : Session(context, report, seed) {
  fmi3_ = true;
  for (const DeclaredVariable& v : ctx_.md.variables) {
    if (v.type == Type::kReal && v.causality == Causality::kOutput) output_values_ += v.length;
    if (v.causality == Causality::kIndependent) time_vr_ = v.vr, has_time_ = true;
  }
}

Session3::~Session3() {
  if (!finished_ && !fatal_ && std::uncaught_exceptions() == 0) finish();
}

Fn Session3::as(Fn fmi2) const {
  switch (fmi2) {
    case Fn::kSetDebugLogging:
      return Fn::k3SetDebugLogging;
    case Fn::kFreeInstance:
      return Fn::k3FreeInstance;
    case Fn::kExitInitializationMode:
      return Fn::k3ExitInitializationMode;
    case Fn::kTerminate:
      return Fn::k3Terminate;
    case Fn::kReset:
      return Fn::k3Reset;
    case Fn::kGetReal:
      return Fn::k3GetFloat64;
    case Fn::kGetInteger:
      return Fn::k3GetInt32;
    case Fn::kGetBoolean:
      return Fn::k3GetBoolean;
    case Fn::kGetString:
      return Fn::k3GetString;
    case Fn::kSetReal:
      return Fn::k3SetFloat64;
    case Fn::kSetInteger:
      return Fn::k3SetInt32;
    case Fn::kSetBoolean:
      return Fn::k3SetBoolean;
    case Fn::kSetString:
      return Fn::k3SetString;
    case Fn::kGetFMUstate:
      return Fn::k3GetFMUState;
    case Fn::kSetFMUstate:
      return Fn::k3SetFMUState;
    case Fn::kFreeFMUstate:
      return Fn::k3FreeFMUState;
    case Fn::kSerializedFMUstateSize:
      return Fn::k3SerializedFMUStateSize;
    case Fn::kSerializeFMUstate:
      return Fn::k3SerializeFMUState;
    case Fn::kDeSerializeFMUstate:
      return Fn::k3DeserializeFMUState;
    default:
      return fmi2;
  }
}

// FMI 3.0's statuses have FMI 2.0's numbers (fmi3OK..fmi3Fatal = fmi2OK..fmi2Fatal).
#define VH_FUZZ_AS2(expression) static_cast<fmi2Status>(expression)

fmi2Status Session3::callSetDebugLogging(Instance& i, bool on, size_t n,
                                         const fmi2String categories[]) {
  return VH_FUZZ_AS2(ctx_.fmi3.SetDebugLogging(i.c, on, n, categories));
}
fmi2Status Session3::callExitInitializationMode(Instance& i) {
  return VH_FUZZ_AS2(ctx_.fmi3.ExitInitializationMode(i.c));
}
fmi2Status Session3::callTerminate(Instance& i) {
  return VH_FUZZ_AS2(ctx_.fmi3.Terminate(i.c));
}
fmi2Status Session3::callReset(Instance& i) {
  return VH_FUZZ_AS2(ctx_.fmi3.Reset(i.c));
}
fmi2Status Session3::callGetState(Instance& i, fmi2FMUstate* state) {
  return VH_FUZZ_AS2(ctx_.fmi3.GetFMUState(i.c, state));
}
fmi2Status Session3::callSetState(Instance& i, fmi2FMUstate state) {
  return VH_FUZZ_AS2(ctx_.fmi3.SetFMUState(i.c, state));
}
fmi2Status Session3::callFreeState(Instance& i, fmi2FMUstate* state) {
  return VH_FUZZ_AS2(ctx_.fmi3.FreeFMUState(i.c, state));
}
fmi2Status Session3::callStateSize(Instance& i, fmi2FMUstate state, size_t* size) {
  return VH_FUZZ_AS2(ctx_.fmi3.SerializedFMUStateSize(i.c, state, size));
}
fmi2Status Session3::callSerialize(Instance& i, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  return VH_FUZZ_AS2(
      ctx_.fmi3.SerializeFMUState(i.c, state, reinterpret_cast<fmi3Byte*>(bytes), size));
}
fmi2Status Session3::callDeserialize(Instance& i, const fmi2Byte bytes[], size_t size,
                                     fmi2FMUstate* state) {
  return VH_FUZZ_AS2(
      ctx_.fmi3.DeserializeFMUState(i.c, reinterpret_cast<const fmi3Byte*>(bytes), size, state));
}
void Session3::callFreeInstance(void* c) {
  ctx_.fmi3.FreeInstance(c);
}
fmi2Status Session3::callGetReal(Instance& i, const fmi2ValueReference vr[], size_t n,
                                 double values[], size_t n_values) {
  return VH_FUZZ_AS2(ctx_.fmi3.GetFloat64(i.c, vr, n, values, n_values));
}
fmi2Status Session3::callGetInteger(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    int values[], size_t n_values) {
  return VH_FUZZ_AS2(ctx_.fmi3.GetInt32(i.c, vr, n, values, n_values));
}
fmi2Status Session3::callGetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    int values[], size_t n_values) {
  // A bool buffer of exactly nValues (the sanitizers see a write past it), holding what the
  // caller's buffer held (a bool read before the FMU wrote it must be a bool). Copied back only
  // when the FMU wrote it: a refused call leaves the caller's values as they were.
  std::unique_ptr<bool[]> bools = toBools(values, n_values);
  const fmi3Status s =
      ctx_.fmi3.GetBoolean(i.c, vr, n, values != nullptr ? bools.get() : nullptr, n_values);
  if (s == fmi3OK || s == fmi3Warning)
    for (size_t k = 0; values != nullptr && k < n_values; ++k) values[k] = bools[k] ? 1 : 0;
  return VH_FUZZ_AS2(s);
}
fmi2Status Session3::callGetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   fmi2String values[], size_t n_values) {
  return VH_FUZZ_AS2(ctx_.fmi3.GetString(i.c, vr, n, values, n_values));
}
fmi2Status Session3::callSetReal(Instance& i, const fmi2ValueReference vr[], size_t n,
                                 const double values[], size_t n_values) {
  return VH_FUZZ_AS2(ctx_.fmi3.SetFloat64(i.c, vr, n, values, n_values));
}
fmi2Status Session3::callSetInteger(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    const int values[], size_t n_values) {
  return VH_FUZZ_AS2(ctx_.fmi3.SetInt32(i.c, vr, n, values, n_values));
}
fmi2Status Session3::callSetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n,
                                    const int values[], size_t n_values) {
  const std::unique_ptr<bool[]> bools = toBools(values, n_values);
  return VH_FUZZ_AS2(
      ctx_.fmi3.SetBoolean(i.c, vr, n, values != nullptr ? bools.get() : nullptr, n_values));
}
fmi2Status Session3::callSetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   const fmi2String values[], size_t n_values) {
  return VH_FUZZ_AS2(ctx_.fmi3.SetString(i.c, vr, n, values, n_values));
}

bool Session3::readTime(Instance& i, double& t, const std::string& why) {
  if (!has_time_) return false;
  const long before = i.sink->messages;
  calling(Fn::k3GetFloat64);
  const fmi2Status s = VH_FUZZ_AS2(ctx_.fmi3.GetFloat64(i.c, &time_vr_, 1, &t, 1));
  const std::string call = "fmi3GetFloat64(time) [" + why + "]";
  if (!i.m.known) {
    trace(&i, Fn::k3GetFloat64, call, s);
    return s == fmi2OK && std::isfinite(t);
  }
  return check(&i, Fn::k3GetFloat64, call, s, bit(fmi2OK), "time is readable", before);
}

Fingerprint Session3::fingerprint(Instance& i) {
  Fingerprint fp;
  const Phase p = i.m.phase;
  if (!i.m.known ||
      !(p == Phase::kStepComplete || p == Phase::kStepFailed || p == Phase::kTerminated))
    return fp;
  fp.outputs.assign(output_values_, 0.0);
  const long before = i.sink->messages;
  calling(Fn::k3GetFloat64);
  const fmi2Status s = VH_FUZZ_AS2(ctx_.fmi3.GetFloat64(
      i.c, real_outputs_.data(), real_outputs_.size(), fp.outputs.data(), output_values_));
  if (!check(&i, Fn::k3GetFloat64, "fmi3GetFloat64(every Float64 output) [state fingerprint]", s,
             bit(fmi2OK), "outputs are readable", before))
    return fp;
  if (!readTime(i, fp.last_successful_time, "fingerprint")) return fp;
  fp.valid = true;
  return fp;
}

bool Session3::timeAfterDamagedState(Instance& i, double& t) {
  return readTime(i, t, "time after a damaged state");
}

// --- instances -------------------------------------------------------------------------------

namespace {

struct Instantiate3Args {
  std::string name = "A";
  bool name_null = false;
  std::string token;
  bool token_null = false;
  std::string path;  // resourcePath
  bool path_null = false;
  bool visible = false, logging_on = false, event_mode = false, early_return = false;
  std::size_t n_intermediate = 0;
  bool logger_null = false;
  bool intermediate_callback = false;

  std::string text() const {
    return std::string("fmi3InstantiateCoSimulation(") +
           (name_null ? "NULL" : quoted(name.c_str())) + ", " +
           (token_null ? "NULL" : quoted(token.c_str())) + ", " +
           (path_null ? "NULL" : quoted(path.c_str())) + ", visible=" + std::to_string(visible) +
           ", loggingOn=" + std::to_string(logging_on) +
           ", eventModeUsed=" + std::to_string(event_mode) +
           ", earlyReturnAllowed=" + std::to_string(early_return) +
           ", nRequiredIntermediateVariables=" + std::to_string(n_intermediate) +
           (logger_null ? ", logMessage NULL" : "") +
           (intermediate_callback ? ", intermediateUpdate" : "") + ")";
  }
};

void intermediateUpdate(fmi3InstanceEnvironment, fmi3Float64, fmi3Boolean, fmi3Boolean, fmi3Boolean,
                        fmi3Boolean, fmi3Boolean*, fmi3Float64*) {}

}  // namespace

void Session3::opInstantiateValid(const std::string& label) {
  Instantiate3Args a;
  a.name = label;
  a.token = ctx_.md.guid;
  const double r = prng_.unit();
  // FMI 3.0 gives a native path to the resources, with a trailing separator (also accepted
  // without one).
  a.path = ctx_.resources_directory + (r < 0.8 ? "/" : r < 0.9 ? "" : "//");
  a.logger_null = prng_.chance(0.04);
  a.visible = prng_.chance(0.2);
  a.logging_on = prng_.chance(0.2);
  a.early_return = prng_.chance(0.2);  // allowed; the FMU never returns early
  a.intermediate_callback = prng_.chance(0.1);
  if (prng_.chance(0.1)) {
    static const std::vector<std::string> odd_names = {"%s%n%x%%", "instance with spaces",
                                                       "\xc3\xbc-umlaut", std::string(5000, 'n')};
    a.name = label + prng_.pick(odd_names);
  }
  std::unique_ptr<Instance> instance = newInstance(label, !a.logger_null);
  calling(Fn::k3InstantiateCoSimulation);
  instance->c = ctx_.fmi3.InstantiateCoSimulation(
      a.name.c_str(), a.token.c_str(), a.path.c_str(), a.visible, a.logging_on, false,
      a.early_return, nullptr, 0, instance->sink.get(), a.logger_null ? nullptr : sinkLogger3,
      a.intermediate_callback ? intermediateUpdate : nullptr);
  keepInstance(std::move(instance), Fn::k3InstantiateCoSimulation, a.text());
}

void Session3::opInstantiateOdd() {
  Instantiate3Args a;
  a.token = ctx_.md.guid;
  a.path = ctx_.resources_directory + "/";
  Oddity outcome = Oddity::kNull;
  const std::string& dir = ctx_.resources_directory;
  const fmi3ValueReference required[2] = {0, 1};
  switch (prng_.below(19)) {
    case 0:
      a.token_null = true;
      break;
    case 1:
      a.token = "";
      break;
    case 2: {  // one character of the token changed
      const std::size_t at = 1 + prng_.below(a.token.size() - 2);
      a.token[at] = a.token[at] == '0' ? '1' : '0';
      break;
    }
    case 3:
      a.token = a.token.substr(0, a.token.size() - 1);
      break;
    case 4:
      a.event_mode = true;  // hasEventMode=false: refused
      break;
    case 5:
      a.n_intermediate = prng_.chance(0.5) ? 1 : 2;  // providesIntermediateUpdate=false
      break;
    case 6:
      a.path_null = true;
      break;
    case 7:
      a.path = "";
      break;
    case 8:
      a.path = "resources/";  // relative
      outcome = Oddity::kEither;
      break;
    case 9:
      a.name_null = true;
      outcome = Oddity::kEither;
      break;
    case 10:
      a.name = "";
      outcome = Oddity::kEither;
      break;
    case 11:
      a.path = "file://" + dir + "/";  // FMI 2.0's URI where FMI 3.0 wants a path
      outcome = Oddity::kEither;
      break;
    case 12:
      a.path = "/nonexistent/resources/";
      outcome = Oddity::kEither;
      break;
    case 13:
      a.path = dir + "/" + std::string(100000, 'x') + "/";
      outcome = Oddity::kEither;
      break;
    case 14:
      a.logger_null = true;
      a.token = "{wrong}";
      break;
    case 15:
      a.path = dir + "/../resources/./";
      outcome = Oddity::kEither;
      break;
    case 16:
      a.early_return = true;
      a.intermediate_callback = true;
      outcome = Oddity::kInstance;
      break;
    default:
      a.name = prng_.chance(0.5) ? "%n%s%p" : std::string(70000, 'q');
      outcome = Oddity::kInstance;
      break;
  }
  LogSink sink = oddSink();
  calling(Fn::k3InstantiateCoSimulation);
  fmi3Instance c = ctx_.fmi3.InstantiateCoSimulation(
      a.name_null ? nullptr : a.name.c_str(), a.token_null ? nullptr : a.token.c_str(),
      a.path_null ? nullptr : a.path.c_str(), a.visible, a.logging_on, a.event_mode, a.early_return,
      a.n_intermediate > 0 ? required : nullptr, a.n_intermediate, &sink,
      a.logger_null ? nullptr : sinkLogger3,
      a.intermediate_callback ? intermediateUpdate : nullptr);
  trace(nullptr, Fn::k3InstantiateCoSimulation, a.text(), c ? fmi2OK : fmi2Error);
  checkOdd(Fn::k3InstantiateCoSimulation, c != nullptr, outcome, sink, !a.logger_null, a.text());
  if (c != nullptr) {
    calling(Fn::k3FreeInstance);
    ctx_.fmi3.FreeInstance(c);
    trace(nullptr, Fn::k3FreeInstance, "fmi3FreeInstance(the odd instance)", fmi2OK);
  }
  // The other interfaces' instantiation: never an instance from this co-simulation FMU.
  if (prng_.chance(0.3)) {
    const bool scheduled = prng_.chance(0.5);
    const Fn other =
        scheduled ? Fn::k3InstantiateScheduledExecution : Fn::k3InstantiateModelExchange;
    calling(other);
    fmi3Instance o =
        scheduled ? ctx_.fmi3.InstantiateScheduledExecution("odd", ctx_.md.guid.c_str(),
                                                            a.path.c_str(), false, false, &sink,
                                                            sinkLogger3, nullptr, nullptr, nullptr)
                  : ctx_.fmi3.InstantiateModelExchange("odd", ctx_.md.guid.c_str(), a.path.c_str(),
                                                       false, false, &sink, sinkLogger3);
    trace(nullptr, other, std::string(fnName(other)) + "(valid arguments)", o ? fmi2OK : fmi2Error);
    if (o != nullptr) {
      mismatch(nullptr, other, "an instance of an interface the FMU does not provide", "");
      ctx_.fmi3.FreeInstance(o);
    }
  }
}

void Session3::opNullInstance() {
  const Fmi3Functions& f = ctx_.fmi3;
  fmi3ValueReference vr = 0;
  double real = 0.0;
  fmi3Boolean b = false;
  fmi3FMUState state = nullptr;
  size_t size = 0;
  fmi3Byte byte = 0;
  fmi3Status s = fmi3Error;
  Fn fn = Fn::k3FreeInstance;
  switch (prng_.below(12)) {
    case 0:
      calling(fn);
      f.FreeInstance(nullptr);
      trace(nullptr, fn, "fmi3FreeInstance(NULL)", fmi2OK);
      return;
    case 1:
      fn = Fn::k3DoStep, calling(fn), s = f.DoStep(nullptr, 0.0, 0.01, true, &b, &b, &b, &real);
      break;
    case 2:
      fn = Fn::k3GetFloat64, calling(fn), s = f.GetFloat64(nullptr, &vr, 1, &real, 1);
      break;
    case 3:
      fn = Fn::k3SetFloat64, calling(fn), s = f.SetFloat64(nullptr, &vr, 1, &real, 1);
      break;
    case 4:
      fn = Fn::k3EnterInitializationMode, calling(fn),
      s = f.EnterInitializationMode(nullptr, false, 0, 0, false, 0);
      break;
    case 5:
      fn = Fn::k3Reset, calling(fn), s = f.Reset(nullptr);
      break;
    case 6:
      fn = Fn::k3GetFMUState, calling(fn), s = f.GetFMUState(nullptr, &state);
      break;
    case 7:
      fn = Fn::k3DeserializeFMUState, calling(fn),
      s = f.DeserializeFMUState(nullptr, &byte, 1, &state);
      break;
    case 8:
      fn = Fn::k3SerializedFMUStateSize, calling(fn),
      s = f.SerializedFMUStateSize(nullptr, nullptr, &size);
      break;
    case 9:
      fn = Fn::k3SetDebugLogging, calling(fn), s = f.SetDebugLogging(nullptr, true, 0, nullptr);
      break;
    case 10:
      fn = Fn::k3GetBinary, calling(fn), s = f.GetBinary(nullptr, &vr, 1, &size, nullptr, 1);
      break;
    default:
      fn = Fn::k3Terminate, calling(fn), s = f.Terminate(nullptr);
      break;
  }
  const std::string call = std::string(fnName(fn)) + "(NULL, ...)";
  check(nullptr, fn, call, VH_FUZZ_AS2(s), bit(fmi2Error), "no instance", 0);
  if (state != nullptr) mismatch(nullptr, fn, "a state from a NULL instance", call);
}

void Session3::opVersion() {
  calling(Fn::k3GetVersion);
  const char* version = ctx_.fmi3.GetVersion();
  trace(nullptr, Fn::k3GetVersion, std::string("fmi3GetVersion() = ") + quoted(version), fmi2OK);
  if (version == nullptr || std::strcmp(version, "3.0") != 0)
    mismatch(nullptr, Fn::k3GetVersion, "not \"3.0\"", quoted(version));
}

}  // namespace vh::fuzz
