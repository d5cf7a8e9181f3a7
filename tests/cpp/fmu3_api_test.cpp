// The FMI 3.0 layer over the same core: arrays in one call, the nValues rule, fmi3DoStep's out
// arguments, the refusals with their messages, FMU states shared with FMI 2.0, and the same
// numbers as the FMI 2.0 layer.
#include <cmath>
#include <limits>

#include "fmu3_fixture.hpp"
#include "fmu_fixture.hpp"
#include "logged_once.hpp"

namespace vh::test {
namespace {

using vh::fmu::Causality;
using vh::fmu::VariableType;

// Every Real output through FMI 3.0, arrays whole: the FMI 2.0 order of the scalars.
std::vector<double> outputs3(Fmu3& fmu) {
  std::vector<fmi3ValueReference> refs;
  std::size_t count = 0;
  const auto& table = variables();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (table[i].causality == Causality::kOutput && table[i].type == VariableType::kReal &&
        table[i].array_length > 0) {
      refs.push_back(static_cast<fmi3ValueReference>(i));
      count += table[i].array_length;
    }
  std::vector<double> values(count);
  EXPECT_EQ(fmi3GetFloat64(fmu.c, refs.data(), refs.size(), values.data(), count), fmi3OK)
      << fmu.log.all();
  return values;
}

TEST(Fmu3Api, WithLoggingOnEveryCallLogsItsCallOnce) {
  lifeCycleLogsEachCallOnce3(
      {vh::fmu::interfaceGuid(), VH_URDF_DIRECTORY, vr3("com.kp"), 1100.0, vr3("energy.U_com")});
}

// The types without variables follow the state machine as those with: a getter in Instantiated
// is refused even without references (it returned fmi3OK, unlike fmi3GetFloat64).
TEST(Fmu3Api, AccessorsOfTypesWithoutVariablesCheckTheState) {
  Fmu3 fmu;
  float value = 0.0f;
  EXPECT_EQ(fmi3GetFloat64(fmu.c, nullptr, 0, nullptr, 0), fmi3Error);
  EXPECT_EQ(fmi3GetFloat32(fmu.c, nullptr, 0, &value, 0), fmi3Error) << fmu.log.all();
  EXPECT_TRUE(fmu.logged("illegal call: fmi3GetFloat32")) << fmu.log.all();
  EXPECT_EQ(fmi3SetFloat32(fmu.c, nullptr, 0, &value, 0), fmi3OK) << fmu.log.all();
  fmu.initialize();
  EXPECT_EQ(fmi3GetFloat32(fmu.c, nullptr, 0, &value, 0), fmi3OK) << fmu.log.all();
  EXPECT_EQ(fmi3Terminate(fmu.c), fmi3OK);
  EXPECT_EQ(fmi3SetUInt64(fmu.c, nullptr, 0, nullptr, 0), fmi3Error) << fmu.log.all();
}

TEST(Fmu3Api, SameOutputsAsFmi2BitForBitWithArraysInOneCall) {
  Fmu fmu2;
  Fmu3 fmu3;
  fmu2.initialize(true);
  fmu3.initialize(true);
  double t = 0.0;
  for (int k = 1; k <= 30; ++k) {
    const double h = 0.01;
    ASSERT_EQ(fmi2DoStep(fmu2.c, t, h, fmi2True), fmi2OK) << fmu2.log.all();
    fmi3Boolean event = true, terminate = true, early = true;
    double last = -1.0;
    ASSERT_EQ(fmi3DoStep(fmu3.c, t, h, true, &event, &terminate, &early, &last), fmi3OK)
        << fmu3.log.all();
    t += h;
    EXPECT_FALSE(event);
    EXPECT_FALSE(terminate);
    EXPECT_FALSE(early);
    EXPECT_EQ(last, t);
    ASSERT_EQ(outputs3(fmu3), fmu2.outputs()) << "t = " << t;
  }
  // tau as one Float64 array is the 39 FMI 2.0 scalars.
  const std::vector<double> tau = fmu3.getArray("tau", 39);
  for (int j = 0; j < 39; ++j) EXPECT_EQ(tau[j], fmu2.get("tau[" + std::to_string(j + 1) + "]"));
  EXPECT_EQ(fmu3.getArray("q", 46).size(), 46u);
  EXPECT_EQ(fmu3.getArray("contact.fn", 8)[0], fmu2.get("contact.fn[1]"));
}

TEST(Fmu3Api, WrongNValuesAndInnerElementsAreRefusedWithAMessage) {
  Fmu3 fmu;
  fmu.initialize();
  const fmi3ValueReference tau = vr3("tau");
  std::vector<double> values(40, 0.0);
  EXPECT_EQ(fmi3GetFloat64(fmu.c, &tau, 1, values.data(), 38), fmi3Error);
  EXPECT_TRUE(fmu.logged("fmi3GetFloat64: nValues = 38", "hold 39 value(s)")) << fmu.log.all();
  EXPECT_EQ(fmi3GetFloat64(fmu.c, &tau, 1, values.data(), 40), fmi3Error);
  const fmi3ValueReference inner = tau + 1;  // tau[2] in FMI 2.0: no FMI 3.0 variable
  EXPECT_EQ(fmi3GetFloat64(fmu.c, &inner, 1, values.data(), 1), fmi3Error);
  EXPECT_TRUE(fmu.logged("does not exist: it falls inside the array 'tau'")) << fmu.log.all();
  const fmi3ValueReference missing = 100000;
  EXPECT_EQ(fmi3GetFloat64(fmu.c, &missing, 1, values.data(), 1), fmi3Error);
  EXPECT_TRUE(fmu.logged("value reference 100000", "does not exist")) << fmu.log.all();
  // Setting an output array: refused by its FMI 3.0 name.
  EXPECT_EQ(fmi3SetFloat64(fmu.c, &tau, 1, values.data(), 39), fmi3Error);
  EXPECT_TRUE(fmu.logged("fmi3SetFloat64: 'tau' = 0 refused", "an output")) << fmu.log.all();
  const fmi3ValueReference mass = vr3("model.mass");
  fmi3Int32 integer = 0;
  EXPECT_EQ(fmi3GetInt32(fmu.c, &mass, 1, &integer, 1), fmi3Error);
  EXPECT_TRUE(fmu.logged("'model.mass', a Float64 variable, not Int32")) << fmu.log.all();
  EXPECT_EQ(fmu.get("model.mass"), fmu.get("model.mass"));  // still answers
}

TEST(Fmu3Api, BadValuesAndCallsOutOfSequenceGetErrorsWithMessages) {
  Fmu3 fmu;
  ASSERT_NE(fmu.c, nullptr) << fmu.log.all();
  fmi3Boolean event, terminate, early;
  double last;
  EXPECT_EQ(fmi3DoStep(fmu.c, 0.0, 0.01, true, &event, &terminate, &early, &last), fmi3Error);
  EXPECT_TRUE(fmu.logged("illegal call: fmi3DoStep is not allowed in state 'instantiated'"))
      << fmu.log.all();
  EXPECT_EQ(fmu.set("domain.radius", std::numeric_limits<double>::quiet_NaN()), fmi3Error);
  EXPECT_TRUE(fmu.logged("fmi3SetFloat64: 'domain.radius' = nan is not a finite number"))
      << fmu.log.all();
  EXPECT_EQ(fmu.set("domain.radius", 2.0), fmi3Error);
  EXPECT_TRUE(fmu.logged("'domain.radius' = 2 is out of its range [0.005, 0.5]")) << fmu.log.all();
  fmu.initialize();
  EXPECT_EQ(fmu.set("control.period", 0.02), fmi3Error);
  EXPECT_TRUE(fmu.logged("a fixed parameter: it can only be set before fmi3ExitInitializationMode"))
      << fmu.log.all();
  EXPECT_EQ(fmi3DoStep(fmu.c, 0.0, 0.01, true, nullptr, &terminate, &early, &last), fmi3Error);
  EXPECT_EQ(fmi3DoStep(fmu.c, 0.5, 0.01, true, &event, &terminate, &early, &last), fmi3Error);
  EXPECT_TRUE(fmu.logged("fmi3DoStep: currentCommunicationPoint = 0.5")) << fmu.log.all();
  EXPECT_EQ(fmi3DoStep(fmu.c, 0.0, 0.01, true, &event, &terminate, &early, &last), fmi3OK);
  EXPECT_EQ(fmi3Terminate(fmu.c), fmi3OK);
  EXPECT_EQ(fmi3Reset(fmu.c), fmi3OK);
  EXPECT_EQ(fmi3DoStep(nullptr, 0.0, 0.01, true, &event, &terminate, &early, &last), fmi3Error);
}

TEST(Fmu3Api, FunctionsThatDoNotApplyAreRefusedWithAReason) {
  Fmu3 fmu;
  fmu.initialize();
  EXPECT_EQ(fmi3EnterEventMode(fmu.c), fmi3Error);
  EXPECT_EQ(fmi3EnterStepMode(fmu.c), fmi3Error);
  EXPECT_EQ(fmi3EnterConfigurationMode(fmu.c), fmi3Error);
  EXPECT_EQ(fmi3UpdateDiscreteStates(fmu.c, nullptr, nullptr, nullptr, nullptr, nullptr, nullptr),
            fmi3Error);
  EXPECT_EQ(fmi3SetTime(fmu.c, 0.0), fmi3Error);
  EXPECT_EQ(fmi3GetDirectionalDerivative(fmu.c, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0),
            fmi3Error);
  const fmi3ValueReference r = 0;
  float f = 0;
  EXPECT_EQ(fmi3GetFloat32(fmu.c, &r, 1, &f, 1), fmi3Error);
  EXPECT_EQ(fmi3GetFloat32(fmu.c, &r, 0, &f, 0), fmi3OK);  // nothing asked
  for (const char* reason :
       {"fmi3EnterEventMode is not supported: this FMU has no events",
        "fmi3EnterStepMode is not supported", "fmi3EnterConfigurationMode is not supported",
        "fmi3UpdateDiscreteStates is not supported",
        "fmi3SetTime is not supported: this is a "
        "co-simulation FMU",
        "fmi3GetDirectionalDerivative is not supported", "this FMU has none"})
    EXPECT_TRUE(fmu.logged(reason)) << reason << "\n" << fmu.log.all();
  Log3 log;
  EXPECT_EQ(fmi3InstantiateModelExchange("me", "", "", false, false, &log, logger3), nullptr);
  EXPECT_EQ(
      fmi3InstantiateCoSimulation("ev", vh::fmu::interfaceGuid().c_str(), resources3().c_str(),
                                  false, false, true, false, nullptr, 0, &log, logger3, nullptr),
      nullptr);
  EXPECT_EQ(fmi3InstantiateCoSimulation("tok", "{bad}", resources3().c_str(), false, false, false,
                                        false, nullptr, 0, &log, logger3, nullptr),
            nullptr);
  EXPECT_NE(log.all().find("eventModeUsed = true refused"), std::string::npos) << log.all();
  EXPECT_NE(log.all().find("instantiationToken '{bad}' does not match"), std::string::npos);
}

TEST(Fmu3Api, FailedIntegrationTerminatesWithTheLastSuccessfulTime) {
  Fmu3 fmu;
  const fmi3ValueReference steps = vr3("solver.max_steps"), constraint = vr3("constraint.enabled");
  const fmi3Int32 fewest = 200;
  const fmi3Boolean off = false;
  ASSERT_EQ(fmi3SetInt32(fmu.c, &steps, 1, &fewest, 1), fmi3OK);
  ASSERT_EQ(fmi3SetBoolean(fmu.c, &constraint, 1, &off, 1), fmi3OK);
  fmu.initialize(true);
  fmi3Status status = fmi3OK;
  double t = 0.0, last = -1.0;
  fmi3Boolean event = true, terminate = false, early = true;
  while (status == fmi3OK && t < 5.0) {
    status = fmi3DoStep(fmu.c, t, 0.1, true, &event, &terminate, &early, &last);
    if (status == fmi3OK) t += 0.1;
  }
  EXPECT_EQ(status, fmi3Discard) << fmu.log.all();
  EXPECT_TRUE(terminate);
  EXPECT_FALSE(event);
  EXPECT_FALSE(early);
  EXPECT_GE(last, t);
  EXPECT_LT(last, t + 0.1);
  EXPECT_TRUE(fmu.logged("integration failed", "solver.max_steps = 200")) << fmu.log.all();
  EXPECT_EQ(fmi3DoStep(fmu.c, last, 0.01, true, &event, &terminate, &early, &last), fmi3Error);
  EXPECT_EQ(fmi3Terminate(fmu.c), fmi3OK);
}

// One byte format for both versions: a state serialized through FMI 2.0 continues through
// FMI 3.0 (and back) with the same numbers.
TEST(Fmu3Api, StatesAreSharedWithFmi2) {
  Fmu fmu2;
  fmu2.initialize(true);
  fmu2.run(0.104, 0.004);
  fmi2FMUstate state2 = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(fmu2.c, &state2), fmi2OK);
  const std::vector<fmi2Byte> bytes = fmu2.serialize(state2);
  fmi2FreeFMUstate(fmu2.c, &state2);
  const std::vector<double> expected = fmu2.run(0.2, 0.004);

  Fmu3 fmu3;
  fmi3FMUState state3 = nullptr;
  ASSERT_EQ(fmi3DeserializeFMUState(fmu3.c, reinterpret_cast<const fmi3Byte*>(bytes.data()),
                                    bytes.size(), &state3),
            fmi3OK)
      << fmu3.log.all();
  ASSERT_EQ(fmi3SetFMUState(fmu3.c, state3), fmi3OK) << fmu3.log.all();
  // The steps from the restored time as FMI 2.0's run takes them (from its last successful
  // time, read here as FMI 3.0's independent variable).
  const fmi3ValueReference time = static_cast<fmi3ValueReference>(vh::fmu::timeReference());
  double t0 = -1.0;
  ASSERT_EQ(fmi3GetFloat64(fmu3.c, &time, 1, &t0, 1), fmi3OK) << fmu3.log.all();
  EXPECT_NEAR(t0, 0.104, 1e-12);
  std::vector<double> trace;
  double t = t0;
  fmi3Boolean event, terminate, early;
  double last;
  for (int k = 1; k <= 24; ++k) {
    const double next = t0 + k * 0.004;
    ASSERT_EQ(fmi3DoStep(fmu3.c, t, next - t, true, &event, &terminate, &early, &last), fmi3OK)
        << fmu3.log.all();
    t = next;
    trace.push_back(t);
    const std::vector<double> values = outputs3(fmu3);
    trace.insert(trace.end(), values.begin(), values.end());
  }
  EXPECT_EQ(trace, expected);
  // And the FMI 3.0 state's bytes are accepted by FMI 2.0.
  size_t size = 0;
  ASSERT_EQ(fmi3SerializedFMUStateSize(fmu3.c, state3, &size), fmi3OK);
  std::vector<fmi3Byte> bytes3(size);
  ASSERT_EQ(fmi3SerializeFMUState(fmu3.c, state3, bytes3.data(), size), fmi3OK);
  EXPECT_EQ(fmu2.restore(std::vector<fmi2Byte>(bytes3.begin(), bytes3.end())), fmi2OK)
      << fmu2.log.all();
  EXPECT_EQ(fmi3FreeFMUState(fmu3.c, &state3), fmi3OK);
  EXPECT_EQ(state3, nullptr);
}

}  // namespace
}  // namespace vh::test
