// The logger callbacks the fuzzer hands to fmi2Instantiate and fmi3InstantiateCoSimulation:
// they count the messages (every Error and Discard must come with one) and check each is well
// formed: non-NULL C strings, a category the model description declares, and (FMI 2.0, whose
// logger is printf-like) a message that is a valid format string without arguments (every '%'
// doubled). They keep the functions named in "<function> called" lines (logAll), each of which
// a call must log once.
#pragma once

#include <string>
#include <vector>

#include "fmu/fmi2/fmi2_abi.h"
#include "fmu/fmi3/fmi3_abi.h"

namespace vh::fuzz {

struct LogSink {
  const std::vector<std::string>* categories = nullptr;  // the declared log categories
  const char* label = "?";                               // the instance, in the trace
  bool echo = false;                                     // print every message (--verbose)
  long messages = 0;
  std::vector<std::string> malformed;  // what was wrong with a message, for the report
  std::vector<std::string> called;     // "<function> called" lines since the last check
};

// The fmi2CallbackLogger; componentEnvironment is the LogSink.
void sinkLogger(fmi2ComponentEnvironment environment, fmi2String instance_name, fmi2Status status,
                fmi2String category, fmi2String message, ...);
// The fmi3LogMessageCallback; instanceEnvironment is the LogSink.
void sinkLogger3(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                 fmi3String message);

}  // namespace vh::fuzz
