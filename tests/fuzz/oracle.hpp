// The oracle: what the FMI 2.0 co-simulation state machine (section 4.2.4), as this FMU
// implements it, allows for each call, and what the oracle believes an instance holds (its
// state, time, the values set, whether its body is known to build). The session checks every
// returned status against it and then moves it by the status actually returned.
#pragma once

#include <string>
#include <vector>

#include "fmi3_functions.hpp"
#include "fmu/fmi2/fmi2_abi.h"
#include "model_description.hpp"

namespace vh::fuzz {

enum class Phase {
  kInstantiated,
  kInitialization,
  kStepComplete,
  kStepFailed,
  kTerminated,
  kError
};
const char* phaseName(Phase phase);

enum class Fn {
  kGetTypesPlatform,
  kGetVersion,
  kSetDebugLogging,
  kInstantiate,
  kFreeInstance,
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
  kGetDirectionalDerivative,
  kEnterEventMode,
  kNewDiscreteStates,
  kEnterContinuousTimeMode,
  kCompletedIntegratorStep,
  kSetTime,
  kSetContinuousStates,
  kGetDerivatives,
  kGetEventIndicators,
  kGetContinuousStates,
  kGetNominalsOfContinuousStates,
  kSetRealInputDerivatives,
  kGetRealOutputDerivatives,
  kDoStep,
  kCancelStep,
  kGetStatus,
  kGetRealStatus,
  kGetIntegerStatus,
  kGetBooleanStatus,
  kGetStringStatus,
// FMI 3.0's, k3DoStep...: one list, so that the runner counts the calls of either interface.
#define VH_FUZZ_FN3(name) k3##name,
  VH_FUZZ_FMI3_FUNCTIONS(VH_FUZZ_FN3)
#undef VH_FUZZ_FN3
      kCount
};
const char* fnName(Fn fn);  // "fmi2DoStep", "fmi3DoStep"

// Whether the state machine allows fn in this state (before any argument is looked at).
// Functions this FMU does not support are allowed nowhere: they always return an error.
// FMI 3.0's co-simulation without event mode has the same states: Step Mode is stepComplete,
// and stepFailed is Step Mode after a step that set terminateSimulation (only fmi3Terminate,
// the getters, FMU states and fmi3Reset are left).
bool allowedIn(Fn fn, Phase phase);

// Whether fmi2Set<Type> may set v in this state: parameters and inputs only; fixed parameters
// before fmi2ExitInitializationMode; tunable parameters and inputs also between steps.
bool settableIn(const DeclaredVariable& v, Phase phase);

inline unsigned bit(fmi2Status s) {
  return 1u << static_cast<unsigned>(s);
}
// FMI 2.0 and 3.0 give their statuses the same numbers (FMI 3.0 has no Pending).
const char* statusName(fmi2Status s, bool fmi3 = false);
std::string statusSetText(unsigned mask, bool fmi3 = false);  // "fmi2OK|fmi2Error"

// What the oracle believes about one instance.
struct InstanceModel {
  bool known = true;  // false after an accepted damaged state: only crashes and hangs count
  Phase phase = Phase::kInstantiated;
  double start_time = 0.0;
  double time = 0.0;  // the FMU's current time (start_time until the first step)
  bool stop_defined = false;
  double stop_time = 0.0;
  double last_lo = 0.0, last_hi = 0.0;  // fmi2LastSuccessfulTime is within [last_lo, last_hi]
  bool terminated_flag = false;         // fmi2GetBooleanStatus(fmi2Terminated)
  // Per variable (index into ModelDescription::variables): the value of a settable Real,
  // Integer or Boolean, and whether the oracle knows it.
  std::vector<double> value;
  std::vector<char> value_known;
  std::vector<char> assigned;  // set by the master since instantiation or reset
  std::string urdf;            // model.urdf as set
  bool urdf_known = true;
  // A file that may not be a buildable body (a damaged URDF, an empty file) was named in
  // model.urdf since the last reset: building the simulation may fail, steps may be discarded.
  bool body_uncertain = false;
  // A fixed parameter changed since the simulation was last built: the targets the master did
  // not set follow the new body's standing pose once it is built.
  bool pending_build = false;
  // The non-default settings, "name=value" (for the report of a suspicious outcome).
  std::vector<std::string> settings;

  // The state after fmi2Instantiate or fmi2Reset: every variable at its start value.
  static InstanceModel initial(const ModelDescription& md);
};

// A value saved with an FMU state, checked when it is restored.
struct Fingerprint {
  bool valid = false;
  double last_successful_time = 0.0;
  std::vector<double> outputs;  // every Real output, bit for bit
};

// fmi2DoStep's arguments against the state: refused, accepted, or too close to a tolerance
// to say (within a factor 100 of the FMU's 1e-9 relative tolerances, or below a few ulps). The
// point must be the FMU's time within 1e-9 relative, the step finite and > 0, its end not after
// stopTime (1e-9 relative), and the advance end - t the step within half of it.
enum class Verdict { kLegal, kIllegal, kEither };
Verdict classifyStep(const InstanceModel& m, double point, double step, std::string& why);
Verdict classifySetup(bool tolerance_defined, double tolerance, double start, bool stop_defined,
                      double stop, std::string& why);

}  // namespace vh::fuzz
