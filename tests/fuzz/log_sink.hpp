// The logger callback the fuzzer hands to fmi2Instantiate: it counts the messages (every
// fmi2Error and fmi2Discard must come with one) and checks each is well formed: non-NULL C
// strings, a category the model description declares, and a message that is a valid format
// string without arguments (every '%' doubled), as a printf-style logger would read it.
#pragma once

#include <string>
#include <vector>

#include "fmu/fmi2/fmi2_abi.h"

namespace vh::fuzz {

struct LogSink {
  const std::vector<std::string>* categories = nullptr;  // the declared log categories
  const char* label = "?";                               // the instance, in the trace
  bool echo = false;                                     // print every message (--verbose)
  long messages = 0;
  std::vector<std::string> malformed;  // what was wrong with a message, for the report
};

// The fmi2CallbackLogger; componentEnvironment is the LogSink.
void sinkLogger(fmi2ComponentEnvironment environment, fmi2String instance_name, fmi2Status status,
                fmi2String category, fmi2String message, ...);

}  // namespace vh::fuzz
