// The FMI 2.0 functions the fuzzer calls, as a table of pointers: either the functions linked
// into the fuzzer (fmu/fmi2/fmi2_functions.cpp with the FMU's own code, so that the sanitizer build
// covers them) or those of a shared library loaded with dlopen (the packed FMU's binary, the
// product itself).
#pragma once

#include <string>

#include "fmu/fmi2/fmi2_abi.h"

namespace vh::fuzz {

// Every function of FMI 2.0 (chapters 2.1 and 4.2), without the prefix.
// clang-format off
#define VH_FUZZ_FMI2_FUNCTIONS(X) \
  X(GetTypesPlatform) \
  X(GetVersion) \
  X(SetDebugLogging) \
  X(Instantiate) \
  X(FreeInstance) \
  X(SetupExperiment) \
  X(EnterInitializationMode) \
  X(ExitInitializationMode) \
  X(Terminate) \
  X(Reset) \
  X(GetReal) \
  X(GetInteger) \
  X(GetBoolean) \
  X(GetString) \
  X(SetReal) \
  X(SetInteger) \
  X(SetBoolean) \
  X(SetString) \
  X(GetFMUstate) \
  X(SetFMUstate) \
  X(FreeFMUstate) \
  X(SerializedFMUstateSize) \
  X(SerializeFMUstate) \
  X(DeSerializeFMUstate) \
  X(GetDirectionalDerivative) \
  X(EnterEventMode) \
  X(NewDiscreteStates) \
  X(EnterContinuousTimeMode) \
  X(CompletedIntegratorStep) \
  X(SetTime) \
  X(SetContinuousStates) \
  X(GetDerivatives) \
  X(GetEventIndicators) \
  X(GetContinuousStates) \
  X(GetNominalsOfContinuousStates) \
  X(SetRealInputDerivatives) \
  X(GetRealOutputDerivatives) \
  X(DoStep) \
  X(CancelStep) \
  X(GetStatus) \
  X(GetRealStatus) \
  X(GetIntegerStatus) \
  X(GetBooleanStatus) \
  X(GetStringStatus)
// clang-format on

struct FmiFunctions {
#define VH_FUZZ_POINTER(name) decltype(&::fmi2##name) name = nullptr;
  VH_FUZZ_FMI2_FUNCTIONS(VH_FUZZ_POINTER)
#undef VH_FUZZ_POINTER
};

// The functions compiled into this program.
FmiFunctions linkedFunctions();

// The functions of the shared library at `path` (dlopen, never closed). Throws
// std::runtime_error naming the library and the missing symbol.
FmiFunctions loadedFunctions(const std::string& path);

}  // namespace vh::fuzz
