// An FMU instance driven through the FMI 3.0 functions the way a master drives it, for the
// FMI 3.0 API tests: a logger that keeps the messages, value references by FMI 3.0 name.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fmu/fmi3/fmi3_abi.h"
#include "fmu/variable_table.hpp"

namespace vh::test {

struct Log3 {
  std::vector<std::string> messages;
  std::string all() const {
    std::string text;
    for (const std::string& m : messages) text += m + "\n";
    return text;
  }
};

inline void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                    fmi3String message) {
  static_cast<Log3*>(env)->messages.push_back(std::string(category) + " [" +
                                              std::to_string(status) + "] " + message);
}

// FMI 3.0's value reference of a variable or array (an array's is its first element's).
inline fmi3ValueReference vr3(const std::string& name) {
  const auto& table = vh::fmu::variables();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].array_length > 0 && vh::fmu::fmi3Name(table[i]) == name)
      return static_cast<fmi3ValueReference>(i);
  ADD_FAILURE() << "no FMI 3.0 variable " << name;
  return 0;
}

inline std::string resources3() {
  return std::string(VH_URDF_DIRECTORY) + "/";
}

class Fmu3 {
 public:
  explicit Fmu3(const char* name = "vh3") {
    c = fmi3InstantiateCoSimulation(name, vh::fmu::interfaceGuid().c_str(), resources3().c_str(),
                                    false, false, false, false, nullptr, 0, &log, logger3, nullptr);
  }
  ~Fmu3() { fmi3FreeInstance(c); }
  Fmu3(const Fmu3&) = delete;
  Fmu3& operator=(const Fmu3&) = delete;

  void initialize(bool reach_front = false) {
    ASSERT_EQ(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), fmi3OK) << log.all();
    if (reach_front) {
      const double x = get("initial.com.x") + 2.0, z = get("model.shoulder_height");
      for (const char* name : {"target.lhand.x", "target.rhand.x"}) ASSERT_EQ(set(name, x), fmi3OK);
      for (const char* name : {"target.lhand.z", "target.rhand.z"}) ASSERT_EQ(set(name, z), fmi3OK);
    }
    ASSERT_EQ(fmi3ExitInitializationMode(c), fmi3OK) << log.all();
  }
  fmi3Status set(const std::string& name, double value) {
    const fmi3ValueReference r = vr3(name);
    return fmi3SetFloat64(c, &r, 1, &value, 1);
  }
  double get(const std::string& name) {
    const fmi3ValueReference r = vr3(name);
    double value = -1.0;
    EXPECT_EQ(fmi3GetFloat64(c, &r, 1, &value, 1), fmi3OK) << log.all();
    return value;
  }
  std::vector<double> getArray(const std::string& name, std::size_t n) {
    const fmi3ValueReference r = vr3(name);
    std::vector<double> values(n);
    EXPECT_EQ(fmi3GetFloat64(c, &r, 1, values.data(), n), fmi3OK) << log.all();
    return values;
  }
  bool logged(const std::string& a, const std::string& b = "") const {
    for (const std::string& m : log.messages)
      if (m.find(a) != std::string::npos && m.find(b) != std::string::npos) return true;
    return false;
  }

  Log3 log;
  fmi3Instance c = nullptr;
};

}  // namespace vh::test
