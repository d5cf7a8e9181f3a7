// The exported FMI 3.0 functions (co-simulation) of every FMU of this project: each checks its
// instance pointer, forwards to the shared core (fmu/core/component.hpp, and the unit this binary
// links: the body or the box) with FMI 3.0's names and types, and turns any exception into an
// error status with a logged message. The functions of the other interfaces, of events, clocks
// and derivatives are exported too (the standard lists them all) and refuse with a reason.
// Nothing else is exported (fmu/fmi3/exported_symbols.map).
#include <cstdint>
#include <exception>
#include <iterator>
#include <new>
#include <string>

#include "fmu/core/component.hpp"
#include "fmu/core/native_path.hpp"
#include "fmu/fmi3/fmi3_abi.h"

namespace {

using vh::fmu::Call;
using vh::fmu::Component;
using vh::fmu::Status;

static_assert(static_cast<int>(Status::kOK) == fmi3OK &&
                  static_cast<int>(Status::kWarning) == fmi3Warning &&
                  static_cast<int>(Status::kDiscard) == fmi3Discard &&
                  static_cast<int>(Status::kError) == fmi3Error &&
                  static_cast<int>(Status::kFatal) == fmi3Fatal,
              "the core's statuses are FMI 3.0's numbers");
static_assert(sizeof(fmi3ValueReference) == sizeof(vh::fmu::ValueReference));
static_assert(sizeof(fmi3Int32) == sizeof(int), "Int32 variables are the core's int");

fmi3Status fmi3(Status status) {
  return static_cast<fmi3Status>(status);
}

// The core's calls by their FMI 3.0 names (indexed by vh::fmu::Call). FMI 3.0 has no
// fmi3SetupExperiment: its arguments come with fmi3EnterInitializationMode.
constexpr const char* kCallNames[] = {
    "fmi3SetDebugLogging",
    "fmi3EnterInitializationMode",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat64",
    "fmi3GetInt32",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3SetFloat64",
    "fmi3SetInt32",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
};
static_assert(std::size(kCallNames) == static_cast<std::size_t>(Call::kCount));
constexpr const char* kTypeNames[] = {"Float64", "Int32", "Boolean", "String"};
// FMI 3.0: arrays (the body's q, v, tau, ...) are each one value reference (their first
// element's).
constexpr vh::fmu::Dialect kDialect{kCallNames, kTypeNames, true};

template <class Body>
fmi3Status guarded(fmi3Instance c, const char* function, Body&& body) {
  if (c == nullptr) return fmi3Error;  // no instance, so no logger to say why
  Component& instance = *static_cast<Component*>(c);
  try {
    return fmi3(body(instance));
  } catch (const std::bad_alloc&) {
    instance.log(Status::kFatal, vh::fmu::LogCategory::kError,
                 std::string(function) + ": out of memory");
    return fmi3Fatal;
  } catch (const std::exception& e) {
    return fmi3(instance.refuse(std::string(function) + ": " + e.what()));
  } catch (...) {
    return fmi3(instance.refuse(std::string(function) + ": unexpected failure"));
  }
}

// A call this FMU does not provide: fmi3Error, and the reason in the log.
fmi3Status refused(fmi3Instance c, const char* function, const char* why) {
  return guarded(c, function, [&](Component& i) { return i.unsupported(function, why); });
}

// Getters and setters of types the FMU has no variable of: allowed in the states of their kind
// of call (as those of the types it has), then nothing to do for no reference, else the
// reference cannot be one of that type.
fmi3Status noVariableOfType(fmi3Instance c, const char* function, const char* type,
                            const fmi3ValueReference vr[], size_t nvr, unsigned phases) {
  return guarded(c, function, [&](Component& i) {
    if (!i.allowed(function, phases)) return Status::kError;
    if (nvr == 0) return Status::kOK;
    return i.refuse(std::string(function) + ": value reference " +
                    (vr ? std::to_string(vr[0]) : std::string("NULL")) +
                    " is not a variable of type " + type + ": this FMU has none");
  });
}

void logWithoutInstance(fmi3InstanceEnvironment environment, fmi3LogMessageCallback log,
                        const std::string& message) {
  if (log != nullptr) log(environment, fmi3Error, "logStatusError", message.c_str());
}

constexpr const char* kNoEvents =
    "this FMU has no events and no clocks (hasEventMode=false): there is no Event Mode";
constexpr const char* kCoSimulationOnly =
    "this is a co-simulation FMU (no ModelExchange, no ScheduledExecution)";

// fmi3InstantiateCoSimulation's checks and the instance; throws only what building it throws.
fmi3Instance instantiate(fmi3String instanceName, fmi3String token, fmi3String resourcePath,
                         fmi3Boolean loggingOn, fmi3Boolean eventModeUsed,
                         size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment environment,
                         fmi3LogMessageCallback log) {
  const char* function = "fmi3InstantiateCoSimulation";
  const std::string name = instanceName ? instanceName : "";
  if (name.empty()) {
    logWithoutInstance(environment, log, std::string(function) + ": instanceName is empty");
    return nullptr;
  }
  const std::string guid = vh::fmu::componentToken();
  if (token == nullptr || guid != token) {
    logWithoutInstance(environment, log,
                       std::string(function) + ": instantiationToken '" + (token ? token : "NULL") +
                           "' does not match this binary's " + guid);
    return nullptr;
  }
  if (eventModeUsed) {
    logWithoutInstance(environment, log,
                       std::string(function) + ": eventModeUsed = true refused: " + kNoEvents);
    return nullptr;
  }
  if (nRequiredIntermediateVariables > 0) {
    logWithoutInstance(environment, log,
                       std::string(function) + ": " +
                           std::to_string(nRequiredIntermediateVariables) +
                           " required intermediate variable(s) refused: "
                           "providesIntermediateUpdate=false");
    return nullptr;
  }
  // FMI 3.0 gives a native path (with a trailing separator), not a URI as FMI 2.0 does.
  const std::string directory =
      vh::fmu::withoutTrailingSeparators(resourcePath ? resourcePath : "");
  if (!vh::fmu::isAbsoluteNativePath(directory)) {
    logWithoutInstance(environment, log,
                       std::string(function) + ": resourcePath '" +
                           (resourcePath ? resourcePath : "NULL") +
                           "' is not an absolute path to the FMU's resources");
    return nullptr;
  }
  vh::fmu::Logger logger;
  if (log != nullptr)
    logger = [environment, log](Status status, const char* category, const char* message) {
      log(environment, fmi3(status), category, message);
    };
  Component* instance =
      vh::fmu::instantiateComponent(name, directory, std::move(logger), loggingOn, kDialect);
  instance->logCalled(function);
  return instance;
}

}  // namespace

extern "C" {

const char* fmi3GetVersion(void) {
  return "3.0";
}

fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[]) {
  return guarded(c, "fmi3SetDebugLogging", [&](Component& i) {
    return i.setDebugLogging(loggingOn, nCategories, categories);
  });
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                          fmi3Boolean, fmi3InstanceEnvironment environment,
                                          fmi3LogMessageCallback log) {
  logWithoutInstance(environment, log,
                     std::string("fmi3InstantiateModelExchange: ") + kCoSimulationOnly);
  return nullptr;
}

fmi3Instance fmi3InstantiateCoSimulation(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean,
    fmi3Boolean loggingOn, fmi3Boolean eventModeUsed, fmi3Boolean, const fmi3ValueReference[],
    size_t nRequiredIntermediateVariables, fmi3InstanceEnvironment instanceEnvironment,
    fmi3LogMessageCallback logMessage, fmi3IntermediateUpdateCallback) {
  // earlyReturnAllowed is accepted: a step never returns early. No exception may cross the C
  // interface: a master would abort.
  try {
    return instantiate(instanceName, instantiationToken, resourcePath, loggingOn, eventModeUsed,
                       nRequiredIntermediateVariables, instanceEnvironment, logMessage);
  } catch (const std::exception& e) {
    logWithoutInstance(instanceEnvironment, logMessage,
                       std::string("fmi3InstantiateCoSimulation: ") + e.what());
  } catch (...) {
    logWithoutInstance(instanceEnvironment, logMessage,
                       "fmi3InstantiateCoSimulation: unexpected failure");
  }
  return nullptr;
}

fmi3Instance fmi3InstantiateScheduledExecution(fmi3String, fmi3String, fmi3String, fmi3Boolean,
                                               fmi3Boolean, fmi3InstanceEnvironment environment,
                                               fmi3LogMessageCallback log, fmi3ClockUpdateCallback,
                                               fmi3LockPreemptionCallback,
                                               fmi3UnlockPreemptionCallback) {
  logWithoutInstance(environment, log,
                     std::string("fmi3InstantiateScheduledExecution: ") + kCoSimulationOnly);
  return nullptr;
}

void fmi3FreeInstance(fmi3Instance c) {
  if (c != nullptr) static_cast<Component*>(c)->logCalled("fmi3FreeInstance");
  delete static_cast<Component*>(c);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean toleranceDefined,
                                       fmi3Float64 tolerance, fmi3Float64 startTime,
                                       fmi3Boolean stopTimeDefined, fmi3Float64 stopTime) {
  return guarded(c, "fmi3EnterInitializationMode", [&](Component& i) {
    return i.enterInitializationMode(toleranceDefined, tolerance, startTime, stopTimeDefined,
                                     stopTime);
  });
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance c) {
  return guarded(c, "fmi3ExitInitializationMode",
                 [](Component& i) { return i.exitInitializationMode(); });
}

fmi3Status fmi3EnterEventMode(fmi3Instance c) {
  return refused(c, "fmi3EnterEventMode", kNoEvents);
}

fmi3Status fmi3Terminate(fmi3Instance c) {
  return guarded(c, "fmi3Terminate", [](Component& i) { return i.terminate(); });
}

fmi3Status fmi3Reset(fmi3Instance c) {
  return guarded(c, "fmi3Reset", [](Component& i) { return i.reset(); });
}

fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Float64 values[], size_t nValues) {
  return guarded(c, "fmi3GetFloat64",
                 [&](Component& i) { return i.getReal(vr, nvr, values, nValues); });
}

fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues) {
  return guarded(c, "fmi3SetFloat64",
                 [&](Component& i) { return i.setReal(vr, nvr, values, nValues); });
}

fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        fmi3Int32 values[], size_t nValues) {
  return guarded(c, "fmi3GetInt32",
                 [&](Component& i) { return i.getInteger(vr, nvr, values, nValues); });
}

fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                        const fmi3Int32 values[], size_t nValues) {
  return guarded(c, "fmi3SetInt32",
                 [&](Component& i) { return i.setInteger(vr, nvr, values, nValues); });
}

fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          fmi3Boolean values[], size_t nValues) {
  return guarded(c, "fmi3GetBoolean",
                 [&](Component& i) { return i.getBoolean(vr, nvr, values, nValues); });
}

fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues) {
  return guarded(c, "fmi3SetBoolean",
                 [&](Component& i) { return i.setBoolean(vr, nvr, values, nValues); });
}

fmi3Status fmi3GetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                         fmi3String values[], size_t nValues) {
  return guarded(c, "fmi3GetString",
                 [&](Component& i) { return i.getString(vr, nvr, values, nValues); });
}

fmi3Status fmi3SetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                         const fmi3String values[], size_t nValues) {
  return guarded(c, "fmi3SetString",
                 [&](Component& i) { return i.setString(vr, nvr, values, nValues); });
}

// The types this FMU has no variable of.
#define VH_NO_VARIABLES_OF(Name, Type)                                                        \
  fmi3Status fmi3Get##Name(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, Type[], \
                           size_t) {                                                          \
    return noVariableOfType(c, "fmi3Get" #Name, #Name, vr, nvr, vh::fmu::kReadable);          \
  }                                                                                           \
  fmi3Status fmi3Set##Name(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,         \
                           const Type[], size_t) {                                            \
    return noVariableOfType(c, "fmi3Set" #Name, #Name, vr, nvr, vh::fmu::kSettable);          \
  }
VH_NO_VARIABLES_OF(Float32, fmi3Float32)
VH_NO_VARIABLES_OF(Int8, fmi3Int8)
VH_NO_VARIABLES_OF(UInt8, fmi3UInt8)
VH_NO_VARIABLES_OF(Int16, fmi3Int16)
VH_NO_VARIABLES_OF(UInt16, fmi3UInt16)
VH_NO_VARIABLES_OF(UInt32, fmi3UInt32)
VH_NO_VARIABLES_OF(Int64, fmi3Int64)
VH_NO_VARIABLES_OF(UInt64, fmi3UInt64)
#undef VH_NO_VARIABLES_OF

fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, size_t[],
                         fmi3Binary[], size_t) {
  return noVariableOfType(c, "fmi3GetBinary", "Binary", vr, nvr, vh::fmu::kReadable);
}

fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const size_t[],
                         const fmi3Binary[], size_t) {
  return noVariableOfType(c, "fmi3SetBinary", "Binary", vr, nvr, vh::fmu::kSettable);
}

fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Clock[]) {
  return refused(c, "fmi3GetClock", kNoEvents);
}

fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference[], size_t, const fmi3Clock[]) {
  return refused(c, "fmi3SetClock", kNoEvents);
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t*) {
  return refused(c, "fmi3GetNumberOfVariableDependencies",
                 "providesPerElementDependencies=false: the dependencies are in "
                 "modelDescription.xml's ModelStructure");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference, size_t[],
                                       fmi3ValueReference[], size_t[], fmi3DependencyKind[],
                                       size_t) {
  return refused(c, "fmi3GetVariableDependencies",
                 "providesPerElementDependencies=false: the dependencies are in "
                 "modelDescription.xml's ModelStructure");
}

fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState* state) {
  return guarded(c, "fmi3GetFMUState", [&](Component& i) { return i.getState(state); });
}

fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState state) {
  return guarded(c, "fmi3SetFMUState", [&](Component& i) { return i.setState(state); });
}

fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState* state) {
  return guarded(c, "fmi3FreeFMUState", [&](Component& i) { return i.freeState(state); });
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState state, size_t* size) {
  return guarded(c, "fmi3SerializedFMUStateSize",
                 [&](Component& i) { return i.serializedStateSize(state, size); });
}

fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState state, fmi3Byte serializedState[],
                                 size_t size) {
  return guarded(c, "fmi3SerializeFMUState",
                 [&](Component& i) { return i.serializeState(state, serializedState, size); });
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState* state) {
  return guarded(c, "fmi3DeserializeFMUState",
                 [&](Component& i) { return i.deserializeState(serializedState, size, state); });
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference[], size_t,
                                        const fmi3ValueReference[], size_t, const fmi3Float64[],
                                        size_t, fmi3Float64[], size_t) {
  return refused(c, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives=false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference[], size_t,
                                    const fmi3ValueReference[], size_t, const fmi3Float64[], size_t,
                                    fmi3Float64[], size_t) {
  return refused(c, "fmi3GetAdjointDerivative", "providesAdjointDerivatives=false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance c) {
  return refused(c, "fmi3EnterConfigurationMode", "this FMU has no structural parameters");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance c) {
  return refused(c, "fmi3ExitConfigurationMode", "this FMU has no structural parameters");
}

fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[],
                                  fmi3IntervalQualifier[]) {
  return refused(c, "fmi3GetIntervalDecimal", kNoEvents);
}

fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[],
                                   fmi3UInt64[], fmi3IntervalQualifier[]) {
  return refused(c, "fmi3GetIntervalFraction", kNoEvents);
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3Float64[]) {
  return refused(c, "fmi3GetShiftDecimal", kNoEvents);
}

fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t, fmi3UInt64[],
                                fmi3UInt64[]) {
  return refused(c, "fmi3GetShiftFraction", kNoEvents);
}

fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference[], size_t,
                                  const fmi3Float64[]) {
  return refused(c, "fmi3SetIntervalDecimal", kNoEvents);
}

fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference[], size_t,
                                   const fmi3UInt64[], const fmi3UInt64[]) {
  return refused(c, "fmi3SetIntervalFraction", kNoEvents);
}

fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference[], size_t,
                               const fmi3Float64[]) {
  return refused(c, "fmi3SetShiftDecimal", kNoEvents);
}

fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference[], size_t,
                                const fmi3UInt64[], const fmi3UInt64[]) {
  return refused(c, "fmi3SetShiftFraction", kNoEvents);
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c) {
  return refused(c, "fmi3EvaluateDiscreteStates", kNoEvents);
}

fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean*, fmi3Boolean*, fmi3Boolean*,
                                    fmi3Boolean*, fmi3Boolean*, fmi3Float64*) {
  return refused(c, "fmi3UpdateDiscreteStates", kNoEvents);
}

// Model Exchange: not this FMU's interface.
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c) {
  return refused(c, "fmi3EnterContinuousTimeMode", kCoSimulationOnly);
}
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean, fmi3Boolean*, fmi3Boolean*) {
  return refused(c, "fmi3CompletedIntegratorStep", kCoSimulationOnly);
}
fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64) {
  return refused(c, "fmi3SetTime", kCoSimulationOnly);
}
fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64[], size_t) {
  return refused(c, "fmi3SetContinuousStates", kCoSimulationOnly);
}
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64[], size_t) {
  return refused(c, "fmi3GetContinuousStateDerivatives", kCoSimulationOnly);
}
fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64[], size_t) {
  return refused(c, "fmi3GetEventIndicators", kCoSimulationOnly);
}
fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64[], size_t) {
  return refused(c, "fmi3GetContinuousStates", kCoSimulationOnly);
}
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64[], size_t) {
  return refused(c, "fmi3GetNominalsOfContinuousStates", kCoSimulationOnly);
}
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t*) {
  return refused(c, "fmi3GetNumberOfEventIndicators", kCoSimulationOnly);
}
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t*) {
  return refused(c, "fmi3GetNumberOfContinuousStates", kCoSimulationOnly);
}

fmi3Status fmi3EnterStepMode(fmi3Instance c) {
  return refused(c, "fmi3EnterStepMode",
                 "with eventModeUsed=false the instance enters Step Mode at "
                 "fmi3ExitInitializationMode, and never leaves it for Event Mode");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference[], size_t,
                                    const fmi3Int32[], fmi3Float64[], size_t) {
  return refused(c, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder=0");
}

fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean,
                      fmi3Boolean* eventHandlingNeeded, fmi3Boolean* terminateSimulation,
                      fmi3Boolean* earlyReturn, fmi3Float64* lastSuccessfulTime) {
  return guarded(c, "fmi3DoStep", [&](Component& i) {
    if (eventHandlingNeeded == nullptr || terminateSimulation == nullptr ||
        earlyReturn == nullptr || lastSuccessfulTime == nullptr)
      return i.refuse(
          "fmi3DoStep: NULL argument (eventHandlingNeeded, terminateSimulation, "
          "earlyReturn and lastSuccessfulTime must all point somewhere)");
    const Status status = i.doStep(currentCommunicationPoint, communicationStepSize);
    // No events, never early; after a failed integration (fmi3Discard) the FMU cannot go on,
    // and lastSuccessfulTime says how far its results stand.
    *eventHandlingNeeded = false;
    *earlyReturn = false;
    *terminateSimulation = i.terminated();
    *lastSuccessfulTime = i.lastSuccessfulTime();
    return status;
  });
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference, fmi3Float64) {
  return refused(c, "fmi3ActivateModelPartition", kCoSimulationOnly);
}

}  // extern "C"
