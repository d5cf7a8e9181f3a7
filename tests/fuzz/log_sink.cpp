#include "log_sink.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace vh::fuzz {

namespace {

constexpr std::size_t kLongest = 1 << 20;  // a message longer than 1 MB is not a message

// Where '%' is not part of "%%", or "" if the message is a format string without conversions.
std::string strayPercent(const char* message, std::size_t length) {
  for (std::size_t i = 0; i < length; ++i) {
    if (message[i] != '%') continue;
    if (i + 1 < length && message[i + 1] == '%') {
      ++i;
      continue;
    }
    return "'%" + std::string(i + 1 < length ? 1 : 0, message[i + 1]) + "' at offset " +
           std::to_string(i);
  }
  return "";
}

// One message, from either interface: counted and checked; printf_like: FMI 2.0's messages
// are format strings.
void record(LogSink& sink, int status, const char* category, const char* message,
            bool printf_like) {
  ++sink.messages;
  auto complain = [&](const std::string& what) {
    if (sink.malformed.size() < 8) sink.malformed.push_back(what);
  };
  if (category == nullptr) {
    complain("category is NULL");
  } else if (sink.categories != nullptr &&
             std::find(sink.categories->begin(), sink.categories->end(), category) ==
                 sink.categories->end()) {
    complain(std::string("category '") + category + "' is not declared");
  }
  if (message == nullptr) {
    complain("message is NULL");
    return;
  }
  const std::size_t length = strnlen(message, kLongest);
  if (length == kLongest) complain("message longer than 1 MB");
  const std::string stray = printf_like ? strayPercent(message, length) : "";
  if (!stray.empty())
    complain("message is not a format string without arguments: " + stray + " in \"" +
             std::string(message, std::min<std::size_t>(length, 200)) + "\"");
  if (status < 0 || status > (printf_like ? 5 : 4))
    complain("status " + std::to_string(status) + " is not a status of the interface");
  const std::string text(message, length);
  const std::string suffix = " called";
  if (text.size() > suffix.size() &&
      text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0 &&
      text.find(' ') == text.size() - suffix.size())
    sink.called.push_back(text.substr(0, text.size() - suffix.size()));
  if (sink.echo)
    std::printf("      log [%s] %d %s: %.*s\n", sink.label, status, category ? category : "(null)",
                static_cast<int>(std::min<std::size_t>(length, 2000)), message);
}

}  // namespace

void sinkLogger(fmi2ComponentEnvironment environment, fmi2String instance_name, fmi2Status status,
                fmi2String category, fmi2String message, ...) {
  LogSink& sink = *static_cast<LogSink*>(environment);
  if (instance_name == nullptr && sink.malformed.size() < 8)
    sink.malformed.push_back("instanceName is NULL");
  record(sink, static_cast<int>(status), category, message, true);
}

void sinkLogger3(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                 fmi3String message) {
  record(*static_cast<LogSink*>(environment), static_cast<int>(status), category, message, false);
}

}  // namespace vh::fuzz
