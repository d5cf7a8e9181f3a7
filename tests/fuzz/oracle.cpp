#include "oracle.hpp"

#include <algorithm>
#include <cmath>

namespace vh::fuzz {

const char* phaseName(Phase phase) {
  switch (phase) {
    case Phase::kInstantiated:
      return "instantiated";
    case Phase::kInitialization:
      return "initializationMode";
    case Phase::kStepComplete:
      return "stepComplete";
    case Phase::kStepFailed:
      return "stepFailed";
    case Phase::kTerminated:
      return "terminated";
    case Phase::kError:
      return "error";
  }
  return "?";
}

const char* fnName(Fn fn) {
  static const char* const kNames[] = {"fmi2GetTypesPlatform",
                                       "fmi2GetVersion",
                                       "fmi2SetDebugLogging",
                                       "fmi2Instantiate",
                                       "fmi2FreeInstance",
                                       "fmi2SetupExperiment",
                                       "fmi2EnterInitializationMode",
                                       "fmi2ExitInitializationMode",
                                       "fmi2Terminate",
                                       "fmi2Reset",
                                       "fmi2GetReal",
                                       "fmi2GetInteger",
                                       "fmi2GetBoolean",
                                       "fmi2GetString",
                                       "fmi2SetReal",
                                       "fmi2SetInteger",
                                       "fmi2SetBoolean",
                                       "fmi2SetString",
                                       "fmi2GetFMUstate",
                                       "fmi2SetFMUstate",
                                       "fmi2FreeFMUstate",
                                       "fmi2SerializedFMUstateSize",
                                       "fmi2SerializeFMUstate",
                                       "fmi2DeSerializeFMUstate",
                                       "fmi2GetDirectionalDerivative",
                                       "fmi2EnterEventMode",
                                       "fmi2NewDiscreteStates",
                                       "fmi2EnterContinuousTimeMode",
                                       "fmi2CompletedIntegratorStep",
                                       "fmi2SetTime",
                                       "fmi2SetContinuousStates",
                                       "fmi2GetDerivatives",
                                       "fmi2GetEventIndicators",
                                       "fmi2GetContinuousStates",
                                       "fmi2GetNominalsOfContinuousStates",
                                       "fmi2SetRealInputDerivatives",
                                       "fmi2GetRealOutputDerivatives",
                                       "fmi2DoStep",
                                       "fmi2CancelStep",
                                       "fmi2GetStatus",
                                       "fmi2GetRealStatus",
                                       "fmi2GetIntegerStatus",
                                       "fmi2GetBooleanStatus",
                                       "fmi2GetStringStatus",
#define VH_FUZZ_NAME3(name) "fmi3" #name,
                                       VH_FUZZ_FMI3_FUNCTIONS(VH_FUZZ_NAME3)
#undef VH_FUZZ_NAME3
  };
  static_assert(sizeof kNames / sizeof kNames[0] == static_cast<std::size_t>(Fn::kCount));
  return kNames[static_cast<int>(fn)];
}

bool allowedIn(Fn fn, Phase p) {
  using P = Phase;
  switch (fn) {
    case Fn::kGetTypesPlatform:
    case Fn::kGetVersion:
    case Fn::kInstantiate:
    case Fn::kSetDebugLogging:
    case Fn::kReset:
    case Fn::kFreeInstance:
    case Fn::kGetFMUstate:
    case Fn::kSetFMUstate:
    case Fn::kFreeFMUstate:
    case Fn::kSerializedFMUstateSize:
    case Fn::kSerializeFMUstate:
    case Fn::kDeSerializeFMUstate:
    case Fn::k3GetVersion:
    case Fn::k3InstantiateCoSimulation:
    case Fn::k3FreeInstance:
    case Fn::k3SetDebugLogging:
    case Fn::k3Reset:
    case Fn::k3GetFMUState:
    case Fn::k3SetFMUState:
    case Fn::k3FreeFMUState:
    case Fn::k3SerializedFMUStateSize:
    case Fn::k3SerializeFMUState:
    case Fn::k3DeserializeFMUState:
      return true;
    case Fn::kSetupExperiment:
    case Fn::kEnterInitializationMode:
    case Fn::k3EnterInitializationMode:
      return p == P::kInstantiated;
    case Fn::kExitInitializationMode:
    case Fn::k3ExitInitializationMode:
      return p == P::kInitialization;
    case Fn::kSetReal:
    case Fn::kSetInteger:
    case Fn::kSetBoolean:
    case Fn::kSetString:
#define VH_FUZZ_SETTER3(Name) case Fn::k3Set##Name:
      VH_FUZZ_FMI3_TYPES(VH_FUZZ_SETTER3)
#undef VH_FUZZ_SETTER3
      return p == P::kInstantiated || p == P::kInitialization || p == P::kStepComplete;
    case Fn::kGetReal:
    case Fn::kGetInteger:
    case Fn::kGetBoolean:
    case Fn::kGetString:
#define VH_FUZZ_GETTER3(Name) case Fn::k3Get##Name:
      VH_FUZZ_FMI3_TYPES(VH_FUZZ_GETTER3)
#undef VH_FUZZ_GETTER3
      return p != P::kInstantiated;
    case Fn::kDoStep:
    case Fn::k3DoStep:
      return p == P::kStepComplete;
    case Fn::kTerminate:
    case Fn::k3Terminate:
      return p == P::kStepComplete || p == P::kStepFailed;
    case Fn::kGetStatus:
    case Fn::kGetRealStatus:
    case Fn::kGetIntegerStatus:
    case Fn::kGetBooleanStatus:
    case Fn::kGetStringStatus:
      return p == P::kStepComplete || p == P::kStepFailed || p == P::kTerminated;
    default:  // model exchange, events, clocks, derivatives, fmi2CancelStep: not supported
      return false;
  }
}

bool settableIn(const DeclaredVariable& v, Phase p) {
  if (!v.settable()) return false;
  if (p == Phase::kInstantiated || p == Phase::kInitialization) return true;
  return p == Phase::kStepComplete && !v.fixed();
}

const char* statusName(fmi2Status s, bool fmi3) {
  static const char* const kNames[] = {"fmi2OK",    "fmi2Warning", "fmi2Discard",
                                       "fmi2Error", "fmi2Fatal",   "fmi2Pending"};
  static const char* const kNames3[] = {"fmi3OK", "fmi3Warning", "fmi3Discard", "fmi3Error",
                                        "fmi3Fatal"};
  const int i = static_cast<int>(s);
  if (fmi3) return i >= 0 && i < 5 ? kNames3[i] : "fmi3Status(?)";
  return i >= 0 && i < 6 ? kNames[i] : "fmi2Status(?)";
}

std::string statusSetText(unsigned mask, bool fmi3) {
  std::string text;
  for (int s = 0; s < 6; ++s) {
    if (!(mask & (1u << s))) continue;
    if (!text.empty()) text += "|";
    text += statusName(static_cast<fmi2Status>(s), fmi3);
  }
  return text.empty() ? "nothing" : text;
}

InstanceModel InstanceModel::initial(const ModelDescription& md) {
  InstanceModel m;
  m.value.assign(md.variables.size(), 0.0);
  m.value_known.assign(md.variables.size(), 0);
  m.assigned.assign(md.variables.size(), 0);
  for (std::size_t i = 0; i < md.variables.size(); ++i) {
    const DeclaredVariable& v = md.variables[i];
    if (!v.settable() || !v.has_start) continue;
    if (v.type == Type::kString) {
      m.urdf = v.start_string;
    } else {
      m.value[i] = v.start;
      m.value_known[i] = 1;
    }
  }
  return m;
}

namespace {

// A unit in the last place of the largest of the times involved.
double ulpOf(double a, double b, double c) {
  const double x = std::max({std::fabs(a), std::fabs(b), std::fabs(c)});
  return std::nextafter(x, HUGE_VAL) - x;
}

}  // namespace

Verdict classifyStep(const InstanceModel& m, double point, double step, std::string& why) {
  if (!std::isfinite(point) || !std::isfinite(step) || !(step > 0.0)) {
    why = "the step size is not a finite number > 0, or the point not finite";
    return Verdict::kIllegal;
  }
  const double scale = std::max(1.0, std::fabs(m.time));
  const double off = std::fabs(point - m.time);
  if (off > 1e-7 * scale) {
    why = "currentCommunicationPoint is not the FMU's time";
    return Verdict::kIllegal;
  }
  Verdict verdict = Verdict::kLegal;
  if (off > 1e-11 * scale) {
    why = "currentCommunicationPoint near the tolerance of the FMU's time";
    verdict = Verdict::kEither;
  }
  const double end = point + step;
  if (m.stop_defined && std::isfinite(m.stop_time)) {
    const double stop_scale = std::max(1.0, std::fabs(m.stop_time));
    if (end > m.stop_time + 1e-7 * stop_scale) {
      why = "the step ends after stopTime";
      return Verdict::kIllegal;
    }
    if (end > m.stop_time + 1e-11 * stop_scale) {
      why = "the step ends near the tolerance of stopTime";
      verdict = Verdict::kEither;
    }
  }
  const double ulp = ulpOf(m.time, m.start_time, end);
  // The FMU advances by end - t (t its time, which the point may miss by its tolerance): that
  // must be the step asked for, within half of it (else a point one ulp off a huge time would
  // be a step of 1e284 s).
  const double deviation = std::fabs((end - m.time) - step);
  if (step >= 16.0 * ulp && deviation > 0.5 * step + 4.0 * ulp) {
    why = "the advance end - t is not the step size within half of it";
    return Verdict::kIllegal;
  }
  if (step >= 16.0 * ulp && deviation > 0.5 * step - 4.0 * ulp) {
    why = "the advance end - t near half the step size off it";
    return Verdict::kEither;
  }
  if (step < 16.0 * ulp) {
    // With the start at 0, or no step since it, the FMU's time is the oracle's to the bit: an
    // end that is not after it must be refused. Otherwise a few ulps of rounding (the FMU keeps
    // its time from the start) make either answer right.
    if (!(end > m.time) && point == m.time && (m.start_time == 0.0 || m.time == m.start_time)) {
      why = "the step's end is not after the FMU's time (step below the resolution)";
      return Verdict::kIllegal;
    }
    why = "a step of a few ulps";
    return Verdict::kEither;
  }
  return verdict;
}

Verdict classifySetup(bool tolerance_defined, double tolerance, double start, bool stop_defined,
                      double stop, std::string& why) {
  if (tolerance_defined && !(tolerance > 0.0 && tolerance < 1.0)) {
    why = "tolerance outside (0, 1)";
    return Verdict::kIllegal;
  }
  if (!std::isfinite(start)) {
    why = "startTime not finite";
    return Verdict::kIllegal;
  }
  if (stop_defined && !(stop >= start)) {
    why = "stopTime before startTime, or NaN";
    return Verdict::kIllegal;
  }
  if (stop_defined && std::isinf(stop)) {
    why = "stopTime infinite";
    return Verdict::kEither;
  }
  return Verdict::kLegal;
}

}  // namespace vh::fuzz
