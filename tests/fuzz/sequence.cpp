#include "sequence.hpp"

#include <cstdio>
#include <functional>

namespace vh::fuzz {

namespace {

enum Op {
  kSetDebugLogging,
  kSetupExperiment,
  kEnterInit,
  kExitInit,
  kDoStep,
  kTerminate,
  kReset,
  kStatus,
  kUnsupported,
  kGetReal,
  kGetInteger,
  kGetBoolean,
  kGetString,
  kSetReal,
  kSetInteger,
  kSetBoolean,
  kSetString,
  kGetState,
  kSetState,
  kFreeState,
  kStateSize,
  kSerialize,
  kDeSerialize,
  kInstantiateOdd,
  kSecondOrFree,
  kNullComponent,
  kPlatform,
  kRoundTrip,
  kOpCount
};

// Every operation can come in every state (most are refused outside a few); the ones that
// move the state machine on weigh more where they are allowed.
std::vector<double> weights(const Instance& i, std::size_t bytes_available) {
  std::vector<double> w = {0.5, 0.3, 0.3, 0.3, 0.5, 0.3, 0.4, 1.0, 0.7, 1.5, 0.5, 0.5, 0.4, 1.0,
                           0.3, 0.4, 0.4, 1.0, 0.8, 0.5, 0.3, 0.6, 0.6, 0.3, 0.3, 0.3, 0.1, 0.3};
  switch (i.m.phase) {
    case Phase::kInstantiated:
      w[kSetupExperiment] += 4, w[kEnterInit] += 6, w[kSetReal] += 6, w[kSetInteger] += 1;
      w[kSetBoolean] += 1, w[kSetString] += 1.5;
      break;
    case Phase::kInitialization:
      w[kExitInit] += 8, w[kSetReal] += 4, w[kGetReal] += 2, w[kSetString] += 0.5;
      break;
    case Phase::kStepComplete:
      w[kDoStep] += 16, w[kSetReal] += 3, w[kGetReal] += 2, w[kGetState] += 1.5;
      w[kSetState] += 1.5, w[kSerialize] += 1, w[kDeSerialize] += 1, w[kTerminate] += 0.5;
      w[kRoundTrip] += 1.5;
      break;
    case Phase::kStepFailed:
      w[kTerminate] += 3, w[kReset] += 3, w[kSetState] += 3, w[kStatus] += 2, w[kRoundTrip] += 1;
      break;
    case Phase::kTerminated:
      w[kReset] += 4, w[kSetState] += 2, w[kStatus] += 1;
      break;
    case Phase::kError:
      w[kReset] += 5, w[kSetState] += 2;
      break;
  }
  if (i.states.empty()) w[kSetState] *= 0.3, w[kSerialize] *= 0.3, w[kStateSize] *= 0.3;
  if (bytes_available == 0) w[kDeSerialize] *= 0.3;
  return w;
}

}  // namespace

bool runSequence(const Context& context, std::uint64_t seed, Report& report) {
  Session s(context, report, seed);
  Prng& prng = s.prng();
  if (prng.chance(0.03)) s.opPlatformAndVersion();
  if (prng.chance(0.3))
    for (long k = prng.between(1, 3); k > 0; --k) s.opInstantiateOdd();
  s.opInstantiateValid("A");
  if (s.instances().empty()) {
    s.finish();
    report.finish(s.calls(), s.counts());
    return true;
  }
  if (prng.chance(0.08)) s.opInstantiateValid("B");
  const long length = prng.between(5, 60);
  int instantiated = static_cast<int>(s.instances().size());
  for (long n = 0; n < length && !s.fatal(); ++n) {
    if (s.instances().empty()) {
      s.opInstantiateValid(instantiated++ % 2 ? "B" : "A");
      if (s.instances().empty()) break;
      continue;
    }
    Instance& i = s.target();
    switch (static_cast<Op>(prng.weighted(weights(i, s.bytes().size())))) {
      case kSetDebugLogging:
        s.opSetDebugLogging(i);
        break;
      case kSetupExperiment:
        s.opSetupExperiment(i);
        break;
      case kEnterInit:
        s.opEnterInitializationMode(i);
        break;
      case kExitInit:
        s.opExitInitializationMode(i);
        break;
      case kDoStep:
        s.opDoStep(i);
        break;
      case kTerminate:
        s.opTerminate(i);
        break;
      case kReset:
        s.opReset(i);
        break;
      case kStatus:
        s.opStatus(i);
        break;
      case kUnsupported:
        s.opUnsupported(i);
        break;
      case kGetReal:
        s.opGetReal(i);
        break;
      case kGetInteger:
        s.opGetInteger(i);
        break;
      case kGetBoolean:
        s.opGetBoolean(i);
        break;
      case kGetString:
        s.opGetString(i);
        break;
      case kSetReal:
        s.opSetReal(i);
        break;
      case kSetInteger:
        s.opSetInteger(i);
        break;
      case kSetBoolean:
        s.opSetBoolean(i);
        break;
      case kSetString:
        s.opSetString(i);
        break;
      case kGetState:
        s.opGetFMUstate(i);
        break;
      case kSetState:
        s.opSetFMUstate(i);
        break;
      case kFreeState:
        s.opFreeFMUstate(i);
        break;
      case kStateSize:
        s.opSerializedSize(i);
        break;
      case kSerialize:
        s.opSerialize(i);
        break;
      case kDeSerialize:
        s.opDeSerialize(i);
        break;
      case kInstantiateOdd:
        s.opInstantiateOdd();
        break;
      case kSecondOrFree:
        if (s.instances().size() < 2 && prng.chance(0.5))
          s.opInstantiateValid(s.instances()[0]->label == "A" ? "B" : "A");
        else
          s.opFreeInstance(i);
        break;
      case kNullComponent:
        s.opNullComponent();
        break;
      case kRoundTrip:
        s.opStateRoundTrip(i);
        break;
      default:
        s.opPlatformAndVersion();
        break;
    }
  }
  if (s.fatal()) {
    report.finish(s.calls(), s.counts());
    return false;
  }
  s.finish();
  report.finish(s.calls(), s.counts());
  return true;
}

}  // namespace vh::fuzz
