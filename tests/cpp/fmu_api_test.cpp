// The FMI 2.0 functions called the way a master calls them (the same code as VirtualHuman.so,
// linked in so that the sanitizer build runs it): lifecycle, refused calls and values, discarded
// steps, FMU states, reset, step sizes, threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "fmu_fixture.hpp"
#include "logged_once.hpp"

namespace {

using vh::fmu::variables;
using vh::test::Fmu;
using vh::test::lifeCycleLogsEachCallOnce2;
using vh::test::Log;
using vh::test::logger;
using vh::test::vr;

TEST(FmuApi, WithLoggingOnEveryCallLogsItsCallOnce) {
  lifeCycleLogsEachCallOnce2(
      {vh::fmu::interfaceGuid(), VH_URDF_DIRECTORY, vr("com.kp"), 1100.0, vr("energy.U_com")});
}

TEST(FmuApi, InstantiatesStandsAndTerminates) {
  Fmu fmu;
  ASSERT_NE(fmu.c, nullptr) << fmu.log.all();
  EXPECT_STREQ(fmi2GetVersion(), "2.0");
  EXPECT_STREQ(fmi2GetTypesPlatform(), "default");
  fmu.initialize();
  const double z0 = fmu.get("com.z");
  EXPECT_NEAR(fmu.get("model.mass"), 70.0, 1e-9);
  fmu.run(0.2, 0.01);
  EXPECT_NEAR(fmu.get("com.z"), z0, 1e-4);
  EXPECT_NEAR(fmu.get("constraint.alpha"), 1.0, 1e-12);
  EXPECT_EQ(fmi2Terminate(fmu.c), fmi2OK);
  EXPECT_NEAR(fmu.get("com.z"), z0, 1e-4);  // outputs still readable after terminate
}

TEST(FmuApi, InstantiationRefusesWrongTypeGuidAndLocation) {
  Log log;
  const fmi2CallbackFunctions callbacks{logger, nullptr, nullptr, nullptr, &log};
  const std::string uri = std::string("file://") + VH_URDF_DIRECTORY;
  const std::string guid = vh::fmu::interfaceGuid();
  EXPECT_EQ(fmi2Instantiate("a", fmi2ModelExchange, guid.c_str(), uri.c_str(), &callbacks, 0, 0),
            nullptr);
  EXPECT_EQ(fmi2Instantiate("a", fmi2CoSimulation, "{wrong}", uri.c_str(), &callbacks, 0, 0),
            nullptr);
  EXPECT_EQ(fmi2Instantiate("a", fmi2CoSimulation, guid.c_str(), "http://x", &callbacks, 0, 0),
            nullptr);
  EXPECT_EQ(
      fmi2Instantiate("a", fmi2CoSimulation, guid.c_str(), "file:///nonexistent", &callbacks, 0, 0),
      nullptr);
  ASSERT_EQ(log.messages.size(), 4u) << log.all();
  EXPECT_NE(log.messages[0].find("co-simulation only"), std::string::npos);
  EXPECT_NE(log.messages[1].find("{wrong}"), std::string::npos);
  EXPECT_NE(log.messages[3].find("nonexistent"), std::string::npos) << log.all();
}

TEST(FmuApi, CallsOutOfSequenceAreIllegal) {
  Fmu fmu;
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2Error);
  EXPECT_TRUE(fmu.logged("illegal call", "fmi2DoStep"));
  EXPECT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2Error);
  const fmi2ValueReference r = vr("com.x");
  double value = 0.0;
  EXPECT_EQ(fmi2GetReal(fmu.c, &r, 1, &value), fmi2Error);  // not in 'instantiated'
  fmu.initialize();
  EXPECT_EQ(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2Error);
  EXPECT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2Error);
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2OK);  // the refused calls changed nothing
  EXPECT_EQ(fmi2Terminate(fmu.c), fmi2OK);
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.01, 0.01, fmi2True), fmi2Error);
  EXPECT_TRUE(fmu.logged("illegal call", "'terminated'")) << fmu.log.all();
  EXPECT_EQ(fmi2SetTime(fmu.c, 0.0), fmi2Error);  // model exchange
  EXPECT_TRUE(fmu.logged("fmi2SetTime is not supported"));
  EXPECT_EQ(fmi2DoStep(nullptr, 0.0, 0.01, fmi2True), fmi2Error);
  EXPECT_EQ(fmi2Reset(fmu.c), fmi2OK);  // and back to the start
  fmu.initialize();
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2OK);
}

TEST(FmuApi, BadValuesAreRefusedWithTheVariableAndTheValue) {
  Fmu fmu;
  struct Case {
    const char* name;
    double value;
    const char* shown;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const Case& k :
       {Case{"hand.kp", -1.0, "-1"}, Case{"domain.radius", 0.0, "0"}, Case{"contact.mu", 0.0, "0"},
        Case{"control.period", -0.01, "-0.01"}, Case{"control.period", 0.0, "0"},
        Case{"weight.com", 0.0, "0"}, Case{"target.com.x", nan, "nan"},
        Case{"target.lhand.y", inf, "inf"}, Case{"solver.rtol", 2.0, "2"}}) {
    fmu.log.messages.clear();
    EXPECT_EQ(fmu.set(k.name, k.value), fmi2Error) << k.name;
    EXPECT_TRUE(fmu.logged(std::string("'") + k.name + "'", std::string("= ") + k.shown))
        << fmu.log.all();
  }
  fmu.initialize();
  EXPECT_EQ(fmu.get("hand.kp"), 400.0);  // the refused values were not applied
  EXPECT_EQ(fmu.get("domain.radius"), 0.05);
  EXPECT_TRUE(std::isfinite(fmu.get("target.com.x")));
  // A wrong value reference, a wrong type, an output, a fixed parameter after initialization.
  const fmi2ValueReference missing = 99999;
  double value = 1.0;
  EXPECT_EQ(fmi2SetReal(fmu.c, &missing, 1, &value), fmi2Error);
  EXPECT_TRUE(fmu.logged("value reference 99999 (value 1) does not exist"));
  const fmi2ValueReference enabled = vr("constraint.enabled");
  EXPECT_EQ(fmi2SetReal(fmu.c, &enabled, 1, &value), fmi2Error);
  EXPECT_TRUE(fmu.logged("'constraint.enabled', a Boolean variable"));
  EXPECT_EQ(fmu.set("com.x", 1.0), fmi2Error);
  EXPECT_TRUE(fmu.logged("'com.x' is an output"));
  EXPECT_EQ(fmu.set("control.period", 0.02), fmi2Error);
  EXPECT_TRUE(fmu.logged("'control.period' is a fixed parameter"));
  const fmi2ValueReference urdf = vr("model.urdf");
  const fmi2String path = "/tmp/x.urdf";
  EXPECT_EQ(fmi2SetString(fmu.c, &urdf, 1, &path), fmi2Error);
  EXPECT_TRUE(fmu.logged("'model.urdf' is a fixed parameter"));
  // Tunable parameters and inputs are accepted between steps, and the instance still steps.
  EXPECT_EQ(fmu.set("hand.kp", 300.0), fmi2OK);
  EXPECT_EQ(fmu.get("hand.kp"), 300.0);
  fmu.run(0.05, 0.01);
  EXPECT_TRUE(std::isfinite(fmu.get("com.x")));
}

// qp.solver: 1 DAQP's active set (the default), 2 NLopt's SLSQP; anything else is refused naming
// the variable and the value, and it is fixed after initialization. Both engines steer the VH
// alike: their QP solutions agree to ~1e-10.
TEST(FmuApi, QpSolverChoosesTheEngineAndRefusesOtherValues) {
  Fmu fmu;
  for (int bad : {0, 3, -1}) {
    fmu.log.messages.clear();
    EXPECT_EQ(fmu.setInteger("qp.solver", bad), fmi2Error);
    EXPECT_TRUE(fmu.logged("'qp.solver' = " + std::to_string(bad), "out of its range [1, 2]"))
        << fmu.log.all();
  }
  EXPECT_EQ(fmu.setInteger("com.kp", 1), fmi2Error);  // a Real
  EXPECT_TRUE(fmu.logged("'com.kp', a Real variable, not Integer")) << fmu.log.all();
  EXPECT_EQ(fmu.setInteger("qp.status", 1), fmi2Error);
  EXPECT_TRUE(fmu.logged("'qp.status' is an output")) << fmu.log.all();
  ASSERT_EQ(fmu.setInteger("qp.solver", 2), fmi2OK);
  fmu.initialize(true);
  EXPECT_EQ(fmu.getInteger("qp.solver"), 2);
  EXPECT_EQ(fmu.setInteger("qp.solver", 1), fmi2Error);
  EXPECT_TRUE(fmu.logged("'qp.solver' is a fixed parameter")) << fmu.log.all();
  const std::vector<double> slsqp = fmu.run(0.5, 0.01);

  Fmu active_set("active_set");
  active_set.initialize(true);
  EXPECT_EQ(active_set.getInteger("qp.solver"), 1);  // the default
  const std::vector<double> daqp = active_set.run(0.5, 0.01);
  ASSERT_EQ(daqp.size(), slsqp.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < daqp.size(); ++i)
    worst = std::max(worst, std::abs(daqp[i] - slsqp[i]) / (1.0 + std::abs(slsqp[i])));
  std::printf(
      "[ info ] S1, 0.5 s: largest relative difference of an output between the engines "
      "%.2e\n",
      worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(FmuApi, BadUrdfFailsInitializationWithItsPath) {
  Fmu fmu;
  const fmi2ValueReference urdf = vr("model.urdf");
  const fmi2String missing = "/nonexistent/body.urdf";
  EXPECT_EQ(fmi2SetString(fmu.c, &urdf, 1, &missing), fmi2Error);
  EXPECT_TRUE(fmu.logged("/nonexistent/body.urdf", "No such file")) << fmu.log.all();
  // A file that exists but is not a URDF: initialization fails and says why.
  const std::string bad = std::string(VH_URDF_DIRECTORY) + "/build_urdf.py";
  const fmi2String bad_path = bad.c_str();
  ASSERT_EQ(fmi2SetString(fmu.c, &urdf, 1, &bad_path), fmi2OK);
  ASSERT_EQ(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2OK);
  EXPECT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2Error);
  EXPECT_TRUE(fmu.logged("build_urdf.py")) << fmu.log.all();
  EXPECT_EQ(fmi2Reset(fmu.c), fmi2OK);  // back to the FMU's own body
  fmu.initialize();
  EXPECT_NEAR(fmu.get("model.mass"), 70.0, 1e-9);
}

TEST(FmuApi, FailedIntegrationIsDiscardedWithTheLastSuccessfulTime) {
  Fmu fmu;
  // The unconstrained S1 falls; landing takes far more CVODE steps per period than the fewest
  // solver.max_steps allows, so a period fails there.
  const fmi2ValueReference steps = vr("solver.max_steps"), constraint = vr("constraint.enabled");
  const fmi2Integer fewest = 200;
  const fmi2Boolean off = fmi2False;
  ASSERT_EQ(fmi2SetInteger(fmu.c, &steps, 1, &fewest), fmi2OK);
  ASSERT_EQ(fmi2SetBoolean(fmu.c, &constraint, 1, &off), fmi2OK);
  fmu.initialize(true);
  fmi2Status status = fmi2OK;
  double t = 0.0;
  while (status == fmi2OK && t < 5.0) {
    status = fmi2DoStep(fmu.c, t, 0.1, fmi2True);
    if (status == fmi2OK) t += 0.1;
  }
  EXPECT_EQ(status, fmi2Discard) << fmu.log.all();
  double last = -1.0;
  EXPECT_EQ(fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &last), fmi2OK);
  EXPECT_GE(last, t);
  EXPECT_LT(last, t + 0.1);

  fmi2Boolean terminated = fmi2False;
  EXPECT_EQ(fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &terminated), fmi2OK);
  EXPECT_EQ(terminated, fmi2True);
  EXPECT_TRUE(fmu.logged("integration failed", "solver.max_steps = 200")) << fmu.log.all();
  EXPECT_TRUE(std::isfinite(fmu.get("com.z")));  // what was computed is still there
  EXPECT_EQ(fmi2DoStep(fmu.c, last, 0.01, fmi2True), fmi2Error);
  EXPECT_EQ(fmi2Terminate(fmu.c), fmi2OK);
}

// With either QP engine (qp.solver). (That DAQP's working set is part of the state is tested
// in closed_loop_state_test.cpp, where it changes from period to period; in S1 with the default
// contact margin it holds the equalities only.)
TEST(FmuApi, StateRestoredOrDeserializedContinuesBitForBit) {
  for (int solver : {1, 2}) {
    SCOPED_TRACE("qp.solver = " + std::to_string(solver));
    Fmu fmu;
    ASSERT_EQ(fmu.setInteger("qp.solver", solver), fmi2OK) << fmu.log.all();
    fmu.initialize(true);
    fmu.run(0.204, 0.004);  // mid-period: 0.204 s
    fmi2FMUstate state = nullptr;
    ASSERT_EQ(fmi2GetFMUstate(fmu.c, &state), fmi2OK) << fmu.log.all();
    const std::vector<double> first = fmu.run(0.3, 0.004);
    ASSERT_EQ(fmi2SetFMUstate(fmu.c, state), fmi2OK) << fmu.log.all();
    EXPECT_EQ(fmu.run(0.3, 0.004), first);

    // Another instance, with the default qp.solver (the state brings its own), that has run on
    // its own first.
    const std::vector<fmi2Byte> bytes = fmu.serialize(state);
    Fmu other("other");
    other.initialize(true);
    other.run(0.1, 0.01);
    ASSERT_EQ(other.restore(bytes), fmi2OK) << other.log.all();
    EXPECT_EQ(other.getInteger("qp.solver"), solver);
    EXPECT_EQ(other.run(0.3, 0.004), first);

    // A damaged state is refused, and the instance keeps its own.
    std::vector<fmi2Byte> damaged(bytes.begin(), bytes.begin() + bytes.size() / 2);
    EXPECT_EQ(other.restore(damaged), fmi2Error);  // deserialized, refused by fmi2SetFMUstate
    EXPECT_TRUE(other.logged("truncated")) << other.log.all();
    damaged[0] = 'X';
    fmi2FMUstate wrong = nullptr;
    EXPECT_EQ(fmi2DeSerializeFMUstate(other.c, damaged.data(), damaged.size(), &wrong), fmi2Error);
    EXPECT_EQ(wrong, nullptr);
    double t = 0.0;
    fmi2GetRealStatus(other.c, fmi2LastSuccessfulTime, &t);
    EXPECT_NEAR(t, 0.3, 1e-12);
    EXPECT_EQ(fmi2FreeFMUstate(fmu.c, &state), fmi2OK);
    EXPECT_EQ(state, nullptr);
  }
}

// Outputs are read at once after a restore, without a step: they must be the saved instant's,
// also at a control instant (where the restored period has nothing to replay).
TEST(FmuApi, OutputsRightAfterRestoreAreTheSavedInstants) {
  Fmu fmu;
  fmu.initialize(true);
  fmu.run(0.11, 0.01);
  const std::vector<double> at_saved = fmu.outputs();  // t = 0.11, a control instant
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(fmu.c, &state), fmi2OK);
  fmu.run(0.2, 0.01);
  ASSERT_EQ(fmi2SetFMUstate(fmu.c, state), fmi2OK);
  EXPECT_EQ(fmu.outputs(), at_saved);
  // In a fresh instance, from the serialized state.
  Fmu other("other");
  ASSERT_EQ(other.restore(fmu.serialize(state)), fmi2OK) << other.log.all();
  EXPECT_EQ(other.outputs(), at_saved);
  fmi2FreeFMUstate(fmu.c, &state);
}

// Damaged bytes (every byte of a real state, flipped in turn at a stride) are refused or, if
// they still make a valid state, accepted; never a crash (the sanitizer build runs this), and
// the instance steps on either way.
TEST(FmuApi, DamagedStatesNeverCrash) {
  Fmu fmu;
  fmu.initialize(true);
  fmu.run(0.055, 0.005);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(fmu.c, &state), fmi2OK);
  const std::vector<fmi2Byte> bytes = fmu.serialize(state);
  // A flipped byte or a truncated copy fails the checksum.
  for (size_t at = 0; at < bytes.size(); at += 397) {
    std::vector<fmi2Byte> damaged = bytes;
    damaged[at] = static_cast<fmi2Byte>(damaged[at] ^ 0x5a);
    EXPECT_EQ(fmu.restore(damaged), fmi2Error);
  }
  EXPECT_TRUE(fmu.logged("fmi2DeSerializeFMUstate", "checksum")) << fmu.log.all();
  const std::vector<fmi2Byte> truncated(bytes.begin(), bytes.begin() + bytes.size() / 2);
  EXPECT_EQ(fmu.restore(truncated), fmi2Error);
  // Behind the checksum, the reader still checks every field: damage made to pass it never
  // crashes, and what it refuses leaves the instance as it was.
  int refused = 0, accepted = 0;
  for (size_t at = 0; at + 8 < bytes.size(); at += 97) {
    std::vector<fmi2Byte> damaged = bytes;
    damaged[at] = static_cast<fmi2Byte>(damaged[at] ^ 0x5a);
    Fmu::reseal(damaged);
    (fmu.restore(damaged) == fmi2OK ? accepted : refused)++;
    ASSERT_EQ(fmi2SetFMUstate(fmu.c, state), fmi2OK) << fmu.log.all();
  }
  EXPECT_GT(refused, 0);
  EXPECT_GT(accepted, 0);  // damaged numbers that still make a valid state
  EXPECT_EQ(fmu.run(0.06, 0.005).size(), 1 + fmu.outputs().size());  // and it steps on
  fmi2FreeFMUstate(fmu.c, &state);
}

TEST(FmuApi, ResetThenRerunIsBitIdentical) {
  Fmu fmu;
  fmu.initialize(true);
  const std::vector<double> first = fmu.run(0.2, 0.01);
  ASSERT_EQ(fmi2Reset(fmu.c), fmi2OK);
  fmu.initialize(true);
  EXPECT_EQ(fmu.get("hand.kp"), 400.0);
  EXPECT_EQ(fmu.run(0.2, 0.01), first);
}

TEST(FmuApi, CommunicationStepSizeDoesNotChangeTheTrajectory) {
  std::vector<std::vector<double>> com;  // CoM every 0.1 s, per step size
  for (double h : {0.01, 0.001, 0.02, 0.005, 0.025, 0.1}) {
    Fmu fmu;
    fmu.initialize(true);
    std::vector<double> samples;
    double t = 0.0;
    const long steps = std::lround(0.3 / h);
    for (long k = 1; k <= steps; ++k) {
      ASSERT_EQ(fmi2DoStep(fmu.c, t, k * h - t, fmi2True), fmi2OK) << fmu.log.all();
      t = k * h;
      const double in_tenths = t / 0.1;
      if (std::fabs(in_tenths - std::round(in_tenths)) < 1e-9)
        for (const char* name : {"com.x", "com.y", "com.z"}) samples.push_back(fmu.get(name));
    }
    com.push_back(samples);
  }
  for (std::size_t k = 1; k < com.size(); ++k) {
    ASSERT_EQ(com[k].size(), com[0].size());
    for (std::size_t i = 0; i < com[0].size(); ++i)
      EXPECT_EQ(com[k][i], com[0][i]) << "step size " << k << ", sample " << i;
  }
}

TEST(FmuApi, InstancesInThreadsMatchSerialRuns) {
  const auto run = [](int k, std::vector<double>& out) {
    Fmu fmu(("vh" + std::to_string(k)).c_str());
    fmu.set("target.lhand.y", 0.3 + 0.1 * k);
    fmu.initialize();
    out = fmu.run(0.1, 0.01);
  };
  std::vector<std::vector<double>> serial(4), parallel(4);
  for (int k = 0; k < 4; ++k) run(k, serial[k]);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k) threads.emplace_back(run, k, std::ref(parallel[k]));
  for (std::thread& t : threads) t.join();
  for (int k = 0; k < 4; ++k) EXPECT_EQ(parallel[k], serial[k]) << "instance " << k;
  EXPECT_NE(serial[0], serial[1]);
}

}  // namespace
