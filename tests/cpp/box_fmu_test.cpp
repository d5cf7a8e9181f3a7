// The Box FMU through its FMI 2.0 and FMI 3.0 functions (the shared glue linked in, with the
// box's unit): start in equilibrium, no box at mass 0, FMU states bit for bit, refused values,
// the state machine, and the checked-in model descriptions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fmu/box/box_variables.hpp"
#include "fmu/fmi2/fmi2_abi.h"
#include "fmu/fmi3/fmi3_abi.h"
#include "logged_once.hpp"

namespace vh::test {
namespace {

using vh::fmu::box::variables;

struct Log {
  std::vector<std::string> messages;
  std::string all() const {
    std::string text;
    for (const std::string& m : messages) text += m + "\n";
    return text;
  }
  std::string last() const { return messages.empty() ? "" : messages.back(); }
};

void logger(fmi2ComponentEnvironment env, fmi2String, fmi2Status status, fmi2String category,
            fmi2String message, ...) {
  static_cast<Log*>(env)->messages.push_back(std::string(category) + " [" + std::to_string(status) +
                                             "] " + message);
}

fmi2ValueReference vr(const std::string& name) {
  const auto& table = variables();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].name == name) return static_cast<fmi2ValueReference>(i);
  ADD_FAILURE() << "no variable " << name;
  return 0;
}

class Box2 {
 public:
  Box2() : callbacks_{logger, nullptr, nullptr, nullptr, &log} {
    c = fmi2Instantiate("box", fmi2CoSimulation, vh::fmu::box::interfaceGuid().c_str(),
                        "file:///tmp", &callbacks_, fmi2False, fmi2False);
  }
  ~Box2() { fmi2FreeInstance(c); }
  Box2(const Box2&) = delete;
  Box2& operator=(const Box2&) = delete;

  fmi2Status set(const std::string& name, double value) {
    const fmi2ValueReference r = vr(name);
    return fmi2SetReal(c, &r, 1, &value);
  }
  double get(const std::string& name) {
    const fmi2ValueReference r = vr(name);
    double value = std::nan("");
    EXPECT_EQ(fmi2GetReal(c, &r, 1, &value), fmi2OK) << log.all();
    return value;
  }
  // Every output, in table order.
  std::vector<double> outputs() {
    std::vector<fmi2ValueReference> refs;
    for (std::size_t i = 0; i < variables().size(); ++i)
      if (!variables()[i].settable()) refs.push_back(static_cast<fmi2ValueReference>(i));
    std::vector<double> values(refs.size());
    EXPECT_EQ(fmi2GetReal(c, refs.data(), refs.size(), values.data()), fmi2OK) << log.all();
    return values;
  }
  void initialize() {
    ASSERT_EQ(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK) << log.all();
    ASSERT_EQ(fmi2EnterInitializationMode(c), fmi2OK) << log.all();
    ASSERT_EQ(fmi2ExitInitializationMode(c), fmi2OK) << log.all();
  }
  void steps(int n, double h = 1e-3) {
    for (int k = 0; k < n; ++k, t += h)
      ASSERT_EQ(fmi2DoStep(c, t, h, fmi2True), fmi2OK) << log.all();
  }

  Log log;
  fmi2Component c = nullptr;
  double t = 0.0;

 private:
  fmi2CallbackFunctions callbacks_;
};

bool same(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// A hand that jumps 10 m between steps flings the box past what doubles hold: the step is
// discarded and the box stays where the last good step left it, so that what the master reads
// and a state it saves then are those results (a state holding the non-finite box could not be
// restored). The case the fuzzer found (FMI 3.0), through FMI 2.0.
TEST(BoxFmu, AFailedStepLeavesTheLastGoodResultsAndASavedStateRestores) {
  Box2 box;
  ASSERT_EQ(box.set("rhand.x", -9.999999999999998), fmi2OK);
  ASSERT_EQ(box.set("rhand.vy", -0.16585699955461905), fmi2OK);
  box.initialize();
  ASSERT_EQ(fmi2DoStep(box.c, 0.0, 0.01, fmi2True), fmi2OK) << box.log.all();
  ASSERT_EQ(fmi2DoStep(box.c, 0.01, 0.0012749663409200667, fmi2True), fmi2OK) << box.log.all();
  const char* const pose[] = {"box.x", "box.y", "box.z", "box.vx", "box.vy", "box.vz"};
  std::vector<double> good;
  for (const char* name : pose) good.push_back(box.get(name));
  ASSERT_EQ(box.set("rhand.x", -0.06669205506603526), fmi2OK);
  ASSERT_EQ(fmi2DoStep(box.c, 0.011274966340920067, 0.014414666600066267, fmi2True), fmi2Discard);
  EXPECT_NE(box.log.last().find("no longer finite"), std::string::npos) << box.log.last();
  const std::vector<double> after = box.outputs();
  for (std::size_t i = 0; i < after.size(); ++i) EXPECT_TRUE(std::isfinite(after[i])) << i;
  for (std::size_t i = 0; i < good.size(); ++i) EXPECT_EQ(box.get(pose[i]), good[i]) << pose[i];
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(box.c, &state), fmi2OK);
  EXPECT_EQ(fmi2SetFMUstate(box.c, state), fmi2OK) << box.log.all();
  EXPECT_TRUE(same(box.outputs(), after));
  fmi2FreeFMUstate(box.c, &state);
}

TEST(BoxFmu, HeldHandsCarryHalfTheWeightEachAndNothingMoves) {
  Box2 box;
  ASSERT_NE(box.c, nullptr) << box.log.all();
  box.initialize();
  const double half_weight = 5.0 * 9.81 / 2;
  EXPECT_NEAR(box.get("interaction.lhand.force.z"), -half_weight, 1e-9);
  box.steps(1000);
  for (const char* hand : {"lhand", "rhand"}) {
    const std::string f = std::string("interaction.") + hand + ".force.";
    EXPECT_NEAR(box.get(f + "z"), -half_weight, 1e-9) << hand;
    EXPECT_NEAR(box.get(f + "x"), 0.0, 1e-9);
    EXPECT_NEAR(box.get(std::string("interaction.") + hand + ".moment.y"), 0.0, 1e-9);
  }
  EXPECT_LT(std::fabs(box.get("box.vz")), 1e-12);
  EXPECT_NEAR(box.get("box.z"), 0.9 - box.get("box.sag"), 1e-12);
  EXPECT_NEAR(box.get("box.sag"), 5.0 * 9.81 / (2 * 5000), 1e-15);
  EXPECT_LT(std::fabs(box.get("energy.balance_error")), 1e-12);
  EXPECT_NEAR(box.get("energy.spring"), 2 * 0.5 * 5000 * std::pow(box.get("box.sag"), 2), 1e-12);
}

TEST(BoxFmu, MassZeroGivesExactlyZeroWrenches) {
  Box2 box;
  ASSERT_EQ(box.set("box.mass", 0.0), fmi2OK) << box.log.all();
  box.initialize();
  ASSERT_EQ(box.set("lhand.vx", 0.5), fmi2OK);
  box.steps(100);
  ASSERT_EQ(box.set("rhand.x", 0.6), fmi2OK);
  for (const char* hand : {"lhand", "rhand"})
    for (const char* part : {"force", "moment"})
      for (const char* axis : {"x", "y", "z"})
        EXPECT_EQ(box.get(std::string("interaction.") + hand + "." + part + "." + axis), 0.0);
}

TEST(BoxFmu, AStateSetBackRepeatsTheStepsBitForBit) {
  Box2 box;
  box.initialize();
  ASSERT_EQ(box.set("lhand.x", 0.31), fmi2OK);  // a step in one hand: the box rings
  box.steps(50);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(box.c, &state), fmi2OK) << box.log.all();
  const double t0 = box.t;
  box.steps(100);
  const std::vector<double> first = box.outputs();
  ASSERT_EQ(fmi2SetFMUstate(box.c, state), fmi2OK) << box.log.all();
  box.t = t0;
  box.steps(100);
  EXPECT_TRUE(same(box.outputs(), first));

  // Serialized, deserialized (into another instance too), set: the same again.
  size_t size = 0;
  ASSERT_EQ(fmi2SerializedFMUstateSize(box.c, state, &size), fmi2OK);
  std::vector<fmi2Byte> bytes(size);
  ASSERT_EQ(fmi2SerializeFMUstate(box.c, state, bytes.data(), size), fmi2OK);
  Box2 other;
  fmi2FMUstate copy = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(other.c, bytes.data(), size, &copy), fmi2OK) << other.log.all();
  ASSERT_EQ(fmi2SetFMUstate(other.c, copy), fmi2OK) << other.log.all();
  other.t = t0;
  other.steps(100);
  EXPECT_TRUE(same(other.outputs(), first));
  // A damaged copy is refused, and the instance keeps its state.
  bytes[size / 2] ^= 0x10;
  fmi2FMUstate damaged = nullptr;
  EXPECT_EQ(fmi2DeSerializeFMUstate(other.c, bytes.data(), size, &damaged), fmi2Error);
  EXPECT_NE(other.log.last().find("checksum"), std::string::npos) << other.log.last();
  EXPECT_TRUE(same(other.outputs(), first));
  fmi2FreeFMUstate(other.c, &copy);
  fmi2FreeFMUstate(box.c, &state);
}

TEST(BoxFmu, BadValuesAreRefusedByNameAndValueAndChangeNothing) {
  Box2 box;
  box.initialize();
  box.steps(10);
  const std::vector<double> before = box.outputs();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(box.set("lhand.x", nan), fmi2Error);
  EXPECT_NE(box.log.last().find("'lhand.x' = nan is not a finite number"), std::string::npos)
      << box.log.last();
  EXPECT_EQ(box.set("rhand.wz", -inf), fmi2Error);
  EXPECT_NE(box.log.last().find("'rhand.wz' = -inf"), std::string::npos) << box.log.last();
  EXPECT_EQ(box.set("lhand.z", 7.5), fmi2Error);
  EXPECT_NE(box.log.last().find("'lhand.z' = 7.5 is out of its range [-1, 5]"), std::string::npos)
      << box.log.last();
  // Several at once: one bad value refuses them all.
  const fmi2ValueReference refs[2] = {vr("lhand.x"), vr("lhand.y")};
  const double values[2] = {0.35, 1e9};
  EXPECT_EQ(fmi2SetReal(box.c, refs, 2, values), fmi2Error);
  EXPECT_EQ(box.get("lhand.x"), 0.3);
  // The grips' damping is tunable (it stores no energy), between steps too.
  EXPECT_EQ(box.set("grip.damping", 80.0), fmi2OK) << box.log.all();
  EXPECT_EQ(box.get("grip.damping"), 80.0);
  EXPECT_EQ(box.set("grip.damping", 50.0), fmi2OK);
  // Fixed parameters only before the end of initialization; outputs never.
  EXPECT_EQ(box.set("box.mass", 6.0), fmi2Error);
  EXPECT_NE(box.log.last().find("fixed parameter"), std::string::npos) << box.log.last();
  EXPECT_EQ(box.set("box.x", 1.0), fmi2Error);
  EXPECT_NE(box.log.last().find("'box.x' is an output"), std::string::npos) << box.log.last();
  // No variable of another type, no such reference.
  const fmi2ValueReference mass = vr("box.mass");
  int integer = 0;
  EXPECT_EQ(fmi2GetInteger(box.c, &mass, 1, &integer), fmi2Error);
  EXPECT_NE(box.log.last().find("'box.mass', a Real variable, not Integer"), std::string::npos);
  const fmi2ValueReference unknown = 4000;
  double x = 0;
  EXPECT_EQ(fmi2GetReal(box.c, &unknown, 1, &x), fmi2Error);
  EXPECT_TRUE(same(box.outputs(), before));
  box.steps(1);  // and the instance goes on
}

TEST(BoxFmu, ParametersAreRangeChecked) {
  Box2 box;
  EXPECT_EQ(box.set("box.mass", -1.0), fmi2Error);
  EXPECT_NE(box.log.last().find("'box.mass' = -1 is out of its range [0, 1e+02]"),
            std::string::npos)
      << box.log.last();
  EXPECT_EQ(box.set("grip.stiffness", 0.0), fmi2Error);
  EXPECT_NE(box.log.last().find("'grip.stiffness' = 0 is out of its range [1e+02, 1e+06]"),
            std::string::npos)
      << box.log.last();
  EXPECT_EQ(box.set("solver.max_substep", 1e-3), fmi2Error);
  // A light small box on stiff grips: its modes are faster than the shortest substep resolves.
  ASSERT_EQ(box.set("box.mass", 1e-3), fmi2OK);
  ASSERT_EQ(box.set("grip.stiffness", 1e6), fmi2OK);
  ASSERT_EQ(fmi2SetupExperiment(box.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(box.c), fmi2OK);
  EXPECT_EQ(fmi2ExitInitializationMode(box.c), fmi2Error);
  EXPECT_NE(box.log.last().find("box.mass = 0.001 kg"), std::string::npos) << box.log.last();
  EXPECT_NE(box.log.last().find("grip.stiffness = 1e+06"), std::string::npos) << box.log.last();
  // As the body: the error state, left by Reset.
  EXPECT_EQ(fmi2DoStep(box.c, 0.0, 1e-3, fmi2True), fmi2Error);
  ASSERT_EQ(fmi2Reset(box.c), fmi2OK);
  box.initialize();
  box.steps(1);
}

TEST(BoxFmu, ALightBoxGetsShorterSubstepsAndFollowsTheHands) {
  Box2 box;  // 0.1 kg, 5 cm cube: its turning modes need substeps far below 0.25 ms
  ASSERT_EQ(box.set("box.mass", 0.1), fmi2OK);
  for (const char* axis : {"box.size.x", "box.size.y", "box.size.z"})
    ASSERT_EQ(box.set(axis, 0.05), fmi2OK);
  box.initialize();
  ASSERT_EQ(box.set("lhand.vz", 0.2), fmi2OK);
  ASSERT_EQ(box.set("rhand.vz", 0.2), fmi2OK);
  for (int k = 0; k < 300; ++k) {  // the hands' positions as the held velocity takes them
    box.steps(1);
    ASSERT_EQ(box.set("lhand.z", 0.9 + 0.2 * box.t), fmi2OK);
    ASSERT_EQ(box.set("rhand.z", 0.9 + 0.2 * box.t), fmi2OK);
  }
  EXPECT_NEAR(box.get("box.vz"), 0.2, 1e-6);
  EXPECT_LT(std::fabs(box.get("energy.balance_error")), 1e-9);
}

TEST(BoxFmu, TheDampingTunedMidRunKeepsTheBalance) {
  Box2 box;
  box.initialize();
  ASSERT_EQ(box.set("lhand.x", 0.32), fmi2OK);  // a step in one hand: the box rings
  box.steps(100);
  ASSERT_EQ(box.set("grip.damping", 5.0), fmi2OK);
  ASSERT_EQ(box.set("grip.damping_rot", 0.1), fmi2OK);
  box.steps(100);
  ASSERT_EQ(box.set("grip.damping", 500.0), fmi2OK);
  box.steps(300);
  EXPECT_NEAR(box.get("energy.input_jump_work"), 0.5 * 5000 * 0.02 * 0.02, 1e-12);
  EXPECT_GT(box.get("energy.dissipated"), 0.5);
  // What we get: 8e-9 J of the 1 J the step put in (RK4's error with the damper at 500 N.s/m).
  EXPECT_LT(std::fabs(box.get("energy.balance_error")), 1e-7);
  // A damping rate the shortest substep cannot resolve (accepted: it is in its range) discards
  // the next step, naming it, as a failed integration: the results so far stand.
  ASSERT_EQ(box.set("grip.damping", 1e5), fmi2OK);
  ASSERT_EQ(box.set("grip.damping_rot", 1e4), fmi2OK);
  const double before = box.get("box.x");
  EXPECT_EQ(fmi2DoStep(box.c, box.t, 1e-3, fmi2True), fmi2Discard);
  EXPECT_NE(box.log.last().find("grip.damping_rot = 10000"), std::string::npos) << box.log.last();
  fmi2Boolean terminated = fmi2False;
  EXPECT_EQ(fmi2GetBooleanStatus(box.c, fmi2Terminated, &terminated), fmi2OK);
  EXPECT_EQ(terminated, fmi2True);
  EXPECT_EQ(box.get("box.x"), before);
}

TEST(BoxFmu, TheStateMachineRefusesOutOfOrderCalls) {
  Box2 box;
  EXPECT_EQ(fmi2DoStep(box.c, 0.0, 1e-3, fmi2True), fmi2Error);
  EXPECT_NE(box.log.last().find("illegal call: fmi2DoStep"), std::string::npos);
  double x = 0;
  const fmi2ValueReference r = vr("box.x");
  EXPECT_EQ(fmi2GetReal(box.c, &r, 1, &x), fmi2Error);
  box.initialize();
  EXPECT_EQ(fmi2DoStep(box.c, 0.5, 1e-3, fmi2True), fmi2Error);  // not the FMU's time
  EXPECT_EQ(fmi2DoStep(box.c, 0.0, -1.0, fmi2True), fmi2Error);
  box.steps(3);
  EXPECT_EQ(fmi2Terminate(box.c), fmi2OK);
  EXPECT_EQ(fmi2DoStep(box.c, box.t, 1e-3, fmi2True), fmi2Error);
  EXPECT_EQ(fmi2Reset(box.c), fmi2OK);
  box.t = 0;
  box.initialize();
  box.steps(2);
}

TEST(BoxFmu, AWrongGuidIsRefused) {
  Log log;
  fmi2CallbackFunctions callbacks{logger, nullptr, nullptr, nullptr, &log};
  EXPECT_EQ(fmi2Instantiate("box", fmi2CoSimulation, "{nope}", "file:///tmp", &callbacks, fmi2False,
                            fmi2False),
            nullptr);
  EXPECT_NE(log.last().find("GUID"), std::string::npos) << log.all();
}

void logger3(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
             fmi3String message) {
  static_cast<Log*>(env)->messages.push_back(std::string(category) + " [" + std::to_string(status) +
                                             "] " + message);
}

TEST(BoxFmu3, RunsAndRepeatsFromAState) {
  Log log;
  fmi3Instance c =
      fmi3InstantiateCoSimulation("box3", vh::fmu::box::interfaceGuid().c_str(), "/tmp/", false,
                                  false, false, false, nullptr, 0, &log, logger3, nullptr);
  ASSERT_NE(c, nullptr) << log.all();
  ASSERT_EQ(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), fmi3OK);
  ASSERT_EQ(fmi3ExitInitializationMode(c), fmi3OK) << log.all();
  const fmi3ValueReference force = vr("interaction.rhand.force.z");
  const fmi3ValueReference time = vh::fmu::box::timeReference();
  const fmi3ValueReference input = vr("rhand.vz");
  const double up = 0.1;
  ASSERT_EQ(fmi3SetFloat64(c, &input, 1, &up, 1), fmi3OK);
  fmi3Boolean event = false, terminate = false, early = false;
  double last = 0, t = 0;
  const auto steps = [&](int n) {
    for (int k = 0; k < n; ++k, t += 1e-3)
      ASSERT_EQ(fmi3DoStep(c, t, 1e-3, true, &event, &terminate, &early, &last), fmi3OK);
  };
  steps(20);
  fmi3FMUState state = nullptr;
  ASSERT_EQ(fmi3GetFMUState(c, &state), fmi3OK);
  const double t0 = t;
  steps(30);
  double first[2] = {0, 0};
  const fmi3ValueReference both[2] = {force, time};
  ASSERT_EQ(fmi3GetFloat64(c, both, 2, first, 2), fmi3OK) << log.all();
  EXPECT_NEAR(first[1], 0.05, 1e-12);
  ASSERT_EQ(fmi3SetFMUState(c, state), fmi3OK);
  t = t0;
  steps(30);
  double again[2] = {0, 0};
  ASSERT_EQ(fmi3GetFloat64(c, both, 2, again, 2), fmi3OK);
  EXPECT_EQ(std::memcmp(first, again, sizeof first), 0);
  EXPECT_EQ(fmi3GetFloat64(c, both, 2, again, 3), fmi3Error);  // nValues must be 2
  const double nan = std::nan("");
  EXPECT_EQ(fmi3SetFloat64(c, &input, 1, &nan, 1), fmi3Error);
  EXPECT_NE(log.last().find("fmi3SetFloat64: 'rhand.vz' = nan"), std::string::npos) << log.last();
  fmi3FreeFMUState(c, &state);
  fmi3FreeInstance(c);
}

TEST(BoxFmu, WithLoggingOnEveryCallLogsItsCallOnceInBothInterfaces) {
  const LifeCycleUnit box{vh::fmu::box::interfaceGuid(), "/tmp", vr("rhand.vz"), 0.1,
                          vr("interaction.rhand.force.z")};
  lifeCycleLogsEachCallOnce2(box);
  lifeCycleLogsEachCallOnce3(box);
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(BoxModelDescription, TheCheckedInFilesAreWhatTheTableGives) {
  EXPECT_EQ(fileText(VH_SOURCE_DIR "/modelDescription/box/modelDescription.xml"),
            vh::fmu::box::modelDescriptionXml(2))
      << "cmake --build build --target update_box_model_description";
  EXPECT_EQ(fileText(VH_SOURCE_DIR "/modelDescription/box/modelDescription-fmi3.xml"),
            vh::fmu::box::modelDescriptionXml(3))
      << "cmake --build build --target update_box_model_description";
}

}  // namespace
}  // namespace vh::test
