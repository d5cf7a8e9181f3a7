// The operations of the lifecycle: logging, experiment, initialization, steps, termination,
// reset, the status queries, and the functions this FMU does not support.
#include <cfloat>
#include <cmath>
#include <limits>

#include "session.hpp"
#include "values.hpp"

namespace vh::fuzz {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string flag(fmi2Boolean b) {
  return b == fmi2True ? "fmi2True" : "fmi2False";
}

}  // namespace

void Session::opSetDebugLogging(Instance& i) {
  const fmi2Boolean on = prng_.chance(0.75) ? fmi2True : fmi2False;
  std::vector<std::string> names;
  std::vector<fmi2String> pointers;
  const std::size_t n = prng_.chance(0.3) ? 0 : static_cast<std::size_t>(prng_.between(1, 3));
  bool valid = true;
  static const std::vector<std::string> unknown = {"logFoo", "", "LOGSTATUSERROR",
                                                   "logStatusError ", "%s%n"};
  names.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (prng_.chance(0.85) && !ctx_.md.log_categories.empty()) {
      names.push_back(prng_.pick(ctx_.md.log_categories));
    } else {
      names.push_back(prng_.pick(unknown));
      valid = false;
    }
  }
  for (const std::string& name : names) pointers.push_back(name.c_str());
  bool null_entry = false;
  if (n > 0 && prng_.chance(0.03)) {
    pointers[prng_.below(n)] = nullptr;
    null_entry = true;
    valid = false;
  }
  const bool null_array = n > 0 && prng_.chance(0.04);
  if (null_array) valid = false;
  std::string call = named(Fn::kSetDebugLogging) + "(" + flag(on) + ", " + std::to_string(n) + ", ";
  if (null_array) {
    call += "NULL)";
  } else {
    call += "{";
    for (std::size_t k = 0; k < n; ++k)
      call += (k ? ", " : "") + (pointers[k] ? "\"" + names[k] + "\"" : std::string("NULL"));
    call += "})";
  }
  const long before = i.sink->messages;
  calling(as(Fn::kSetDebugLogging));
  const fmi2Status s =
      callSetDebugLogging(i, on == fmi2True, n, null_array ? nullptr : pointers.data());
  check(&i, as(Fn::kSetDebugLogging), call, s, valid ? bit(fmi2OK) : bit(fmi2Error),
        valid ? "declared categories" : (null_entry || null_array ? "NULL" : "unknown category"),
        before);
  if (s != fmi2OK) return;
  if (n == 0) {
    i.error_log_on = i.warning_log_on = on == fmi2True;
    i.logging_known = true;
  }
  for (const std::string& name : names) {
    if (name == "logStatusError") i.error_log_on = on == fmi2True;
    if (name == "logStatusWarning") i.warning_log_on = on == fmi2True;
  }
}

Experiment Session::drawExperiment() {
  Experiment e;
  e.tolerance_defined = prng_.chance(0.5);
  e.tolerance = prng_.pick(std::vector<double>{1e-4, 1e-6, 1e-3, 1e-5});
  if (prng_.chance(0.3))
    e.tolerance = prng_.pick(std::vector<double>{0.0, -0.0, 1.0, -1e-4, kNaN, kInf, 1e-300,
                                                 DBL_TRUE_MIN, std::nextafter(1.0, 0.0), 1.5, 0.5});
  if (prng_.chance(0.2))
    e.start = prng_.pick(std::vector<double>{-1.5, 1e3, 1e6, -0.0, DBL_TRUE_MIN, 1e300, -1e300,
                                             kNaN, kInf, -kInf, 0.25});
  e.stop_defined = prng_.chance(0.4);
  e.stop = e.start + prng_.pick(std::vector<double>{0.05, 0.1, 0.5, 1.0, 2.0, 0.0, 0.3});
  if (prng_.chance(0.25))
    e.stop = prng_.pick(
        std::vector<double>{e.start - 1.0, kNaN, kInf, -kInf, std::nextafter(e.start, -kInf)});
  return e;
}

std::string Experiment::text() const {
  return std::string(tolerance_defined ? "1" : "0") + ", " + formatReal(tolerance) + ", " +
         formatReal(start) + ", " + (stop_defined ? "1" : "0") + ", " + formatReal(stop);
}

unsigned Session::expectedOf(const Experiment& e, Fn fn, const Phase phase,
                             std::string& why) const {
  const Verdict v =
      classifySetup(e.tolerance_defined, e.tolerance, e.start, e.stop_defined, e.stop, why);
  unsigned expected = v == Verdict::kLegal     ? bit(fmi2OK)
                      : v == Verdict::kIllegal ? bit(fmi2Error)
                                               : bit(fmi2OK) | bit(fmi2Error);
  // A tolerance the FMU's solver.rtol does not allow may be clamped into its range, with a
  // warning (done, but not quite as asked).
  const DeclaredVariable* rtol = ctx_.md.find("solver.rtol");
  if (v != Verdict::kIllegal && e.tolerance_defined && rtol != nullptr &&
      !rtol->inRange(e.tolerance))
    expected |= bit(fmi2Warning), why = "tolerance outside solver.rtol's range";
  if (!allowedIn(fn, phase)) expected = bit(fmi2Error), why = "state";
  if (why.empty()) why = "valid";
  return expected;
}

void Session::startExperiment(Instance& i, const Experiment& e) {
  i.m.start_time = i.m.time = e.start;
  i.m.last_lo = i.m.last_hi = e.start;
  i.m.stop_defined = e.stop_defined;
  i.m.stop_time = e.stop;
  const DeclaredVariable* rtol = ctx_.md.find("solver.rtol");
  if (e.tolerance_defined && rtol != nullptr) {
    // The tolerance may replace a fixed parameter (solver.rtol says so): not known any more.
    i.m.value_known[static_cast<std::size_t>(rtol - ctx_.md.variables.data())] = 0;
    fixedSettingChanged(i.m);
  }
  if (e.tolerance_defined || e.start != 0.0 || e.stop_defined)
    i.m.settings.push_back("experiment(" + (e.tolerance_defined ? formatReal(e.tolerance) : "-") +
                           ", " + formatReal(e.start) + ", " +
                           (e.stop_defined ? formatReal(e.stop) : "-") + ")");
}

void Session::opSetupExperiment(Instance& i) {
  const Experiment e = drawExperiment();
  const std::string call = "fmi2SetupExperiment(" + e.text() + ")";
  std::string why;
  const unsigned expected = expectedOf(e, Fn::kSetupExperiment, i.m.phase, why);
  const long before = i.sink->messages;
  calling(Fn::kSetupExperiment);
  const fmi2Status s =
      ctx_.fmi.SetupExperiment(i.c, e.tolerance_defined ? fmi2True : fmi2False, e.tolerance,
                               e.start, e.stop_defined ? fmi2True : fmi2False, e.stop);
  check(&i, Fn::kSetupExperiment, call, s, expected, why, before);
  if (s == fmi2OK || s == fmi2Warning) startExperiment(i, e);
}

void Session::opEnterInitializationMode(Instance& i) {
  const bool allowed = allowedIn(Fn::kEnterInitializationMode, i.m.phase);
  const long before = i.sink->messages;
  calling(Fn::kEnterInitializationMode);
  const fmi2Status s = ctx_.fmi.EnterInitializationMode(i.c);
  check(&i, Fn::kEnterInitializationMode, "fmi2EnterInitializationMode()", s,
        allowed ? bit(fmi2OK) : bit(fmi2Error), allowed ? "valid" : "state", before);
  if (s == fmi2OK) i.m.phase = Phase::kInitialization;
}

void Session::opExitInitializationMode(Instance& i) {
  const bool allowed = allowedIn(as(Fn::kExitInitializationMode), i.m.phase);
  const long before = i.sink->messages;
  calling(as(Fn::kExitInitializationMode));
  const fmi2Status s = callExitInitializationMode(i);
  // fmi2Error in initialization mode: the simulation cannot be built; the instance is then in
  // the error state. Task levels that break their rule must be refused.
  const bool must_refuse = allowed && i.m.known && levelsBreakTheRule(i.m);
  check(&i, as(Fn::kExitInitializationMode), named(Fn::kExitInitializationMode) + "()", s,
        allowed && !must_refuse ? bit(fmi2OK) | bit(fmi2Error) : bit(fmi2Error),
        must_refuse ? "task levels without a domain on level 1" : (allowed ? "valid" : "state"),
        before);
  if (!allowed) return;
  if (s == fmi2OK) {
    i.m.phase = Phase::kStepComplete;
    i.m.terminated_flag = false;
    i.m.pending_build = false;
    i.m.last_lo = i.m.last_hi = i.m.time;
  } else if (s == fmi2Error) {
    i.m.phase = Phase::kError;
    buildRefused(i, named(Fn::kExitInitializationMode));
  }
}

void Session::opDoStep(Instance& i) {
  const Step d = drawStep(i, Fn::kDoStep);
  const fmi2Boolean no_set = prng_.chance(0.5) ? fmi2True : fmi2False;
  const std::string call =
      "fmi2DoStep(" + formatReal(d.point) + ", " + formatReal(d.step) + ", " + flag(no_set) + ")";
  const long before = i.sink->messages;
  calling(Fn::kDoStep, call);
  const fmi2Status s = ctx_.fmi.DoStep(i.c, d.point, d.step, no_set);
  check(&i, Fn::kDoStep, call, s, d.expected, d.why, before);
  stepped(i, d, s, call);
}

Step Session::drawStep(Instance& i, Fn fn) {
  const InstanceModel& m = i.m;
  Step d;
  const double scale = std::max(1.0, std::fabs(m.time));
  d.point = m.time;
  if (prng_.chance(0.12)) {
    d.point = prng_.pick(std::vector<double>{
        m.time + 1e-13 * scale, m.time - 1e-13 * scale, m.time + 1e-3, m.time - 1e-3, m.time + 1.0,
        m.time * (1 + 1e-12), m.time + 1e-6 * scale, kNaN, kInf, -kInf,
        std::nextafter(m.time, kInf), std::nextafter(m.time, -kInf)});
  }
  const double ulp = std::nextafter(std::fabs(m.time), kInf) - std::fabs(m.time);
  const double r = prng_.unit();
  if (r < 0.72)
    d.step = prng_.logUniform(1e-3, 0.1);
  else if (r < 0.78)
    d.step = m.stop_defined ? m.stop_time - m.time : 0.01;
  else if (r < 0.84)
    d.step = prng_.pick(std::vector<double>{1e-6, 1e-4, 3e-3, 0.01, 0.02, 0.05});
  else
    d.step =
        prng_.pick(std::vector<double>{0.0, -0.0, -0.01, kNaN, kInf, -kInf, 1e-300, 1e-12,
                                       DBL_TRUE_MIN, 1e6, 1e300, ulp, 0.5 * ulp, 4 * ulp, -1e-300});
  Verdict v = classifyStep(m, d.point, d.step, d.why);
  // A legal step simulates its length: the sequence's budget of simulated time bounds them.
  if (v != Verdict::kIllegal && d.step > budget_) {
    d.step = budget_ > 1e-4 ? budget_ * prng_.uniform(0.2, 1.0) : -d.step;
    v = classifyStep(m, d.point, d.step, d.why);
  }
  const bool allowed = allowedIn(fn, m.phase);
  d.expected = v == Verdict::kLegal     ? bit(fmi2OK) | bit(fmi2Discard)
               : v == Verdict::kIllegal ? bit(fmi2Error)
                                        : bit(fmi2OK) | bit(fmi2Discard) | bit(fmi2Error);
  if (!allowed) d.expected = bit(fmi2Error), d.why = "state";
  if (d.why.empty()) d.why = "valid";
  d.counted = allowed && v != Verdict::kIllegal;
  return d;
}

void Session::stepped(Instance& i, const Step& d, fmi2Status s, const std::string& call) {
  InstanceModel& m = i.m;
  if (d.counted) budget_ -= d.step;
  if (s == fmi2OK) {
    m.time = d.point + d.step;
    m.last_lo = m.last_hi = m.time;
  } else if (s == fmi2Discard) {
    m.phase = Phase::kStepFailed;
    m.terminated_flag = true;
    m.last_lo = std::min(m.time, d.point);
    m.last_hi = d.point + d.step;
    if (m.known && !m.body_uncertain && d.point - m.start_time < 0.1)
      suspicious(i, "early-discard",
                 call + " discarded at t - startTime = " + formatReal(d.point - m.start_time));
  }
}

void Session::opTerminate(Instance& i) {
  const bool allowed = allowedIn(as(Fn::kTerminate), i.m.phase);
  const long before = i.sink->messages;
  calling(as(Fn::kTerminate));
  const fmi2Status s = callTerminate(i);
  check(&i, as(Fn::kTerminate), named(Fn::kTerminate) + "()", s,
        allowed ? bit(fmi2OK) : bit(fmi2Error), allowed ? "valid" : "state", before);
  if (s == fmi2OK) i.m.phase = Phase::kTerminated;
}

void Session::opReset(Instance& i) {
  const long before = i.sink->messages;
  calling(as(Fn::kReset));
  const fmi2Status s = callReset(i);
  check(&i, as(Fn::kReset), named(Fn::kReset) + "()", s, bit(fmi2OK), "allowed in every state",
        before);
  if (s == fmi2OK) i.m = InstanceModel::initial(ctx_.md);
}

void Session::opStatus(Instance& i) {
  static const fmi2StatusKind kinds[] = {fmi2DoStepStatus, fmi2PendingStatus,
                                         fmi2LastSuccessfulTime, fmi2Terminated};
  static const char* const kind_names[] = {"fmi2DoStepStatus", "fmi2PendingStatus",
                                           "fmi2LastSuccessfulTime", "fmi2Terminated"};
  const int k = static_cast<int>(prng_.below(4));
  const fmi2StatusKind kind = kinds[k];
  const bool null_value = prng_.chance(0.05);
  const InstanceModel& m = i.m;
  fmi2Status status_value = fmi2Fatal;
  fmi2Real real_value = kNaN;
  fmi2Integer integer_value = -12345;
  fmi2Boolean boolean_value = -12345;
  fmi2String string_value = nullptr;
  Fn fn;
  bool provided = false;
  fmi2Status s;
  const long before = i.sink->messages;
  switch (prng_.below(5)) {
    case 0:
      fn = Fn::kGetStatus, provided = kind == fmi2DoStepStatus;
      calling(Fn::kGetStatus);
      s = ctx_.fmi.GetStatus(i.c, kind, null_value ? nullptr : &status_value);
      break;
    case 1:
      fn = Fn::kGetRealStatus, provided = kind == fmi2LastSuccessfulTime;
      calling(Fn::kGetRealStatus);
      s = ctx_.fmi.GetRealStatus(i.c, kind, null_value ? nullptr : &real_value);
      break;
    case 2:
      fn = Fn::kGetIntegerStatus;
      calling(Fn::kGetIntegerStatus);
      s = ctx_.fmi.GetIntegerStatus(i.c, kind, null_value ? nullptr : &integer_value);
      break;
    case 3:
      fn = Fn::kGetBooleanStatus, provided = kind == fmi2Terminated;
      calling(Fn::kGetBooleanStatus);
      s = ctx_.fmi.GetBooleanStatus(i.c, kind, null_value ? nullptr : &boolean_value);
      break;
    default:
      fn = Fn::kGetStringStatus;
      calling(Fn::kGetStringStatus);
      s = ctx_.fmi.GetStringStatus(i.c, kind, null_value ? nullptr : &string_value);
      break;
  }
  const std::string call =
      std::string(fnName(fn)) + "(" + kind_names[k] + (null_value ? ", NULL)" : ", &value)");
  const bool allowed = allowedIn(fn, m.phase);
  unsigned expected = provided ? bit(fmi2OK) : bit(fmi2Discard);
  std::string rule = provided ? "provided status" : "status kind not provided";
  if (null_value) expected = provided ? bit(fmi2Error) : bit(fmi2Error) | bit(fmi2Discard);
  if (null_value) rule = "NULL value";
  if (!allowed) expected = bit(fmi2Error), rule = "state";
  const bool as_expected = check(&i, fn, call, s, expected, rule, before);
  if (!as_expected || s != fmi2OK || !provided || null_value || !m.known) return;
  if (fn == Fn::kGetStatus) {
    const bool right = m.phase == Phase::kStepComplete ? status_value == fmi2OK
                       : m.phase == Phase::kStepFailed
                           ? status_value == fmi2Discard
                           : status_value == fmi2OK || status_value == fmi2Discard;
    if (!right)
      mismatch(&i, fn, "fmi2DoStepStatus is not the last step's status",
               call + " = " + statusName(status_value));
  } else if (fn == Fn::kGetRealStatus) {
    const double tolerance = 1e-9 * std::max(1.0, std::fabs(m.last_hi));
    if (!(real_value >= m.last_lo - tolerance && real_value <= m.last_hi + tolerance))
      mismatch(&i, fn, "fmi2LastSuccessfulTime is not the time reached",
               call + " = " + formatReal(real_value) + ", expected in [" + formatReal(m.last_lo) +
                   ", " + formatReal(m.last_hi) + "]");
  } else if (fn == Fn::kGetBooleanStatus) {
    if (boolean_value != (m.terminated_flag ? fmi2True : fmi2False))
      mismatch(&i, fn, "fmi2Terminated is wrong",
               call + " = " + std::to_string(boolean_value) + ", expected " +
                   (m.terminated_flag ? "fmi2True" : "fmi2False"));
  }
}

void Session::opUnsupported(Instance& i) {
  const FmiFunctions& f = ctx_.fmi;
  const std::size_t n = static_cast<std::size_t>(prng_.between(0, 3));
  const bool null_arrays = prng_.chance(0.2);
  std::vector<fmi2ValueReference> refs(n, 0);
  for (auto& r : refs) r = static_cast<fmi2ValueReference>(prng_.below(ctx_.md.variables.size()));
  std::vector<double> reals(n, 0.5), more(n, 0.0);
  std::vector<fmi2Integer> orders(n, 1);
  fmi2ValueReference* vr = null_arrays ? nullptr : refs.data();
  double* x = null_arrays ? nullptr : reals.data();
  double* y = null_arrays ? nullptr : more.data();
  fmi2EventInfo info{};
  fmi2Boolean enter = 0, terminate = 0;
  Fn fn;
  fmi2Status s;
  const long before = i.sink->messages;
  switch (prng_.below(14)) {
    case 0:
      fn = Fn::kGetDirectionalDerivative, calling(fn),
      s = f.GetDirectionalDerivative(i.c, vr, n, vr, n, x, y);
      break;
    case 1:
      fn = Fn::kEnterEventMode, calling(fn), s = f.EnterEventMode(i.c);
      break;
    case 2:
      fn = Fn::kNewDiscreteStates, calling(fn),
      s = f.NewDiscreteStates(i.c, null_arrays ? nullptr : &info);
      break;
    case 3:
      fn = Fn::kEnterContinuousTimeMode, calling(fn), s = f.EnterContinuousTimeMode(i.c);
      break;
    case 4:
      fn = Fn::kCompletedIntegratorStep;
      calling(fn);
      s = f.CompletedIntegratorStep(i.c, fmi2True, &enter, &terminate);
      break;
    case 5:
      fn = Fn::kSetTime, calling(fn),
      s = f.SetTime(i.c, prng_.chance(0.8) ? i.m.time : drawWildReal(prng_));
      break;
    case 6:
      fn = Fn::kSetContinuousStates, calling(fn), s = f.SetContinuousStates(i.c, x, n);
      break;
    case 7:
      fn = Fn::kGetDerivatives, calling(fn), s = f.GetDerivatives(i.c, x, n);
      break;
    case 8:
      fn = Fn::kGetEventIndicators, calling(fn), s = f.GetEventIndicators(i.c, x, n);
      break;
    case 9:
      fn = Fn::kGetContinuousStates, calling(fn), s = f.GetContinuousStates(i.c, x, n);
      break;
    case 10:
      fn = Fn::kGetNominalsOfContinuousStates, calling(fn),
      s = f.GetNominalsOfContinuousStates(i.c, x, n);
      break;
    case 11:
      fn = Fn::kSetRealInputDerivatives;
      calling(fn);
      s = f.SetRealInputDerivatives(i.c, vr, n, null_arrays ? nullptr : orders.data(), x);
      break;
    case 12:
      fn = Fn::kGetRealOutputDerivatives;
      calling(fn);
      s = f.GetRealOutputDerivatives(i.c, vr, n, null_arrays ? nullptr : orders.data(), x);
      break;
    default:
      fn = Fn::kCancelStep, calling(fn), s = f.CancelStep(i.c);
      break;
  }
  check(
      &i, fn,
      std::string(fnName(fn)) + "(n=" + std::to_string(n) + (null_arrays ? ", NULL arrays)" : ")"),
      s, bit(fmi2Error), "not supported", before);
}

}  // namespace vh::fuzz
