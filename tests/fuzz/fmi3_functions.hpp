// The FMI 3.0 functions the fuzzer calls, as a table of pointers: either the functions linked
// into the fuzzer (fmu/fmi3/fmi3_functions.cpp with the FMU's own code, so that the sanitizer
// build covers them) or those of a shared library loaded with dlopen (the packed FMU's binary).
#pragma once

#include <string>

#include "fmu/fmi3/fmi3_abi.h"

namespace vh::fuzz {

// Every function of FMI 3.0 (chapters 2, 3 and 4), without the prefix.
// clang-format off
#define VH_FUZZ_FMI3_FUNCTIONS(X) \
  X(GetVersion) \
  X(SetDebugLogging) \
  X(InstantiateModelExchange) \
  X(InstantiateCoSimulation) \
  X(InstantiateScheduledExecution) \
  X(FreeInstance) \
  X(EnterInitializationMode) \
  X(ExitInitializationMode) \
  X(EnterEventMode) \
  X(Terminate) \
  X(Reset) \
  X(GetFloat32) X(SetFloat32) \
  X(GetFloat64) X(SetFloat64) \
  X(GetInt8) X(SetInt8) \
  X(GetUInt8) X(SetUInt8) \
  X(GetInt16) X(SetInt16) \
  X(GetUInt16) X(SetUInt16) \
  X(GetInt32) X(SetInt32) \
  X(GetUInt32) X(SetUInt32) \
  X(GetInt64) X(SetInt64) \
  X(GetUInt64) X(SetUInt64) \
  X(GetBoolean) X(SetBoolean) \
  X(GetString) X(SetString) \
  X(GetBinary) X(SetBinary) \
  X(GetClock) X(SetClock) \
  X(GetNumberOfVariableDependencies) \
  X(GetVariableDependencies) \
  X(GetFMUState) \
  X(SetFMUState) \
  X(FreeFMUState) \
  X(SerializedFMUStateSize) \
  X(SerializeFMUState) \
  X(DeserializeFMUState) \
  X(GetDirectionalDerivative) \
  X(GetAdjointDerivative) \
  X(EnterConfigurationMode) \
  X(ExitConfigurationMode) \
  X(GetIntervalDecimal) \
  X(GetIntervalFraction) \
  X(GetShiftDecimal) \
  X(GetShiftFraction) \
  X(SetIntervalDecimal) \
  X(SetIntervalFraction) \
  X(SetShiftDecimal) \
  X(SetShiftFraction) \
  X(EvaluateDiscreteStates) \
  X(UpdateDiscreteStates) \
  X(EnterContinuousTimeMode) \
  X(CompletedIntegratorStep) \
  X(SetTime) \
  X(SetContinuousStates) \
  X(GetContinuousStateDerivatives) \
  X(GetEventIndicators) \
  X(GetContinuousStates) \
  X(GetNominalsOfContinuousStates) \
  X(GetNumberOfEventIndicators) \
  X(GetNumberOfContinuousStates) \
  X(EnterStepMode) \
  X(GetOutputDerivatives) \
  X(DoStep) \
  X(ActivateModelPartition)
// The types with a getter and a setter (fmi3Get<Name>, fmi3Set<Name>).
#define VH_FUZZ_FMI3_TYPES(X) \
  X(Float32) X(Float64) X(Int8) X(UInt8) X(Int16) X(UInt16) X(Int32) X(UInt32) X(Int64) \
  X(UInt64) X(Boolean) X(String) X(Binary)
// clang-format on

struct Fmi3Functions {
#define VH_FUZZ_POINTER(name) decltype(&::fmi3##name) name = nullptr;
  VH_FUZZ_FMI3_FUNCTIONS(VH_FUZZ_POINTER)
#undef VH_FUZZ_POINTER
};

// The functions compiled into this program.
Fmi3Functions linkedFunctions3();

// The functions of the shared library at `path` (dlopen, never closed). Throws
// std::runtime_error naming the library and the missing symbol.
Fmi3Functions loadedFunctions3(const std::string& path);

}  // namespace vh::fuzz
