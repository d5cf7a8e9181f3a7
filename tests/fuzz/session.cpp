#include "session.hpp"

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>

#include "values.hpp"

namespace vh::fuzz {

namespace {

// At most this many lines of one kind per sequence: the first ones say it.
constexpr long kMostPerSequence = 12;

std::string shorten(const std::string& s) {
  if (s.size() <= 80) return s;
  return s.substr(0, 60) + "...(" + std::to_string(s.size()) + " chars)";
}

std::string quoted(const char* s) {
  return s ? "\"" + shorten(s) + "\"" : "NULL";
}

// The master's memory functions, given sometimes (canNotUseMemoryManagementFunctions: the FMU
// need not call them, and may).
void* masterCalloc(size_t n, size_t size) {
  return std::calloc(n, size);
}
void masterFree(void* p) {
  std::free(p);
}

}  // namespace

void Report::write(const std::string& line) {
  std::string text = line;
  for (char& ch : text)
    if (ch == '\n') ch = ' ';
  text += '\n';
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n <= 0) return;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

void Report::mismatch(const std::string& key, const std::string& detail) {
  if (++mismatches_ <= kMostPerSequence) write("M " + key + "\t" + detail);
}

void Report::suspicious(const std::string& kind, const std::string& detail) {
  if (++suspicious_ <= kMostPerSequence) write("S " + kind + "\t" + detail);
}

void Report::finish(long calls, const CallCounts& counts) {
  for (int f = 0; f < static_cast<int>(Fn::kCount); ++f)
    for (int s = 0; s < 6; ++s)
      if (counts[f][s] > 0)
        write("K " + std::to_string(f) + " " + std::to_string(s) + " " +
              std::to_string(counts[f][s]));
  write("C " + std::to_string(calls));
}

void Report::calling(const char* function, const std::string& call) {
  write(std::string("P ") + function + (call.empty() ? "" : "\t" + call));
}

Session::Session(const Context& context, Report& report, std::uint64_t seed)
    : ctx_(context), report_(report), seed_(seed), prng_(seed) {
  for (const DeclaredVariable& v : ctx_.md.variables)
    if (v.type == Type::kReal && v.causality == Causality::kOutput) real_outputs_.push_back(v.vr);
}

Session::~Session() {
  // Not while an exception unwinds: the runner reports it, naming the call it came from.
  if (!finished_ && !fatal_ && std::uncaught_exceptions() == 0) finish();
}

void Session::finish() {
  finished_ = true;
  note("teardown");
  for (auto& instance : instances_) {
    freeAllStates(*instance);
    calling(as(Fn::kFreeInstance));
    callFreeInstance(instance->c);
    trace(instance.get(), as(Fn::kFreeInstance), named(Fn::kFreeInstance) + "()", fmi2OK);
  }
  for (const std::string& path : damaged_paths_) std::remove(path.c_str());
}

fmi2Status Session::callSetDebugLogging(Instance& i, bool on, size_t n,
                                        const fmi2String categories[]) {
  return ctx_.fmi.SetDebugLogging(i.c, on ? fmi2True : fmi2False, n, categories);
}
fmi2Status Session::callExitInitializationMode(Instance& i) {
  return ctx_.fmi.ExitInitializationMode(i.c);
}
fmi2Status Session::callTerminate(Instance& i) {
  return ctx_.fmi.Terminate(i.c);
}
fmi2Status Session::callReset(Instance& i) {
  return ctx_.fmi.Reset(i.c);
}
fmi2Status Session::callGetState(Instance& i, fmi2FMUstate* state) {
  return ctx_.fmi.GetFMUstate(i.c, state);
}
fmi2Status Session::callSetState(Instance& i, fmi2FMUstate state) {
  return ctx_.fmi.SetFMUstate(i.c, state);
}
fmi2Status Session::callFreeState(Instance& i, fmi2FMUstate* state) {
  return ctx_.fmi.FreeFMUstate(i.c, state);
}
fmi2Status Session::callStateSize(Instance& i, fmi2FMUstate state, size_t* size) {
  return ctx_.fmi.SerializedFMUstateSize(i.c, state, size);
}
fmi2Status Session::callSerialize(Instance& i, fmi2FMUstate state, fmi2Byte bytes[], size_t size) {
  return ctx_.fmi.SerializeFMUstate(i.c, state, bytes, size);
}
fmi2Status Session::callDeserialize(Instance& i, const fmi2Byte bytes[], size_t size,
                                    fmi2FMUstate* state) {
  return ctx_.fmi.DeSerializeFMUstate(i.c, bytes, size, state);
}
void Session::callFreeInstance(void* c) {
  ctx_.fmi.FreeInstance(c);
}
fmi2Status Session::callGetReal(Instance& i, const fmi2ValueReference vr[], size_t n,
                                double values[], size_t) {
  return ctx_.fmi.GetReal(i.c, vr, n, values);
}
fmi2Status Session::callGetInteger(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   int values[], size_t) {
  return ctx_.fmi.GetInteger(i.c, vr, n, values);
}
fmi2Status Session::callGetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   int values[], size_t) {
  return ctx_.fmi.GetBoolean(i.c, vr, n, values);
}
fmi2Status Session::callGetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                                  fmi2String values[], size_t) {
  return ctx_.fmi.GetString(i.c, vr, n, values);
}
fmi2Status Session::callSetReal(Instance& i, const fmi2ValueReference vr[], size_t n,
                                const double values[], size_t) {
  return ctx_.fmi.SetReal(i.c, vr, n, values);
}
fmi2Status Session::callSetInteger(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   const int values[], size_t) {
  return ctx_.fmi.SetInteger(i.c, vr, n, values);
}
fmi2Status Session::callSetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n,
                                   const int values[], size_t) {
  return ctx_.fmi.SetBoolean(i.c, vr, n, values);
}
fmi2Status Session::callSetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                                  const fmi2String values[], size_t) {
  return ctx_.fmi.SetString(i.c, vr, n, values);
}

bool Session::timeAfterDamagedState(Instance& i, double& t) {
  calling(Fn::kGetRealStatus);
  const fmi2Status s = ctx_.fmi.GetRealStatus(i.c, fmi2LastSuccessfulTime, &t);
  trace(&i, Fn::kGetRealStatus,
        "fmi2GetRealStatus(fmi2LastSuccessfulTime) [time after a damaged state]", s);
  return s == fmi2OK && std::isfinite(t);
}

Instance& Session::target() {
  if (instances_.size() > 1 && prng_.chance(0.3)) return *instances_[1];
  return *instances_[0];
}

void Session::trace(const Instance* i, Fn fn, const std::string& call, fmi2Status status) {
  ++calls_;
  const int s = static_cast<int>(status);
  if (s >= 0 && s < 6) ++counts_[static_cast<int>(fn)][s];
  if (ctx_.verbose) {
    std::printf("  #%ld [%s] %s -> %s\n", calls_, i ? i->label.c_str() : "-", call.c_str(),
                statusName(status, fmi3_));
    std::fflush(stdout);
  }
  if (i == nullptr) return;
  // Each call logs "<function> called" (logAll) once at most: a second line is a shared path
  // that checks the state again.
  long lines = 0;
  for (const std::string& function : i->sink->called) lines += function == fnName(fn);
  i->sink->called.clear();
  if (lines > 1)
    mismatch(const_cast<Instance*>(i), fn, "logged its call more than once",
             call + ": \"" + fnName(fn) + " called\" " + std::to_string(lines) + " times");
}

void Session::note(const std::string& text) {
  if (!ctx_.verbose) return;
  std::printf("  -- %s\n", text.c_str());
  std::fflush(stdout);
}

void Session::mismatch(Instance* i, Fn fn, const std::string& key, const std::string& detail) {
  const std::string where = i ? " [" + i->label + " in " + phaseName(i->m.phase) + ", call " +
                                    std::to_string(calls_) + "]"
                              : " [call " + std::to_string(calls_) + "]";
  report_.mismatch(std::string(fnName(fn)) + ": " + key, detail + where);
  note("MISMATCH " + std::string(fnName(fn)) + ": " + key + ": " + detail);
}

namespace {

// The calls after which a refusal may leave the FMU elsewhere than the oracle believes.
bool changesState(Fn fn) {
  switch (fn) {
    case Fn::kSetupExperiment:
    case Fn::kEnterInitializationMode:
    case Fn::kExitInitializationMode:
    case Fn::kDoStep:
    case Fn::kTerminate:
    case Fn::kReset:
    case Fn::kSetFMUstate:
    case Fn::k3EnterInitializationMode:
    case Fn::k3ExitInitializationMode:
    case Fn::k3DoStep:
    case Fn::k3Terminate:
    case Fn::k3Reset:
    case Fn::k3SetFMUState:
      return true;
    default:
      return false;
  }
}

}  // namespace

bool Session::check(Instance* i, Fn fn, const std::string& call, fmi2Status got, unsigned expected,
                    const std::string& rule, long messages_before) {
  trace(i, fn, call, got);
  if (got == fmi2Fatal) fatal_ = true;
  bool ok = true;
  if (i != nullptr) {
    for (const std::string& what : i->sink->malformed)
      mismatch(i, fn, "malformed log message", what + " (after " + call + ")");
    i->sink->malformed.clear();
  }
  const bool checked = i == nullptr || i->m.known;
  if (checked && !(bit(got) & expected)) {
    std::string key = std::string(statusName(got, fmi3_)) + " instead of " +
                      statusSetText(expected, fmi3_) + " (" + rule + ")";
    // A mismatch about the state: a call refused that the oracle's state allows, or one
    // accepted that it does not.
    const bool about_state =
        (got == fmi2Error && (expected & bit(fmi2OK))) || (rule == "state" && got != fmi2Error);
    if (i != nullptr && !i->suspect.empty() && about_state) {
      key += " after " + i->suspect;
      i->m.known = false;  // its state is not the oracle's: checked again after a reset
      i->suspect.clear();
    } else if (i != nullptr && got == fmi2Error && changesState(fn)) {
      i->suspect = std::string("a refused ") + fnName(fn);
    }
    mismatch(i, fn, key, call);
    ok = false;
  } else if (!checked && (got == fmi2Fatal || got == fmi2Pending)) {
    mismatch(i, fn, std::string(statusName(got, fmi3_)) + " (never expected)", call);
    ok = false;
  } else if (i != nullptr && got == fmi2OK && changesState(fn)) {
    i->suspect.clear();  // the FMU moved as the oracle expected: they agree on its state
  }
  if (i != nullptr && i->has_logger && i->logging_known && i->sink->messages == messages_before) {
    const bool silent = (got == fmi2Error && i->error_log_on) ||
                        ((got == fmi2Discard || got == fmi2Warning) && i->warning_log_on);
    if (silent) {
      mismatch(i, fn, std::string(statusName(got, fmi3_)) + " without a logged message", call);
      i->logging_known = false;  // one report: the logging switches are not what they seem
    }
  }
  return ok;
}

void Session::suspicious(Instance& i, const std::string& kind, const std::string& detail) {
  report_.suspicious(kind, detail + " [" + i.label + ", call " + std::to_string(calls_) +
                               "; settings: " + describeSettings(i.m) + "]");
  note("SUSPICIOUS " + kind + ": " + detail);
}

bool Session::levelsBreakTheRule(const InstanceModel& m) const {
  // docs/energy_bound.md: level 1 holds the CoM or the waist (the domain every bound below
  // rests on); the FMU refuses to build a simulation otherwise.
  const auto level = [&](const char* name, double& value) {
    const DeclaredVariable* v = ctx_.md.find(std::string(name));
    if (v == nullptr) return false;
    const std::size_t idx = static_cast<std::size_t>(v - ctx_.md.variables.data());
    if (!m.value_known[idx]) return false;
    value = m.value[idx];
    return true;
  };
  double com = 1.0, waist = 0.0;
  return level("level.com", com) && level("level.waist", waist) && com != 1.0 && waist != 1.0;
}

void Session::buildRefused(Instance& i, const std::string& call) {
  if (i.m.body_uncertain || !i.m.known || levelsBreakTheRule(i.m)) return;
  suspicious(i, "init-error", call + " refused within the declared ranges");
}

std::string Session::describeSettings(const InstanceModel& m) const {
  std::string text;
  for (const std::string& s : m.settings) text += (text.empty() ? "" : ", ") + s;
  return text.empty() ? "defaults" : text;
}

void Session::noteSetting(InstanceModel& m, const DeclaredVariable& v, const std::string& value) {
  const std::string prefix = v.name + "=";
  for (std::string& s : m.settings)
    if (s.compare(0, prefix.size(), prefix) == 0) {
      s = prefix + value;
      return;
    }
  m.settings.push_back(prefix + value);
}

void Session::fixedSettingChanged(InstanceModel& m) {
  m.pending_build = true;
  for (std::size_t idx = 0; idx < ctx_.md.variables.size(); ++idx)
    if (ctx_.md.variables[idx].causality == Causality::kInput && !m.assigned[idx])
      m.value_known[idx] = 0;
}

const DeclaredVariable* Session::variable(fmi2ValueReference vr) const {
  return ctx_.md.find(static_cast<std::uint32_t>(vr));
}

std::size_t Session::indexOf(fmi2ValueReference vr) const {
  return static_cast<std::size_t>(variable(vr) - ctx_.md.variables.data());
}

std::vector<fmi2ValueReference> Session::drawReferences(Type type, bool settable_only) {
  std::vector<fmi2ValueReference> of_type, others;
  for (const DeclaredVariable& v : ctx_.md.variables) {
    if (v.type == type && (!settable_only || v.settable()))
      of_type.push_back(v.vr);
    else if (v.type != type)
      others.push_back(v.vr);
  }
  std::vector<fmi2ValueReference> refs;
  const long n = prng_.chance(0.7) ? 1 : prng_.between(0, 6);
  for (long k = 0; k < n; ++k) {
    const double r = prng_.unit();
    if (r < 0.88 && !of_type.empty()) {
      refs.push_back(prng_.pick(of_type));
    } else if (r < 0.94 && !others.empty()) {
      refs.push_back(prng_.pick(others));
    } else {
      static const std::vector<fmi2ValueReference> unknown = {
          static_cast<fmi2ValueReference>(1000000), 0xffffffffu, 0x80000000u, 0x7fffffffu};
      std::vector<fmi2ValueReference> pool = unknown;
      pool.push_back(static_cast<fmi2ValueReference>(ctx_.md.variables.size()));
      refs.push_back(prng_.pick(pool));
    }
  }
  return refs;
}

Fingerprint Session::fingerprint(Instance& i) {
  Fingerprint fp;
  const Phase p = i.m.phase;
  if (!i.m.known ||
      !(p == Phase::kStepComplete || p == Phase::kStepFailed || p == Phase::kTerminated))
    return fp;
  fp.outputs.assign(real_outputs_.size(), 0.0);
  long before = i.sink->messages;
  calling(Fn::kGetReal);
  fmi2Status s =
      ctx_.fmi.GetReal(i.c, real_outputs_.data(), real_outputs_.size(), fp.outputs.data());
  if (!check(&i, Fn::kGetReal, "fmi2GetReal(every Real output) [state fingerprint]", s, bit(fmi2OK),
             "outputs are readable", before))
    return fp;
  before = i.sink->messages;
  calling(Fn::kGetRealStatus);
  s = ctx_.fmi.GetRealStatus(i.c, fmi2LastSuccessfulTime, &fp.last_successful_time);
  if (!check(&i, Fn::kGetRealStatus, "fmi2GetRealStatus(fmi2LastSuccessfulTime) [fingerprint]", s,
             bit(fmi2OK), "provided status", before))
    return fp;
  fp.valid = true;
  return fp;
}

void Session::compareFingerprint(Instance& i, const Fingerprint& expected,
                                 const std::string& origin) {
  if (!expected.valid) return;
  const Fingerprint now = fingerprint(i);
  if (!now.valid) return;
  if (std::memcmp(&now.last_successful_time, &expected.last_successful_time, sizeof(double)) != 0)
    mismatch(&i, Fn::kSetFMUstate, "restored state has another fmi2LastSuccessfulTime",
             origin + ": " + formatReal(now.last_successful_time) + " instead of " +
                 formatReal(expected.last_successful_time));
  for (std::size_t k = 0; k < now.outputs.size(); ++k) {
    if (std::memcmp(&now.outputs[k], &expected.outputs[k], sizeof(double)) != 0) {
      mismatch(&i, Fn::kSetFMUstate, "restored state has other outputs",
               origin + ": '" + variable(real_outputs_[k])->name + "' = " +
                   formatReal(now.outputs[k]) + " instead of " + formatReal(expected.outputs[k]));
      return;
    }
  }
}

void Session::freeAllStates(Instance& i) {
  while (!i.states.empty()) {
    fmi2FMUstate state = i.states.back().state;
    const long before = i.sink->messages;
    calling(as(Fn::kFreeFMUstate));
    const fmi2Status s = callFreeState(i, &state);
    check(&i, as(Fn::kFreeFMUstate), named(Fn::kFreeFMUstate) + "(&state)", s, bit(fmi2OK),
          "a state of this instance", before);
    i.states.pop_back();
  }
}

// --- instances -------------------------------------------------------------------------------

namespace {

struct InstantiateArgs {
  std::string name = "A";
  bool name_null = false;
  fmi2Type type = fmi2CoSimulation;
  std::string guid;
  bool guid_null = false;
  std::string uri;
  bool uri_null = false;
  bool callbacks_null = false;
  bool logger_null = false;
  bool memory_functions = false;
  fmi2Boolean visible = fmi2False, logging_on = fmi2False;

  std::string text() const {
    return std::string("fmi2Instantiate(") + (name_null ? "NULL" : quoted(name.c_str())) + ", " +
           (type == fmi2CoSimulation ? "fmi2CoSimulation" : "fmi2ModelExchange") + ", " +
           (guid_null ? "NULL" : quoted(guid.c_str())) + ", " +
           (uri_null ? "NULL" : quoted(uri.c_str())) + ", " +
           (callbacks_null ? "NULL"
                           : std::string(logger_null ? "{logger NULL" : "{logger") +
                                 (memory_functions ? ", calloc/free}" : "}")) +
           ", visible=" + std::to_string(visible) + ", loggingOn=" + std::to_string(logging_on) +
           ")";
  }
};

std::string percentEncodeOne(const std::string& path, Prng& prng) {
  std::vector<std::size_t> letters;
  for (std::size_t k = 0; k < path.size(); ++k)
    if (std::isalpha(static_cast<unsigned char>(path[k]))) letters.push_back(k);
  if (letters.empty()) return path;
  const std::size_t at = prng.pick(letters);
  char code[4];
  std::snprintf(code, sizeof code, prng.chance(0.5) ? "%%%02X" : "%%%02x",
                static_cast<unsigned char>(path[at]));
  return path.substr(0, at) + code + path.substr(at + 1);
}

}  // namespace

void Session::opInstantiateValid(const std::string& label) {
  InstantiateArgs a;
  a.name = label;
  a.guid = ctx_.md.guid;
  const std::string& dir = ctx_.resources_directory;
  const double r = prng_.unit();
  if (r < 0.6)
    a.uri = "file://" + dir;
  else if (r < 0.75)
    a.uri = "file:" + dir;
  else if (r < 0.85)
    a.uri = "file://" + dir + "/";
  else
    a.uri = "file://" + percentEncodeOne(dir, prng_);
  a.logger_null = prng_.chance(0.04);
  a.memory_functions = prng_.chance(0.3);
  a.visible = prng_.chance(0.2) ? fmi2True : fmi2False;
  a.logging_on = prng_.chance(0.2) ? fmi2True : fmi2False;
  if (prng_.chance(0.1)) {
    static const std::vector<std::string> odd_names = {"%s%n%x%%", "instance with spaces",
                                                       "\xc3\xbc-umlaut", std::string(5000, 'n')};
    a.name = label + prng_.pick(odd_names);
  }

  std::unique_ptr<Instance> instance = newInstance(label, !a.logger_null);
  instance->callbacks.reset(new fmi2CallbackFunctions{
      a.logger_null ? nullptr : sinkLogger, a.memory_functions ? masterCalloc : nullptr,
      a.memory_functions ? masterFree : nullptr, nullptr, instance->sink.get()});
  calling(Fn::kInstantiate);
  instance->c = ctx_.fmi.Instantiate(a.name.c_str(), a.type, a.guid.c_str(), a.uri.c_str(),
                                     instance->callbacks.get(), a.visible, a.logging_on);
  keepInstance(std::move(instance), Fn::kInstantiate, a.text());
}

std::unique_ptr<Instance> Session::newInstance(const std::string& label, bool has_logger) {
  auto instance = std::make_unique<Instance>();
  instance->label = label;
  instance->sink = std::make_unique<LogSink>();
  instance->sink->categories = &ctx_.md.log_categories;
  instance->sink->label = instance->label.c_str();
  instance->sink->echo = ctx_.verbose;
  instance->has_logger = has_logger;
  return instance;
}

void Session::keepInstance(std::unique_ptr<Instance> instance, Fn fn, const std::string& call) {
  trace(instance.get(), fn, call, instance->c ? fmi2OK : fmi2Error);
  for (const std::string& what : instance->sink->malformed)
    mismatch(instance.get(), fn, "malformed log message", what);
  instance->sink->malformed.clear();
  if (instance->c == nullptr) {
    mismatch(nullptr, fn, "NULL for valid arguments", call);
    return;
  }
  instance->m = InstanceModel::initial(ctx_.md);
  instances_.push_back(std::move(instance));
}

void Session::checkOdd(Fn fn, bool instance, Oddity outcome, const LogSink& sink, bool can_log,
                       const std::string& call) {
  for (const std::string& what : sink.malformed)
    mismatch(nullptr, fn, "malformed log message", what + " (" + call + ")");
  if (!instance && outcome == Oddity::kInstance)
    mismatch(nullptr, fn, "NULL for valid arguments", call);
  if (instance && outcome == Oddity::kNull)
    mismatch(nullptr, fn, "an instance for arguments it must refuse", call);
  if (!instance && can_log && sink.messages == 0)
    mismatch(nullptr, fn, "NULL without a logged message", call);
}

LogSink Session::oddSink() const {
  LogSink sink;
  sink.categories = &ctx_.md.log_categories;
  sink.label = "odd";
  sink.echo = ctx_.verbose;
  return sink;
}

void Session::opInstantiateOdd() {
  InstantiateArgs a;
  a.guid = ctx_.md.guid;
  a.uri = "file://" + ctx_.resources_directory;
  Oddity outcome = Oddity::kNull;
  const std::string& dir = ctx_.resources_directory;
  switch (prng_.below(22)) {
    case 0:
      a.type = fmi2ModelExchange;
      break;
    case 1:
      a.guid_null = true;
      break;
    case 2:
      a.guid = "";
      break;
    case 3:
      a.guid = "{wrong}";
      break;
    case 4: {  // one character of the GUID changed
      const std::size_t at = 1 + prng_.below(a.guid.size() - 2);
      a.guid[at] = a.guid[at] == '0' ? '1' : '0';
      break;
    }
    case 5:
      a.guid = a.guid.substr(0, a.guid.size() - 1);
      break;
    case 6:
      a.uri = "http://localhost" + dir;
      break;
    case 7:
      a.uri_null = true;
      break;
    case 8:
      a.uri = "";
      break;
    case 9:
      a.name_null = true;
      outcome = Oddity::kEither;
      break;
    case 10:
      a.name = "";
      outcome = Oddity::kEither;
      break;
    case 11: {
      static const std::vector<std::string> escapes = {"%zz", "%g1", "%",   "%0", "%00",
                                                       "%2",  "%%",  "%-1", "%+f"};
      const std::string e = prng_.pick(escapes);
      a.uri = prng_.chance(0.5) ? "file://" + dir + e : "file://" + e + dir;
      outcome = Oddity::kEither;
      break;
    }
    case 12:
      a.uri = "file://" + dir + "/" + std::string(100000, 'x');
      outcome = Oddity::kEither;
      break;
    case 13:
      a.uri = prng_.chance(0.5) ? "file:resources" : "file:./fmu/VirtualHuman/resources";
      outcome = Oddity::kEither;
      break;
    case 14:
      a.uri = "file://localhost" + dir;
      outcome = Oddity::kEither;
      break;
    case 15:
      a.uri = dir;  // a path, not a URI
      outcome = Oddity::kEither;
      break;
    case 16:
      a.uri = "file:///nonexistent/resources";
      outcome = Oddity::kEither;
      break;
    case 17:
      a.callbacks_null = true;
      outcome = Oddity::kEither;
      break;
    case 18:
      a.logger_null = true;
      outcome = Oddity::kEither;
      break;
    case 19:
      a.uri = "file://" + dir + "/../resources/%2e%2e/resources";
      outcome = Oddity::kEither;
      break;
    case 20:
      a.uri = "FILE://" + dir;
      outcome = Oddity::kEither;
      break;
    default:
      a.name = prng_.chance(0.5) ? "%n%s%p" : std::string(70000, 'q');
      outcome = Oddity::kInstance;
      break;
  }
  LogSink sink = oddSink();
  const fmi2CallbackFunctions callbacks{a.logger_null ? nullptr : sinkLogger, nullptr, nullptr,
                                        nullptr, &sink};
  calling(Fn::kInstantiate);
  fmi2Component c = ctx_.fmi.Instantiate(
      a.name_null ? nullptr : a.name.c_str(), a.type, a.guid_null ? nullptr : a.guid.c_str(),
      a.uri_null ? nullptr : a.uri.c_str(), a.callbacks_null ? nullptr : &callbacks, a.visible,
      a.logging_on);
  trace(nullptr, Fn::kInstantiate, a.text(), c ? fmi2OK : fmi2Error);
  checkOdd(Fn::kInstantiate, c != nullptr, outcome, sink, !a.callbacks_null && !a.logger_null,
           a.text());
  if (c != nullptr) {
    calling(Fn::kFreeInstance);
    ctx_.fmi.FreeInstance(c);
    trace(nullptr, Fn::kFreeInstance, "fmi2FreeInstance(the odd instance)", fmi2OK);
  }
}

void Session::opFreeInstance(Instance& instance) {
  freeAllStates(instance);
  calling(as(Fn::kFreeInstance));
  callFreeInstance(instance.c);
  trace(&instance, as(Fn::kFreeInstance), named(Fn::kFreeInstance) + "()", fmi2OK);
  for (auto it = instances_.begin(); it != instances_.end(); ++it) {
    if (it->get() == &instance) {
      instances_.erase(it);
      break;
    }
  }
}

void Session::opSecondInstanceOrFree(Instance& instance) {
  if (instances_.size() < 2 && prng_.chance(0.5))
    instantiateValid(instances_[0]->label == "A" ? "B" : "A");
  else
    opFreeInstance(instance);
}

void Session::opNullComponent() {
  const FmiFunctions& f = ctx_.fmi;
  fmi2ValueReference vr = 0;
  double real = 0.0;
  int integer = 0;
  fmi2String string = nullptr;
  fmi2FMUstate state = nullptr;
  fmi2Status status_value = fmi2OK;
  size_t size = 0;
  fmi2Byte byte = 0;
  fmi2Status s = fmi2Error;
  Fn fn = Fn::kFreeInstance;
  switch (prng_.below(14)) {
    case 0:
      calling(Fn::kFreeInstance);
      f.FreeInstance(nullptr);
      trace(nullptr, Fn::kFreeInstance, "fmi2FreeInstance(NULL)", fmi2OK);
      return;
    case 1:
      fn = Fn::kDoStep, calling(fn), s = f.DoStep(nullptr, 0.0, 0.01, fmi2True);
      break;
    case 2:
      fn = Fn::kGetReal, calling(fn), s = f.GetReal(nullptr, &vr, 1, &real);
      break;
    case 3:
      fn = Fn::kSetReal, calling(fn), s = f.SetReal(nullptr, &vr, 1, &real);
      break;
    case 4:
      fn = Fn::kGetString, calling(fn), s = f.GetString(nullptr, &vr, 1, &string);
      break;
    case 5:
      fn = Fn::kSetupExperiment, calling(fn),
      s = f.SetupExperiment(nullptr, fmi2False, 0, 0, fmi2False, 0);
      break;
    case 6:
      fn = Fn::kReset, calling(fn), s = f.Reset(nullptr);
      break;
    case 7:
      fn = Fn::kGetFMUstate, calling(fn), s = f.GetFMUstate(nullptr, &state);
      break;
    case 8:
      fn = Fn::kDeSerializeFMUstate, calling(fn),
      s = f.DeSerializeFMUstate(nullptr, &byte, 1, &state);
      break;
    case 9:
      fn = Fn::kSerializedFMUstateSize, calling(fn),
      s = f.SerializedFMUstateSize(nullptr, nullptr, &size);
      break;
    case 10:
      fn = Fn::kGetStatus, calling(fn), s = f.GetStatus(nullptr, fmi2DoStepStatus, &status_value);
      break;
    case 11:
      fn = Fn::kSetDebugLogging, calling(fn), s = f.SetDebugLogging(nullptr, fmi2True, 0, nullptr);
      break;
    case 12:
      fn = Fn::kGetInteger, calling(fn), s = f.GetInteger(nullptr, &vr, 1, &integer);
      break;
    default:
      fn = Fn::kTerminate, calling(fn), s = f.Terminate(nullptr);
      break;
  }
  const std::string call = std::string(fnName(fn)) + "(NULL, ...)";
  check(nullptr, fn, call, s, bit(fmi2Error), "no instance", 0);
  if (state != nullptr) mismatch(nullptr, fn, "a state from a NULL instance", call);
}

void Session::opPlatformAndVersion() {
  calling(Fn::kGetTypesPlatform);
  const char* platform = ctx_.fmi.GetTypesPlatform();
  calling(Fn::kGetVersion);
  const char* version = ctx_.fmi.GetVersion();
  trace(nullptr, Fn::kGetTypesPlatform, std::string("fmi2GetTypesPlatform() = ") + quoted(platform),
        fmi2OK);
  trace(nullptr, Fn::kGetVersion, std::string("fmi2GetVersion() = ") + quoted(version), fmi2OK);
  if (platform == nullptr || std::strcmp(platform, "default") != 0)
    mismatch(nullptr, Fn::kGetTypesPlatform, "not \"default\"", quoted(platform));
  if (version == nullptr || std::strcmp(version, "2.0") != 0)
    mismatch(nullptr, Fn::kGetVersion, "not \"2.0\"", quoted(version));
}

}  // namespace vh::fuzz
