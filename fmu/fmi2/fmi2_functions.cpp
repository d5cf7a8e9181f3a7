// The exported FMI 2.0 functions of every FMU of this project: each checks its instance pointer,
// forwards to the shared core (fmu/core/component.hpp, and the unit this binary links: the body
// or the box) with FMI 2.0's names and types, and turns any exception into an error status with
// a logged message. Nothing else is exported (fmu/fmi2/exported_symbols.map).
#include <cstdint>
#include <cstring>
#include <exception>
#include <iterator>
#include <new>
#include <string>

#include "fmu/core/component.hpp"
#include "fmu/core/native_path.hpp"
#include "fmu/fmi2/fmi2_abi.h"

namespace {

using vh::fmu::Call;
using vh::fmu::Component;
using vh::fmu::Status;

static_assert(static_cast<int>(Status::kOK) == fmi2OK &&
                  static_cast<int>(Status::kWarning) == fmi2Warning &&
                  static_cast<int>(Status::kDiscard) == fmi2Discard &&
                  static_cast<int>(Status::kError) == fmi2Error &&
                  static_cast<int>(Status::kFatal) == fmi2Fatal,
              "the core's statuses are FMI 2.0's numbers");
static_assert(sizeof(fmi2ValueReference) == sizeof(vh::fmu::ValueReference));

fmi2Status fmi2(Status status) {
  return static_cast<fmi2Status>(status);
}

// The core's calls by their FMI 2.0 names (indexed by vh::fmu::Call).
constexpr const char* kCallNames[] = {
    "fmi2SetDebugLogging",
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
    "fmi2DoStep",
};
static_assert(std::size(kCallNames) == static_cast<std::size_t>(Call::kCount));
constexpr const char* kTypeNames[] = {"Real", "Integer", "Boolean", "String"};
// FMI 2.0: every element of an array (the body's q, v, tau, ...) is a scalar of its own.
constexpr vh::fmu::Dialect kDialect{kCallNames, kTypeNames, false};

// '%' doubled: FMI 2.0's logger is printf-like.
std::string percentEscaped(const std::string& message) {
  std::string escaped;
  for (char ch : message) {
    escaped += ch;
    if (ch == '%') escaped += '%';
  }
  return escaped;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// fmuResourceLocation is a URI; a local file one ("file:///path" or "file:/path") gives a path,
// percent-decoded (RFC 3986). Empty if it is one; else why not.
std::string resourceDirectory(const char* uri, std::string& directory) {
  if (uri == nullptr) return "fmuResourceLocation is NULL";
  std::string text = uri;
  if (text.rfind("file://", 0) == 0)
    text = text.substr(7);
  else if (text.rfind("file:", 0) == 0)
    text = text.substr(5);
  else
    return "fmuResourceLocation is not a file URI (file:///...)";
  if (text.empty() || text[0] != '/')
    return "fmuResourceLocation does not give an absolute path (file:///...)";
  std::string decoded;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      decoded += text[i];
      continue;
    }
    const int high = i + 2 < text.size() ? hexDigit(text[i + 1]) : -1;
    const int low = high >= 0 ? hexDigit(text[i + 2]) : -1;
    if (high < 0 || low < 0)
      return "fmuResourceLocation has a '%' at character " + std::to_string(i + 1) +
             " not followed by two hexadecimal digits";
    if (high == 0 && low == 0)
      return "fmuResourceLocation encodes a NUL character (%00), which no path can hold";
    decoded += static_cast<char>(high * 16 + low);
    i += 2;
  }
  directory = vh::fmu::withoutTrailingSeparators(vh::fmu::nativePathOfUriPath(decoded));
  if (!vh::fmu::isAbsoluteNativePath(directory))
    return "fmuResourceLocation does not give an absolute path (file:///...)";
  return "";
}

// An enum argument as the int a C caller passed: any int may arrive, and C++ gives a value
// outside the enumerators no meaning, so the bits are read, not the enum.
template <class Enum>
int enumBits(const Enum& value) {
  static_assert(sizeof(Enum) == sizeof(int), "FMI enums are ints");
  int bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

template <class Body>
fmi2Status guarded(fmi2Component c, const char* function, Body&& body) {
  if (c == nullptr) return fmi2Error;  // no instance, so no logger to say why
  Component& instance = *static_cast<Component*>(c);
  try {
    return fmi2(body(instance));
  } catch (const std::bad_alloc&) {
    instance.log(Status::kFatal, vh::fmu::LogCategory::kError,
                 std::string(function) + ": out of memory");
    return fmi2Fatal;
  } catch (const std::exception& e) {
    return fmi2(instance.refuse(std::string(function) + ": " + e.what()));
  } catch (...) {
    return fmi2(instance.refuse(std::string(function) + ": unexpected failure"));
  }
}

void logWithoutInstance(const fmi2CallbackFunctions* functions, fmi2String name,
                        const std::string& message) {
  if (functions == nullptr || functions->logger == nullptr) return;
  functions->logger(functions->componentEnvironment, name ? name : "", fmi2Error, "logStatusError",
                    percentEscaped(message).c_str());
}

// fmi2Instantiate's checks and the instance; throws only what building the instance throws.
fmi2Component instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                          fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                          fmi2Boolean loggingOn) {
  const std::string name = instanceName ? instanceName : "";
  if (name.empty()) {
    logWithoutInstance(functions, instanceName, "fmi2Instantiate: instanceName is empty");
    return nullptr;
  }
  if (enumBits(fmuType) != fmi2CoSimulation) {
    logWithoutInstance(functions, instanceName,
                       "fmi2Instantiate: fmuType = " + std::to_string(enumBits(fmuType)) +
                           ": this FMU is for co-simulation only (fmi2CoSimulation = 1)");
    return nullptr;
  }
  const std::string guid = vh::fmu::componentToken();
  if (fmuGUID == nullptr || guid != fmuGUID) {
    logWithoutInstance(functions, instanceName,
                       std::string("fmi2Instantiate: GUID '") + (fmuGUID ? fmuGUID : "NULL") +
                           "' does not match this binary's " + guid);
    return nullptr;
  }
  std::string directory;
  const std::string problem = resourceDirectory(fmuResourceLocation, directory);
  if (!problem.empty()) {
    logWithoutInstance(functions, instanceName,
                       "fmi2Instantiate: fmuResourceLocation '" +
                           std::string(fmuResourceLocation ? fmuResourceLocation : "NULL") +
                           "': " + problem);
    return nullptr;
  }
  const fmi2CallbackFunctions callbacks = *functions;  // the master's may not outlive this call
  vh::fmu::Logger logger;
  if (callbacks.logger != nullptr)
    logger = [callbacks, name](Status status, const char* category, const char* message) {
      callbacks.logger(callbacks.componentEnvironment, name.c_str(), fmi2(status), category,
                       percentEscaped(message).c_str());
    };
  Component* instance = vh::fmu::instantiateComponent(name, directory, std::move(logger),
                                                      loggingOn == fmi2True, kDialect);
  instance->logCalled("fmi2Instantiate");
  return instance;
}

// The status queries of FMI 2.0 (4.2.3), from what the core's last step left.
constexpr unsigned kAfterStep =
    vh::fmu::kStepComplete | vh::fmu::kStepFailed | vh::fmu::kTerminated;

Status notProvided(Component& i, const char* function, int kind, const char* provided) {
  // FMI 2.0, 4.2.3: a status the slave cannot give is answered with fmi2Discard.
  i.log(Status::kDiscard, vh::fmu::LogCategory::kWarning,
        std::string(function) + ": status kind " + std::to_string(kind) + " is not provided" +
            (provided[0] ? std::string(" (only ") + provided + ")" : std::string()));
  return Status::kDiscard;
}

Status getStatus(Component& i, int kind, fmi2Status* value) {
  if (!i.allowed("fmi2GetStatus", kAfterStep)) return Status::kError;
  if (value == nullptr) return i.refuse("fmi2GetStatus: value is NULL");
  if (kind != fmi2DoStepStatus) return notProvided(i, "fmi2GetStatus", kind, "fmi2DoStepStatus");
  *value = i.phase() == vh::fmu::kStepFailed ? fmi2Discard : fmi2OK;
  return Status::kOK;
}

Status getRealStatus(Component& i, int kind, fmi2Real* value) {
  if (!i.allowed("fmi2GetRealStatus", kAfterStep)) return Status::kError;
  if (value == nullptr) return i.refuse("fmi2GetRealStatus: value is NULL");
  if (kind != fmi2LastSuccessfulTime)
    return notProvided(i, "fmi2GetRealStatus", kind, "fmi2LastSuccessfulTime");
  *value = i.lastSuccessfulTime();
  return Status::kOK;
}

Status getBooleanStatus(Component& i, int kind, fmi2Boolean* value) {
  if (!i.allowed("fmi2GetBooleanStatus", kAfterStep)) return Status::kError;
  if (value == nullptr) return i.refuse("fmi2GetBooleanStatus: value is NULL");
  if (kind != fmi2Terminated) return notProvided(i, "fmi2GetBooleanStatus", kind, "fmi2Terminated");
  *value = i.terminated() ? fmi2True : fmi2False;
  return Status::kOK;
}

Status getIntegerStatus(Component& i, int kind, fmi2Integer* value) {
  if (!i.allowed("fmi2GetIntegerStatus", kAfterStep)) return Status::kError;
  if (value == nullptr) return i.refuse("fmi2GetIntegerStatus: value is NULL");
  return notProvided(i, "fmi2GetIntegerStatus", kind, "");
}

Status getStringStatus(Component& i, int kind, fmi2String* value) {
  if (!i.allowed("fmi2GetStringStatus", kAfterStep)) return Status::kError;
  if (value == nullptr) return i.refuse("fmi2GetStringStatus: value is NULL");
  return notProvided(i, "fmi2GetStringStatus", kind, "");  // fmi2PendingStatus: never pending
}

}  // namespace

extern "C" {

const char* fmi2GetTypesPlatform(void) {
  return "default";
}
const char* fmi2GetVersion(void) {
  return "2.0";
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation,
                              const fmi2CallbackFunctions* functions, fmi2Boolean,
                              fmi2Boolean loggingOn) {
  if (functions == nullptr) return nullptr;  // no logger to say why
  // No exception may cross the C interface: a master would abort.
  try {
    return instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, functions, loggingOn);
  } catch (const std::exception& e) {
    logWithoutInstance(functions, instanceName, std::string("fmi2Instantiate: ") + e.what());
  } catch (...) {
    logWithoutInstance(functions, instanceName, "fmi2Instantiate: unexpected failure");
  }
  return nullptr;
}

void fmi2FreeInstance(fmi2Component c) {
  if (c != nullptr) static_cast<Component*>(c)->logCalled("fmi2FreeInstance");
  delete static_cast<Component*>(c);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[]) {
  return guarded(c, "fmi2SetDebugLogging", [&](Component& i) {
    return i.setDebugLogging(loggingOn == fmi2True, nCategories, categories);
  });
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
  return guarded(c, "fmi2SetupExperiment", [&](Component& i) {
    return i.setupExperiment(toleranceDefined == fmi2True, tolerance, startTime,
                             stopTimeDefined == fmi2True, stopTime);
  });
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2EnterInitializationMode",
                 [](Component& i) { return i.enterInitializationMode(); });
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
  return guarded(c, "fmi2ExitInitializationMode",
                 [](Component& i) { return i.exitInitializationMode(); });
}

fmi2Status fmi2Terminate(fmi2Component c) {
  return guarded(c, "fmi2Terminate", [](Component& i) { return i.terminate(); });
}

fmi2Status fmi2Reset(fmi2Component c) {
  return guarded(c, "fmi2Reset", [](Component& i) { return i.reset(); });
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       fmi2Real value[]) {
  return guarded(c, "fmi2GetReal", [&](Component& i) { return i.getReal(vr, nvr, value, nvr); });
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Integer value[]) {
  return guarded(c, "fmi2GetInteger",
                 [&](Component& i) { return i.getInteger(vr, nvr, value, nvr); });
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          fmi2Boolean value[]) {
  return guarded(c, "fmi2GetBoolean",
                 [&](Component& i) { return i.getBoolean(vr, nvr, value, nvr); });
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         fmi2String value[]) {
  return guarded(c, "fmi2GetString",
                 [&](Component& i) { return i.getString(vr, nvr, value, nvr); });
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                       const fmi2Real value[]) {
  return guarded(c, "fmi2SetReal", [&](Component& i) { return i.setReal(vr, nvr, value, nvr); });
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[]) {
  return guarded(c, "fmi2SetInteger",
                 [&](Component& i) { return i.setInteger(vr, nvr, value, nvr); });
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[]) {
  return guarded(c, "fmi2SetBoolean",
                 [&](Component& i) { return i.setBoolean(vr, nvr, value, nvr); });
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                         const fmi2String value[]) {
  return guarded(c, "fmi2SetString",
                 [&](Component& i) { return i.setString(vr, nvr, value, nvr); });
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2GetFMUstate", [&](Component& i) { return i.getState(state); });
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate state) {
  return guarded(c, "fmi2SetFMUstate", [&](Component& i) { return i.setState(state); });
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* state) {
  return guarded(c, "fmi2FreeFMUstate", [&](Component& i) { return i.freeState(state); });
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate state, size_t* size) {
  return guarded(c, "fmi2SerializedFMUstateSize",
                 [&](Component& i) { return i.serializedStateSize(state, size); });
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate state, fmi2Byte serializedState[],
                                 size_t size) {
  return guarded(c, "fmi2SerializeFMUstate", [&](Component& i) {
    return i.serializeState(state, reinterpret_cast<std::uint8_t*>(serializedState), size);
  });
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate* state) {
  return guarded(c, "fmi2DeSerializeFMUstate", [&](Component& i) {
    return i.deserializeState(reinterpret_cast<const std::uint8_t*>(serializedState), size, state);
  });
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2ValueReference[], size_t, const fmi2Real[],
                                        fmi2Real[]) {
  return guarded(c, "fmi2GetDirectionalDerivative", [](Component& i) {
    return i.unsupported("fmi2GetDirectionalDerivative", "providesDirectionalDerivative=false");
  });
}

// Model exchange: not this FMU's type.
#define VH_MODEL_EXCHANGE_ONLY(name)                                              \
  return guarded(c, name, [](Component& i) {                                      \
    return i.unsupported(name, "this is a co-simulation FMU (no ModelExchange)"); \
  })

fmi2Status fmi2EnterEventMode(fmi2Component c) {
  VH_MODEL_EXCHANGE_ONLY("fmi2EnterEventMode");
}
fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo*) {
  VH_MODEL_EXCHANGE_ONLY("fmi2NewDiscreteStates");
}
fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c) {
  VH_MODEL_EXCHANGE_ONLY("fmi2EnterContinuousTimeMode");
}
fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean, fmi2Boolean*, fmi2Boolean*) {
  VH_MODEL_EXCHANGE_ONLY("fmi2CompletedIntegratorStep");
}
fmi2Status fmi2SetTime(fmi2Component c, fmi2Real) {
  VH_MODEL_EXCHANGE_ONLY("fmi2SetTime");
}
fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real[], size_t) {
  VH_MODEL_EXCHANGE_ONLY("fmi2SetContinuousStates");
}
fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real[], size_t) {
  VH_MODEL_EXCHANGE_ONLY("fmi2GetDerivatives");
}
fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real[], size_t) {
  VH_MODEL_EXCHANGE_ONLY("fmi2GetEventIndicators");
}
fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real[], size_t) {
  VH_MODEL_EXCHANGE_ONLY("fmi2GetContinuousStates");
}
fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real[], size_t) {
  VH_MODEL_EXCHANGE_ONLY("fmi2GetNominalsOfContinuousStates");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                       const fmi2Integer[], const fmi2Real[]) {
  return guarded(c, "fmi2SetRealInputDerivatives", [](Component& i) {
    return i.unsupported("fmi2SetRealInputDerivatives",
                         "canInterpolateInputs=false: inputs are held over each step");
  });
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference[], size_t,
                                        const fmi2Integer[], fmi2Real[]) {
  return guarded(c, "fmi2GetRealOutputDerivatives", [](Component& i) {
    return i.unsupported("fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=0");
  });
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint,
                      fmi2Real communicationStepSize, fmi2Boolean) {
  return guarded(c, "fmi2DoStep", [&](Component& i) {
    return i.doStep(currentCommunicationPoint, communicationStepSize);
  });
}

fmi2Status fmi2CancelStep(fmi2Component c) {
  return guarded(c, "fmi2CancelStep", [](Component& i) {
    return i.unsupported("fmi2CancelStep", "fmi2DoStep never returns fmi2Pending");
  });
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status* value) {
  return guarded(c, "fmi2GetStatus",
                 [&](Component& i) { return getStatus(i, enumBits(s), value); });
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real* value) {
  return guarded(c, "fmi2GetRealStatus",
                 [&](Component& i) { return getRealStatus(i, enumBits(s), value); });
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer* value) {
  return guarded(c, "fmi2GetIntegerStatus",
                 [&](Component& i) { return getIntegerStatus(i, enumBits(s), value); });
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean* value) {
  return guarded(c, "fmi2GetBooleanStatus",
                 [&](Component& i) { return getBooleanStatus(i, enumBits(s), value); });
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String* value) {
  return guarded(c, "fmi2GetStringStatus",
                 [&](Component& i) { return getStringStatus(i, enumBits(s), value); });
}

}  // extern "C"
