// An FMU instance driven through the FMI 2.0 functions the way a master drives it, for the FMU
// API tests: a logger that keeps the messages, value references by name, set/get/run helpers.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fmu/fmi2/fmi2_abi.h"
#include "fmu/variable_table.hpp"

namespace vh::test {

using vh::fmu::variables;

struct Log {
  std::vector<std::string> messages;
  std::string all() const {
    std::string text;
    for (const std::string& m : messages) text += m + "\n";
    return text;
  }
};

inline void logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
  static_cast<Log*>(env)->messages.push_back(std::string(category) + " [" + std::to_string(status) +
                                             "] " + message);
}

inline fmi2ValueReference vr(const std::string& name) {
  const auto& table = variables();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].name == name) return static_cast<fmi2ValueReference>(i);
  ADD_FAILURE() << "no variable " << name;
  return 0;
}

class Fmu {
 public:
  explicit Fmu(const char* name = "vh") {
    callbacks_ = new fmi2CallbackFunctions{logger, nullptr, nullptr, nullptr, &log};
    const std::string uri = std::string("file://") + VH_URDF_DIRECTORY;
    c = fmi2Instantiate(name, fmi2CoSimulation, vh::fmu::interfaceGuid().c_str(), uri.c_str(),
                        callbacks_, fmi2False, fmi2False);
  }
  ~Fmu() {
    fmi2FreeInstance(c);
    delete callbacks_;
  }
  Fmu(const Fmu&) = delete;
  Fmu& operator=(const Fmu&) = delete;

  // With reach_front, the hands' targets 2 m ahead at shoulder height (S1), set in
  // initialization mode from the calculated parameters.
  void initialize(bool reach_front = false) {
    ASSERT_EQ(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK) << log.all();
    ASSERT_EQ(fmi2EnterInitializationMode(c), fmi2OK) << log.all();
    if (reach_front) reachFront();
    ASSERT_EQ(fmi2ExitInitializationMode(c), fmi2OK) << log.all();
  }
  fmi2Status set(const std::string& name, double value) {
    const fmi2ValueReference r = vr(name);
    return fmi2SetReal(c, &r, 1, &value);
  }
  fmi2Status setInteger(const std::string& name, int value) {
    const fmi2ValueReference r = vr(name);
    return fmi2SetInteger(c, &r, 1, &value);
  }
  int getInteger(const std::string& name) {
    const fmi2ValueReference r = vr(name);
    int value = -1;
    EXPECT_EQ(fmi2GetInteger(c, &r, 1, &value), fmi2OK) << log.all();
    return value;
  }
  double get(const std::string& name) {
    const fmi2ValueReference r = vr(name);
    double value = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(fmi2GetReal(c, &r, 1, &value), fmi2OK) << log.all();
    return value;
  }
  void reachFront() {
    const double x = get("initial.com.x") + 2.0, z = get("model.shoulder_height");
    ASSERT_EQ(set("target.lhand.x", x), fmi2OK);
    ASSERT_EQ(set("target.rhand.x", x), fmi2OK);
    ASSERT_EQ(set("target.lhand.z", z), fmi2OK);
    ASSERT_EQ(set("target.rhand.z", z), fmi2OK);
  }
  // Every Real output now.
  std::vector<double> outputs() {
    std::vector<fmi2ValueReference> refs;
    for (std::size_t i = 0; i < variables().size(); ++i)
      if (variables()[i].causality == vh::fmu::Causality::kOutput &&
          variables()[i].type == vh::fmu::VariableType::kReal)
        refs.push_back(static_cast<fmi2ValueReference>(i));
    std::vector<double> values(refs.size());
    EXPECT_EQ(fmi2GetReal(c, refs.data(), refs.size(), values.data()), fmi2OK) << log.all();
    return values;
  }
  // A state's bytes (fmi2SerializeFMUstate).
  std::vector<fmi2Byte> serialize(fmi2FMUstate state) {
    size_t size = 0;
    EXPECT_EQ(fmi2SerializedFMUstateSize(c, state, &size), fmi2OK);
    std::vector<fmi2Byte> bytes(size);
    EXPECT_EQ(fmi2SerializeFMUstate(c, state, bytes.data(), size), fmi2OK);
    return bytes;
  }
  // Bytes as fmi2SerializeFMUstate ends them: a 64-bit FNV-1a checksum of the rest, little-endian
  // (for tests that damage a state behind the checksum's back).
  static void reseal(std::vector<fmi2Byte>& bytes) {
    const std::size_t n = bytes.size() - 8;
    std::uint64_t h = 14695981039346656037ull;
    for (std::size_t i = 0; i < n; ++i)
      h = (h ^ static_cast<std::uint8_t>(bytes[i])) * 1099511628211ull;
    for (int k = 0; k < 8; ++k) bytes[n + k] = static_cast<fmi2Byte>((h >> (8 * k)) & 0xff);
  }
  // Deserializes the bytes and sets the state; fmi2OK if both were accepted.
  fmi2Status restore(const std::vector<fmi2Byte>& bytes) {
    fmi2FMUstate copy = nullptr;
    fmi2Status status = fmi2DeSerializeFMUstate(c, bytes.data(), bytes.size(), &copy);
    if (status == fmi2OK) status = fmi2SetFMUstate(c, copy);
    if (copy != nullptr) fmi2FreeFMUstate(c, &copy);
    return status;
  }
  // Steps of h from the current time to t_end; the time and every output Real after each step.
  std::vector<double> run(double t_end, double h) {
    std::vector<double> trace;
    double t = 0.0;
    fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &t);
    const long steps = std::lround((t_end - t) / h);
    const double t0 = t;
    for (long k = 1; k <= steps; ++k) {
      EXPECT_EQ(fmi2DoStep(c, t, t0 + k * h - t, fmi2True), fmi2OK) << log.all();
      t = t0 + k * h;
      const std::vector<double> values = outputs();
      trace.push_back(t);
      trace.insert(trace.end(), values.begin(), values.end());
    }
    return trace;
  }
  bool logged(const std::string& a, const std::string& b = "") const {
    for (const std::string& m : log.messages)
      if (m.find(a) != std::string::npos && m.find(b) != std::string::npos) return true;
    return false;
  }

  Log log;
  fmi2Component c = nullptr;

 private:
  fmi2CallbackFunctions* callbacks_;
};

}  // namespace vh::test
