// A master's whole life cycle of an FMU with logging on, through FMI 2.0 or FMI 3.0: every
// call must log its "<function> called" line (logAll) exactly once. The units (the body, the
// box) differ only in their token, resources and variables, which the caller gives.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "fmu/fmi2/fmi2_abi.h"
#include "fmu/fmi3/fmi3_abi.h"

namespace vh::test {

// What the life cycle needs of a unit: how to instantiate it, a parameter or input to set in
// initialization mode and an output to read (Real / Float64 scalars).
struct LifeCycleUnit {
  std::string token;
  std::string resources;  // a directory (FMI 3.0's resourcePath; FMI 2.0 makes a file URI)
  std::uint32_t parameter = 0;
  double parameter_value = 0.0;
  std::uint32_t output = 0;
};

struct CalledLog {
  std::vector<std::string> messages;
};

inline void calledLogger2(fmi2ComponentEnvironment env, fmi2String, fmi2Status, fmi2String,
                          fmi2String message, ...) {
  static_cast<CalledLog*>(env)->messages.push_back(message);
}

inline void calledLogger3(fmi3InstanceEnvironment env, fmi3Status, fmi3String, fmi3String message) {
  static_cast<CalledLog*>(env)->messages.push_back(message);
}

// Runs one call (which returns its status, OK expected) and checks that the messages it logged
// hold "<function> called" exactly once.
template <class Call>
void expectCalledOnce(CalledLog& log, const std::string& function, Call call) {
  const std::size_t from = log.messages.size();
  EXPECT_EQ(static_cast<int>(call()), 0) << function << " did not return OK";
  int lines = 0;
  std::string logged;
  for (std::size_t k = from; k < log.messages.size(); ++k) {
    lines += log.messages[k] == function + " called";
    logged += "\n  " + log.messages[k];
  }
  EXPECT_EQ(lines, 1) << function << " logged:" << logged;
}

inline void lifeCycleLogsEachCallOnce2(const LifeCycleUnit& unit) {
  CalledLog log;
  const fmi2CallbackFunctions callbacks{calledLogger2, nullptr, nullptr, nullptr, &log};
  const std::string uri = "file://" + unit.resources;
  fmi2Component c = nullptr;
  auto once = [&](const char* function, auto call) { expectCalledOnce(log, function, call); };
  once("fmi2Instantiate", [&] {
    c = fmi2Instantiate("logged", fmi2CoSimulation, unit.token.c_str(), uri.c_str(), &callbacks,
                        fmi2False, fmi2True);
    return c != nullptr ? fmi2OK : fmi2Error;
  });
  ASSERT_NE(c, nullptr);
  const fmi2ValueReference none = 0;
  double value = 0.0;
  int integer = 0;
  fmi2String string = nullptr;
  once("fmi2SetDebugLogging", [&] { return fmi2SetDebugLogging(c, fmi2True, 0, nullptr); });
  once("fmi2SetupExperiment",
       [&] { return fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0); });
  once("fmi2EnterInitializationMode", [&] { return fmi2EnterInitializationMode(c); });
  once("fmi2SetReal", [&] { return fmi2SetReal(c, &unit.parameter, 1, &unit.parameter_value); });
  once("fmi2ExitInitializationMode", [&] { return fmi2ExitInitializationMode(c); });
  double t = 0.0;
  for (int k = 0; k < 3; ++k, t += 0.01)
    once("fmi2DoStep", [&] { return fmi2DoStep(c, t, 0.01, fmi2True); });
  once("fmi2GetReal", [&] { return fmi2GetReal(c, &unit.output, 1, &value); });
  once("fmi2GetInteger", [&] { return fmi2GetInteger(c, &none, 0, &integer); });
  once("fmi2GetBoolean", [&] { return fmi2GetBoolean(c, &none, 0, &integer); });
  once("fmi2GetString", [&] { return fmi2GetString(c, &none, 0, &string); });
  once("fmi2SetInteger", [&] { return fmi2SetInteger(c, &none, 0, &integer); });
  once("fmi2SetBoolean", [&] { return fmi2SetBoolean(c, &none, 0, &integer); });
  once("fmi2SetString", [&] { return fmi2SetString(c, &none, 0, &string); });
  once("fmi2GetRealStatus", [&] { return fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &value); });
  fmi2FMUstate state = nullptr, copy = nullptr;
  size_t size = 0;
  once("fmi2GetFMUstate", [&] { return fmi2GetFMUstate(c, &state); });
  once("fmi2SerializedFMUstateSize", [&] { return fmi2SerializedFMUstateSize(c, state, &size); });
  std::vector<fmi2Byte> bytes(size);
  once("fmi2SerializeFMUstate",
       [&] { return fmi2SerializeFMUstate(c, state, bytes.data(), size); });
  once("fmi2DeSerializeFMUstate",
       [&] { return fmi2DeSerializeFMUstate(c, bytes.data(), size, &copy); });
  once("fmi2SetFMUstate", [&] { return fmi2SetFMUstate(c, copy); });
  once("fmi2FreeFMUstate", [&] { return fmi2FreeFMUstate(c, &copy); });
  once("fmi2FreeFMUstate", [&] { return fmi2FreeFMUstate(c, &state); });
  once("fmi2Terminate", [&] { return fmi2Terminate(c); });
  once("fmi2Reset", [&] { return fmi2Reset(c); });
  once("fmi2FreeInstance", [&] {
    fmi2FreeInstance(c);
    return fmi2OK;
  });
}

inline void lifeCycleLogsEachCallOnce3(const LifeCycleUnit& unit) {
  CalledLog log;
  const std::string path = unit.resources + "/";
  fmi3Instance c = nullptr;
  auto once = [&](const char* function, auto call) { expectCalledOnce(log, function, call); };
  once("fmi3InstantiateCoSimulation", [&] {
    c = fmi3InstantiateCoSimulation("logged", unit.token.c_str(), path.c_str(), false, true, false,
                                    false, nullptr, 0, &log, calledLogger3, nullptr);
    return c != nullptr ? fmi3OK : fmi3Error;
  });
  ASSERT_NE(c, nullptr);
  const fmi3ValueReference none = 0;
  double value = 0.0;
  int integer = 0;
  bool boolean = false;
  fmi3String string = nullptr;
  once("fmi3SetDebugLogging", [&] { return fmi3SetDebugLogging(c, true, 0, nullptr); });
  once("fmi3EnterInitializationMode",
       [&] { return fmi3EnterInitializationMode(c, false, 0, 0, false, 0); });
  once("fmi3SetFloat64",
       [&] { return fmi3SetFloat64(c, &unit.parameter, 1, &unit.parameter_value, 1); });
  once("fmi3ExitInitializationMode", [&] { return fmi3ExitInitializationMode(c); });
  double t = 0.0, last = -1.0;
  bool event = true, terminate = true, early = true;
  for (int k = 0; k < 3; ++k, t += 0.01)
    once("fmi3DoStep",
         [&] { return fmi3DoStep(c, t, 0.01, true, &event, &terminate, &early, &last); });
  once("fmi3GetFloat64", [&] { return fmi3GetFloat64(c, &unit.output, 1, &value, 1); });
  once("fmi3GetInt32", [&] { return fmi3GetInt32(c, &none, 0, &integer, 0); });
  once("fmi3GetBoolean", [&] { return fmi3GetBoolean(c, &none, 0, &boolean, 0); });
  once("fmi3GetString", [&] { return fmi3GetString(c, &none, 0, &string, 0); });
  once("fmi3SetInt32", [&] { return fmi3SetInt32(c, &none, 0, &integer, 0); });
  once("fmi3SetBoolean", [&] { return fmi3SetBoolean(c, &none, 0, &boolean, 0); });
  once("fmi3SetString", [&] { return fmi3SetString(c, &none, 0, &string, 0); });
  fmi3FMUState state = nullptr, copy = nullptr;
  size_t size = 0;
  once("fmi3GetFMUState", [&] { return fmi3GetFMUState(c, &state); });
  once("fmi3SerializedFMUStateSize", [&] { return fmi3SerializedFMUStateSize(c, state, &size); });
  std::vector<fmi3Byte> bytes(size);
  once("fmi3SerializeFMUState",
       [&] { return fmi3SerializeFMUState(c, state, bytes.data(), size); });
  once("fmi3DeserializeFMUState",
       [&] { return fmi3DeserializeFMUState(c, bytes.data(), size, &copy); });
  once("fmi3SetFMUState", [&] { return fmi3SetFMUState(c, copy); });
  once("fmi3FreeFMUState", [&] { return fmi3FreeFMUState(c, &copy); });
  once("fmi3FreeFMUState", [&] { return fmi3FreeFMUState(c, &state); });
  once("fmi3Terminate", [&] { return fmi3Terminate(c); });
  once("fmi3Reset", [&] { return fmi3Reset(c); });
  once("fmi3FreeInstance", [&] {
    fmi3FreeInstance(c);
    return fmi3OK;
  });
}

}  // namespace vh::test
