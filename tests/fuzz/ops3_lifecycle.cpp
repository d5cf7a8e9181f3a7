// The FMI 3.0 operations FMI 2.0 has no counterpart of: fmi3EnterInitializationMode with the
// experiment's arguments, fmi3DoStep with its out arguments, the getters and setters of the
// types this FMU has no variable of, and the functions of events, clocks, configuration mode,
// model exchange and derivatives (never provided).
#include <cmath>
#include <cstdint>
#include <limits>

#include "session3.hpp"
#include "values.hpp"

namespace vh::fuzz {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

fmi2Status as2(fmi3Status s) {
  return static_cast<fmi2Status>(s);  // the same numbers
}

std::string flag(bool b) {
  return b ? "true" : "false";
}

}  // namespace

void Session3::opEnterInitializationMode(Instance& i) {
  const Experiment e = drawExperiment();
  const std::string call = "fmi3EnterInitializationMode(" + e.text() + ")";
  std::string why;
  const unsigned expected = expectedOf(e, Fn::k3EnterInitializationMode, i.m.phase, why);
  const long before = i.sink->messages;
  calling(Fn::k3EnterInitializationMode);
  const fmi2Status s = as2(ctx_.fmi3.EnterInitializationMode(i.c, e.tolerance_defined, e.tolerance,
                                                             e.start, e.stop_defined, e.stop));
  check(&i, Fn::k3EnterInitializationMode, call, s, expected, why, before);
  if (s != fmi2OK && s != fmi2Warning) return;
  startExperiment(i, e);
  i.m.phase = Phase::kInitialization;
}

void Session3::opDoStep(Instance& i) {
  Step d = drawStep(i, Fn::k3DoStep);
  const bool no_set = prng_.chance(0.5);
  // The four out arguments must point somewhere (the standard makes them outputs, with no
  // "may be NULL"): a NULL one is refused with fmi3Error, and the step is not taken.
  bool null_out[4] = {false, false, false, false};
  if (prng_.chance(0.06))
    for (bool& n : null_out) n = prng_.chance(0.5);
  const bool any_null = null_out[0] || null_out[1] || null_out[2] || null_out[3];
  if (any_null) {
    d.expected = bit(fmi2Error), d.why = "a NULL out argument";
    d.counted = false;
  }
  // Values the FMU must overwrite: what it returns shows.
  fmi3Boolean event = true, terminate = true, early = true;
  double last = kNaN;
  const std::string call = "fmi3DoStep(" + formatReal(d.point) + ", " + formatReal(d.step) + ", " +
                           flag(no_set) + ", " + (null_out[0] ? "NULL" : "&event") + ", " +
                           (null_out[1] ? "NULL" : "&terminate") + ", " +
                           (null_out[2] ? "NULL" : "&early") + ", " +
                           (null_out[3] ? "NULL" : "&lastSuccessfulTime") + ")";
  const long before = i.sink->messages;
  calling(Fn::k3DoStep, call);
  const fmi2Status s =
      as2(ctx_.fmi3.DoStep(i.c, d.point, d.step, no_set, null_out[0] ? nullptr : &event,
                           null_out[1] ? nullptr : &terminate, null_out[2] ? nullptr : &early,
                           null_out[3] ? nullptr : &last));
  const bool as_expected = check(&i, Fn::k3DoStep, call, s, d.expected, d.why, before);
  const InstanceModel was = i.m;
  stepped(i, d, s, call);
  if (!as_expected || !was.known || (s != fmi2OK && s != fmi2Discard)) return;
  // No events, never early (mightReturnEarlyFromDoStep=false); a discarded step ends the
  // simulation (terminateSimulation), with the time its results reach.
  const InstanceModel& m = i.m;
  std::string wrong;
  if (event) wrong += " eventHandlingNeeded=true";
  if (early) wrong += " earlyReturn=true";
  if (terminate != (s == fmi2Discard)) wrong += " terminateSimulation=" + flag(terminate);
  const double tolerance = 1e-9 * std::max(1.0, std::fabs(m.last_hi));
  if (s == fmi2OK && !(last == m.time))
    wrong +=
        " lastSuccessfulTime=" + formatReal(last) + " (the step's end " + formatReal(m.time) + ")";
  if (s == fmi2Discard && !(last >= m.last_lo - tolerance && last <= m.last_hi + tolerance))
    wrong += " lastSuccessfulTime=" + formatReal(last) + " (not in [" + formatReal(m.last_lo) +
             ", " + formatReal(m.last_hi) + "])";
  if (!wrong.empty()) mismatch(&i, Fn::k3DoStep, "wrong out arguments", call + " ->" + wrong);
  if (s == fmi2Discard && std::isfinite(last)) i.m.time = i.m.last_lo = i.m.last_hi = last;
}

void Session3::opNoVariablesOfType(Instance& i) {
  const Fmi3Functions& f = ctx_.fmi3;
  const std::size_t n = prng_.chance(0.5) ? 0 : static_cast<std::size_t>(prng_.between(1, 3));
  std::vector<fmi3ValueReference> refs(n);
  for (auto& r : refs)
    r = prng_.chance(0.8) ? static_cast<fmi3ValueReference>(prng_.below(ctx_.md.variables.size()))
                          : 0xffffffffu;
  const bool null_arrays = n > 0 && prng_.chance(0.2);
  const size_t n_values = prng_.chance(0.9) ? n : n + 1;
  std::uint64_t buffer[8] = {};  // room for 3 values of any type
  size_t sizes[4] = {};
  fmi3Binary binaries[4] = {};
  const fmi3ValueReference* vr = null_arrays ? nullptr : refs.data();
  void* values = null_arrays ? nullptr : buffer;
  Fn fn;
  fmi3Status s;
  const long before = i.sink->messages;
  switch (prng_.below(18)) {
#define VH_FUZZ_CASE(k, Name, Type)                                          \
  case 2 * k:                                                                \
    fn = Fn::k3Get##Name, calling(fn);                                       \
    s = f.Get##Name(i.c, vr, n, static_cast<Type*>(values), n_values);       \
    break;                                                                   \
  case 2 * k + 1:                                                            \
    fn = Fn::k3Set##Name, calling(fn);                                       \
    s = f.Set##Name(i.c, vr, n, static_cast<const Type*>(values), n_values); \
    break;
    VH_FUZZ_CASE(0, Float32, fmi3Float32)
    VH_FUZZ_CASE(1, Int8, fmi3Int8)
    VH_FUZZ_CASE(2, UInt8, fmi3UInt8)
    VH_FUZZ_CASE(3, Int16, fmi3Int16)
    VH_FUZZ_CASE(4, UInt16, fmi3UInt16)
    VH_FUZZ_CASE(5, UInt32, fmi3UInt32)
    VH_FUZZ_CASE(6, Int64, fmi3Int64)
    VH_FUZZ_CASE(7, UInt64, fmi3UInt64)
#undef VH_FUZZ_CASE
    case 16:
      fn = Fn::k3GetBinary, calling(fn);
      s = f.GetBinary(i.c, vr, n, null_arrays ? nullptr : sizes, null_arrays ? nullptr : binaries,
                      n_values);
      break;
    default:
      fn = Fn::k3SetBinary, calling(fn);
      s = f.SetBinary(i.c, vr, n, null_arrays ? nullptr : sizes, null_arrays ? nullptr : binaries,
                      n_values);
      break;
  }
  // The type has no variable: no reference can be of it. Without references the call does
  // nothing (a wrong nValues may be refused), in the states its kind of call is allowed in.
  unsigned expected =
      n == 0 ? (n_values == 0 ? bit(fmi2OK) : bit(fmi2OK) | bit(fmi2Error)) : bit(fmi2Error);
  std::string rule = n == 0 ? "no value references" : "no variable of this type";
  if (!allowedIn(fn, i.m.phase)) expected = bit(fmi2Error), rule = "state";
  check(&i, fn,
        std::string(fnName(fn)) + "(n=" + std::to_string(n) +
            ", nValues=" + std::to_string(n_values) + (null_arrays ? ", NULL arrays)" : ")"),
        as2(s), expected, rule, before);
}

void Session3::opUnsupported(Instance& i) {
  const Fmi3Functions& f = ctx_.fmi3;
  const std::size_t n = static_cast<std::size_t>(prng_.between(0, 3));
  const bool null_arrays = prng_.chance(0.2);
  std::vector<fmi3ValueReference> refs(n, 0);
  for (auto& r : refs) r = static_cast<fmi3ValueReference>(prng_.below(ctx_.md.variables.size()));
  std::vector<double> reals(n + 1, 0.5), more(n + 1, 0.0);
  std::vector<fmi3UInt64> counters(n + 1, 1), resolutions(n + 1, 1);
  std::vector<fmi3Int32> orders(n + 1, 1);
  std::vector<fmi3IntervalQualifier> qualifiers(n + 1);
  fmi3Clock clocks[4] = {};  // n <= 3 (a vector<bool> has no data())
  std::vector<size_t> indices(n + 1, 0);
  std::vector<fmi3DependencyKind> kinds(n + 1);
  const fmi3ValueReference* vr = null_arrays ? nullptr : refs.data();
  double* x = null_arrays ? nullptr : reals.data();
  double* y = null_arrays ? nullptr : more.data();
  fmi3Boolean b[5] = {};
  double t = 0.0;
  size_t count = 0;
  fmi3ValueReference one = 0;
  Fn fn;
  fmi3Status s;
  const long before = i.sink->messages;
  switch (prng_.below(32)) {
    case 0:
      fn = Fn::k3EnterEventMode, calling(fn), s = f.EnterEventMode(i.c);
      break;
    case 1:
      fn = Fn::k3EnterConfigurationMode, calling(fn), s = f.EnterConfigurationMode(i.c);
      break;
    case 2:
      fn = Fn::k3ExitConfigurationMode, calling(fn), s = f.ExitConfigurationMode(i.c);
      break;
    case 3:
      fn = Fn::k3EnterStepMode, calling(fn), s = f.EnterStepMode(i.c);
      break;
    case 4:
      fn = Fn::k3EvaluateDiscreteStates, calling(fn), s = f.EvaluateDiscreteStates(i.c);
      break;
    case 5:
      fn = Fn::k3UpdateDiscreteStates, calling(fn);
      s = f.UpdateDiscreteStates(i.c, &b[0], &b[1], &b[2], &b[3], &b[4], &t);
      break;
    case 6:
      fn = Fn::k3GetDirectionalDerivative, calling(fn);
      s = f.GetDirectionalDerivative(i.c, vr, n, vr, n, x, n, y, n);
      break;
    case 7:
      fn = Fn::k3GetAdjointDerivative, calling(fn);
      s = f.GetAdjointDerivative(i.c, vr, n, vr, n, x, n, y, n);
      break;
    case 8:
      fn = Fn::k3GetOutputDerivatives, calling(fn);
      s = f.GetOutputDerivatives(i.c, vr, n, null_arrays ? nullptr : orders.data(), x, n);
      break;
    case 9:
      fn = Fn::k3GetClock, calling(fn);
      s = f.GetClock(i.c, vr, n, null_arrays ? nullptr : clocks);
      break;
    case 10:
      fn = Fn::k3SetClock, calling(fn);
      s = f.SetClock(i.c, vr, n, null_arrays ? nullptr : clocks);
      break;
    case 11:
      fn = Fn::k3GetIntervalDecimal, calling(fn);
      s = f.GetIntervalDecimal(i.c, vr, n, x, null_arrays ? nullptr : qualifiers.data());
      break;
    case 12:
      fn = Fn::k3GetIntervalFraction, calling(fn);
      s = f.GetIntervalFraction(i.c, vr, n, counters.data(), resolutions.data(),
                                null_arrays ? nullptr : qualifiers.data());
      break;
    case 13:
      fn = Fn::k3GetShiftDecimal, calling(fn), s = f.GetShiftDecimal(i.c, vr, n, x);
      break;
    case 14:
      fn = Fn::k3GetShiftFraction, calling(fn);
      s = f.GetShiftFraction(i.c, vr, n, counters.data(), resolutions.data());
      break;
    case 15:
      fn = Fn::k3SetIntervalDecimal, calling(fn), s = f.SetIntervalDecimal(i.c, vr, n, x);
      break;
    case 16:
      fn = Fn::k3SetIntervalFraction, calling(fn);
      s = f.SetIntervalFraction(i.c, vr, n, counters.data(), resolutions.data());
      break;
    case 17:
      fn = Fn::k3SetShiftDecimal, calling(fn), s = f.SetShiftDecimal(i.c, vr, n, x);
      break;
    case 18:
      fn = Fn::k3SetShiftFraction, calling(fn);
      s = f.SetShiftFraction(i.c, vr, n, counters.data(), resolutions.data());
      break;
    case 19:
      fn = Fn::k3GetNumberOfVariableDependencies, calling(fn);
      s = f.GetNumberOfVariableDependencies(i.c, one, null_arrays ? nullptr : &count);
      break;
    case 20:
      fn = Fn::k3GetVariableDependencies, calling(fn);
      s = f.GetVariableDependencies(i.c, one, indices.data(), refs.data(), indices.data(),
                                    kinds.data(), n);
      break;
    case 21:
      fn = Fn::k3EnterContinuousTimeMode, calling(fn), s = f.EnterContinuousTimeMode(i.c);
      break;
    case 22:
      fn = Fn::k3CompletedIntegratorStep, calling(fn);
      s = f.CompletedIntegratorStep(i.c, true, &b[0], &b[1]);
      break;
    case 23:
      fn = Fn::k3SetTime, calling(fn);
      s = f.SetTime(i.c, prng_.chance(0.8) ? i.m.time : drawWildReal(prng_));
      break;
    case 24:
      fn = Fn::k3SetContinuousStates, calling(fn), s = f.SetContinuousStates(i.c, x, n);
      break;
    case 25:
      fn = Fn::k3GetContinuousStateDerivatives, calling(fn);
      s = f.GetContinuousStateDerivatives(i.c, x, n);
      break;
    case 26:
      fn = Fn::k3GetEventIndicators, calling(fn), s = f.GetEventIndicators(i.c, x, n);
      break;
    case 27:
      fn = Fn::k3GetContinuousStates, calling(fn), s = f.GetContinuousStates(i.c, x, n);
      break;
    case 28:
      fn = Fn::k3GetNominalsOfContinuousStates, calling(fn);
      s = f.GetNominalsOfContinuousStates(i.c, x, n);
      break;
    case 29:
      fn = Fn::k3GetNumberOfEventIndicators, calling(fn);
      s = f.GetNumberOfEventIndicators(i.c, null_arrays ? nullptr : &count);
      break;
    case 30:
      fn = Fn::k3GetNumberOfContinuousStates, calling(fn);
      s = f.GetNumberOfContinuousStates(i.c, null_arrays ? nullptr : &count);
      break;
    default:
      fn = Fn::k3ActivateModelPartition, calling(fn);
      s = f.ActivateModelPartition(i.c, one, i.m.time);
      break;
  }
  check(
      &i, fn,
      std::string(fnName(fn)) + "(n=" + std::to_string(n) + (null_arrays ? ", NULL arrays)" : ")"),
      as2(s), bit(fmi2Error), "not provided", before);
}

}  // namespace vh::fuzz
