// What an adversarial master sends: malformed resource URIs, NULL arrays, status kinds not
// provided, steps that end before the FMU's time or below its resolution, states with impossible
// times, URDF paths that are FIFOs, devices or huge files. Each test is named after what it
// guards; all run under ASan + UBSan too.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fmu_fixture.hpp"

namespace {

using vh::test::Fmu;
using vh::test::Log;
using vh::test::logger;
using vh::test::vr;

// fmi2Instantiate with this resource URI; the instance (or NULL) and what was logged.
struct Instantiation {
  Log log;
  fmi2CallbackFunctions callbacks{logger, nullptr, nullptr, nullptr, &log};
  fmi2Component c = nullptr;
  explicit Instantiation(const std::string& uri) {
    c = fmi2Instantiate("vh", fmi2CoSimulation, vh::fmu::interfaceGuid().c_str(), uri.c_str(),
                        &callbacks, fmi2False, fmi2False);
  }
  ~Instantiation() { fmi2FreeInstance(c); }
};

TEST(FmuRobustness, ResourceUriWithBadPercentEscapesIsRefusedNotThrown) {
  const std::string base = std::string("file://") + VH_URDF_DIRECTORY;
  for (const char* tail : {"/%zz", "/%g1", "%", "/%4", "%0"}) {
    Instantiation i(base + tail);
    EXPECT_EQ(i.c, nullptr) << tail;
    EXPECT_NE(i.log.all().find("two hexadecimal digits"), std::string::npos) << i.log.all();
  }
  Instantiation nul(base + "/%00/x");
  EXPECT_EQ(nul.c, nullptr);
  EXPECT_NE(nul.log.all().find("%00"), std::string::npos) << nul.log.all();  // not truncated
  EXPECT_NE(nul.log.all().find("NUL"), std::string::npos) << nul.log.all();
  Instantiation relative("file:relative/resources");
  EXPECT_EQ(relative.c, nullptr);
  EXPECT_NE(relative.log.all().find("absolute path"), std::string::npos) << relative.log.all();
  // Escapes that decode to a real path are fine: "%2F" is '/', "%2f" too.
  std::string escaped = VH_URDF_DIRECTORY;
  for (std::size_t at = escaped.find('/', 1); at != std::string::npos;
       at = escaped.find('/', at + 3))
    escaped.replace(at, 1, at % 2 ? "%2F" : "%2f");
  Instantiation good("file://" + escaped);
  EXPECT_NE(good.c, nullptr) << good.log.all();
}

TEST(FmuRobustness, NullArraysAreRefusedByEverySetterAndGetter) {
  Fmu fmu;
  EXPECT_EQ(fmi2SetReal(fmu.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_EQ(fmi2SetInteger(fmu.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_EQ(fmi2SetBoolean(fmu.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_EQ(fmi2SetString(fmu.c, nullptr, 1, nullptr), fmi2Error);
  const fmi2ValueReference solver = vr("qp.solver");
  EXPECT_EQ(fmi2SetInteger(fmu.c, &solver, 1, nullptr), fmi2Error);
  fmu.initialize();
  EXPECT_EQ(fmi2GetReal(fmu.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_EQ(fmi2GetInteger(fmu.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_EQ(fmi2GetBoolean(fmu.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_EQ(fmi2GetString(fmu.c, nullptr, 1, nullptr), fmi2Error);
  EXPECT_EQ(fmi2GetInteger(fmu.c, &solver, 1, nullptr), fmi2Error);
  EXPECT_TRUE(fmu.logged("fmi2SetInteger", "NULL")) << fmu.log.all();
  EXPECT_EQ(fmi2SetReal(fmu.c, nullptr, 0, nullptr), fmi2OK);  // nothing to set is fine
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2OK) << fmu.log.all();
}

TEST(FmuRobustness, GetStringGivesSeveralValuesAtOnce) {
  Fmu fmu;
  const fmi2ValueReference urdf = vr("model.urdf");
  const std::string path = std::string(VH_URDF_DIRECTORY) + "/virtual_human.urdf";
  const fmi2String value = path.c_str();
  ASSERT_EQ(fmi2SetString(fmu.c, &urdf, 1, &value), fmi2OK);
  fmu.initialize();
  const fmi2ValueReference refs[3] = {urdf, urdf, urdf};
  fmi2String got[3] = {nullptr, nullptr, nullptr};
  ASSERT_EQ(fmi2GetString(fmu.c, refs, 3, got), fmi2OK) << fmu.log.all();
  for (fmi2String s : got) EXPECT_STREQ(s, path.c_str());
}

TEST(FmuRobustness, StatusKindsNotProvidedAreDiscardedWithAMessage) {
  Fmu fmu;
  fmu.initialize();
  ASSERT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2OK);
  fmi2Real real = 0;
  fmi2Integer integer = 0;
  fmi2Boolean boolean = 0;
  fmi2String text = nullptr;
  fmi2Status status = fmi2OK;
  EXPECT_EQ(fmi2GetRealStatus(fmu.c, fmi2Terminated, &real), fmi2Discard);
  EXPECT_EQ(fmi2GetIntegerStatus(fmu.c, fmi2DoStepStatus, &integer), fmi2Discard);
  EXPECT_EQ(fmi2GetStringStatus(fmu.c, fmi2PendingStatus, &text), fmi2Discard);
  EXPECT_EQ(fmi2GetBooleanStatus(fmu.c, fmi2LastSuccessfulTime, &boolean), fmi2Discard);
  EXPECT_EQ(fmi2GetStatus(fmu.c, fmi2PendingStatus, &status), fmi2Discard);
  // A kind that is no enumerator at all (a C caller may pass any int).
  fmi2StatusKind bogus;
  const int raw = 1000;
  std::memcpy(&bogus, &raw, sizeof raw);
  EXPECT_EQ(fmi2GetRealStatus(fmu.c, bogus, &real), fmi2Discard);
  EXPECT_TRUE(fmu.logged("fmi2GetIntegerStatus", "not provided")) << fmu.log.all();
  EXPECT_TRUE(fmu.logged("status kind 1000")) << fmu.log.all();
  // The provided ones still answer, and the instance steps on.
  EXPECT_EQ(fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &real), fmi2OK);
  EXPECT_DOUBLE_EQ(real, 0.01);
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.01, 0.01, fmi2True), fmi2OK);
}

TEST(FmuRobustness, FmuStateRestoresOutOfTheErrorState) {
  Fmu fmu;
  fmi2FMUstate fresh = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(fmu.c, &fresh), fmi2OK);
  const fmi2ValueReference urdf = vr("model.urdf");
  const std::string bad = std::string(VH_URDF_DIRECTORY) + "/build_urdf.py";
  const fmi2String bad_path = bad.c_str();
  ASSERT_EQ(fmi2SetString(fmu.c, &urdf, 1, &bad_path), fmi2OK);
  ASSERT_EQ(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2OK);
  ASSERT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2Error);  // now in the error state
  fmi2FMUstate in_error = nullptr;
  EXPECT_EQ(fmi2GetFMUstate(fmu.c, &in_error), fmi2OK) << fmu.log.all();
  ASSERT_EQ(fmi2SetFMUstate(fmu.c, fresh), fmi2OK) << fmu.log.all();
  fmu.initialize();
  EXPECT_NEAR(fmu.get("model.mass"), 70.0, 1e-9);
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2OK) << fmu.log.all();
  // The state saved in the error state puts the instance back there.
  ASSERT_EQ(fmi2SetFMUstate(fmu.c, in_error), fmi2OK) << fmu.log.all();
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.01, 0.01, fmi2True), fmi2Error);
  fmi2FreeFMUstate(fmu.c, &fresh);
  fmi2FreeFMUstate(fmu.c, &in_error);
}

// A URDF may put a hand frame anywhere; the targets that follow the standing pose then lie out
// of their ranges, and no value of theirs would be valid (a saved state could not be restored).
// Refused at initialization with the variable and its value named; a good URDF then initializes.
TEST(FmuRobustness, BodyWhoseStandingPoseIsOutOfTheTargetsRangesIsRefusedByName) {
  std::ifstream in(std::string(VH_URDF_DIRECTORY) + "/virtual_human.urdf");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string origin = "<origin xyz=\"0 0 -0.0433\"";  // the rhand frame on its hand
  const std::size_t at = text.find(origin, text.find("<joint name=\"rhand_fixed\""));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, origin.size(), "<origin xyz=\"1e308 0 -0.0433\"");
  char directory[] = "/tmp/vh_far_hand_XXXXXX";
  ASSERT_NE(mkdtemp(directory), nullptr);
  const std::string path = std::string(directory) + "/far_hand.urdf";
  std::ofstream(path) << text;
  Fmu fmu;
  const fmi2ValueReference urdf = vr("model.urdf");
  const fmi2String value = path.c_str();
  ASSERT_EQ(fmi2SetString(fmu.c, &urdf, 1, &value), fmi2OK) << fmu.log.all();
  ASSERT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2OK);
  EXPECT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2Error);
  EXPECT_TRUE(fmu.logged("'target.rhand.x' = ", "outside its range [-3, 3]")) << fmu.log.all();
  std::remove(path.c_str());
  rmdir(directory);
}

TEST(FmuRobustness, StepEndingBeforeTheFmuTimeIsRefusedAndTheInstanceStepsOn) {
  Fmu fmu;
  fmu.initialize();
  ASSERT_EQ(fmi2DoStep(fmu.c, 0.0, 1e-9, fmi2True), fmi2OK);
  // currentCommunicationPoint 0 is within rounding of t = 1e-9, but the step ends before it.
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.0, 1e-12, fmi2True), fmi2Error);
  EXPECT_TRUE(fmu.logged("fmi2DoStep", "not after the FMU's time")) << fmu.log.all();
  EXPECT_EQ(fmi2DoStep(fmu.c, 1e-9, 0.01, fmi2True), fmi2OK) << fmu.log.all();
  fmi2Boolean terminated = fmi2True;
  EXPECT_EQ(fmi2GetBooleanStatus(fmu.c, fmi2Terminated, &terminated), fmi2OK);
  EXPECT_EQ(terminated, fmi2False);
}

TEST(FmuRobustness, TinyStepsAdvanceTheFmuTime) {
  Fmu fmu;
  fmu.initialize();
  double t = 0.0;
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(fmi2DoStep(fmu.c, t, 1e-12, fmi2True), fmi2OK) << fmu.log.all();
    t += 1e-12;
  }
  fmi2Real reached = 0.0;
  ASSERT_EQ(fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &reached), fmi2OK);
  EXPECT_EQ(reached, t);
  ASSERT_EQ(fmi2DoStep(fmu.c, t, 0.02 - t, fmi2True), fmi2OK) << fmu.log.all();
  EXPECT_LT(std::fabs(fmu.get("com.vz")), 1.0);
}

TEST(FmuRobustness, StepBelowTheTimeResolutionIsRefused) {
  Fmu fmu;
  ASSERT_EQ(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 1e16, fmi2False, 0.0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2OK);
  ASSERT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2OK);
  EXPECT_EQ(fmi2DoStep(fmu.c, 1e16, 0.01, fmi2True), fmi2Error);  // doubles are 2 s apart there
  EXPECT_TRUE(fmu.logged("fmi2DoStep", "below the resolution")) << fmu.log.all();
  EXPECT_EQ(fmi2DoStep(fmu.c, 1e16, 2.0, fmi2True), fmi2OK) << fmu.log.all();
  fmi2Real reached = 0.0;
  ASSERT_EQ(fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &reached), fmi2OK);
  EXPECT_EQ(reached, 1e16 + 2.0);
}

// The offset of a float64 record's first value in a state's bytes, found by its name.
std::size_t recordValueOffset(const std::vector<fmi2Byte>& bytes, const std::string& name) {
  const std::string needle = std::string(1, static_cast<char>(name.size())) + '\0' + name;
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << name;
  return at + needle.size() + 1 + 4;  // kind, count
}

TEST(FmuRobustness, StatesWithImpossibleTimesAreRefused) {
  Fmu fmu;
  fmu.initialize();
  fmu.run(0.03, 0.01);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(fmu.c, &state), fmi2OK);
  const std::vector<fmi2Byte> bytes = fmu.serialize(state);
  for (const char* field : {"fmu.start_time", "fmu.time", "fmu.last_successful_time"}) {
    for (double bad : {std::nan(""), 1e308, -1e308}) {
      std::vector<fmi2Byte> damaged = bytes;
      std::memcpy(&damaged[recordValueOffset(damaged, field)], &bad, sizeof bad);
      Fmu::reseal(damaged);
      EXPECT_EQ(fmu.restore(damaged), fmi2Error) << field << " = " << bad;
    }
  }
  EXPECT_TRUE(fmu.logged("fmi2SetFMUstate", "inconsistent times")) << fmu.log.all();
  EXPECT_EQ(fmu.run(0.05, 0.01).size(), 2 * (1 + fmu.outputs().size()));  // unchanged, steps on
  fmi2FreeFMUstate(fmu.c, &state);
}

TEST(FmuRobustness, UrdfPathMustBeABoundedRegularFileAndNeverBlocks) {
  char directory[] = "/tmp/vh_urdf_XXXXXX";
  ASSERT_NE(mkdtemp(directory), nullptr);
  const std::string fifo = std::string(directory) + "/fifo.urdf";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const std::string huge = std::string(directory) + "/huge.urdf";
  const int fd = open(huge.c_str(), O_CREAT | O_WRONLY, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(ftruncate(fd, 100 << 20), 0);  // sparse: 100 MiB of nothing
  close(fd);
  Fmu fmu;
  const fmi2ValueReference urdf = vr("model.urdf");
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& path : {fifo, huge, std::string("/dev/zero"), std::string(directory)}) {
    const fmi2String value = path.c_str();
    EXPECT_EQ(fmi2SetString(fmu.c, &urdf, 1, &value), fmi2Error) << path;
    EXPECT_TRUE(fmu.logged(path)) << fmu.log.all();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_TRUE(fmu.logged("is not a regular file")) << fmu.log.all();
  EXPECT_TRUE(fmu.logged("huge.urdf", "bytes, more than")) << fmu.log.all();
  unlink(fifo.c_str());
  unlink(huge.c_str());
  rmdir(directory);
  fmu.initialize();  // the refused values changed nothing
  EXPECT_NEAR(fmu.get("model.mass"), 70.0, 1e-9);
}

}  // namespace

namespace {

TEST(FmuRobustness, SetupExperimentToleranceIsClampedIntoTheDeclaredRange) {
  for (const double tolerance : {1e-14, 0.5}) {
    Fmu fmu;
    EXPECT_EQ(fmi2SetupExperiment(fmu.c, fmi2True, tolerance, 0.0, fmi2False, 0.0), fmi2Warning);
    EXPECT_TRUE(fmu.logged("tolerance", "solver.rtol's range")) << fmu.log.all();
    ASSERT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2OK);
    ASSERT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2OK);
    EXPECT_EQ(fmu.get("solver.rtol"), tolerance < 1e-10 ? 1e-10 : 1e-2);
    EXPECT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2OK) << fmu.log.all();
  }
  Fmu inside;
  EXPECT_EQ(fmi2SetupExperiment(inside.c, fmi2True, 1e-6, 0.0, fmi2False, 0.0), fmi2OK);
}

}  // namespace

namespace {

TEST(FmuRobustness, SetDebugLoggingWithAnUnknownCategoryChangesNothing) {
  Fmu fmu;
  const fmi2String categories[2] = {"logStatusError", "LOGSTATUSERROR"};
  EXPECT_EQ(fmi2SetDebugLogging(fmu.c, fmi2False, 2, categories), fmi2Error);
  EXPECT_TRUE(fmu.logged("unknown log category 'LOGSTATUSERROR'")) << fmu.log.all();
  // logStatusError is still on: the next refusal is logged.
  const std::size_t before = fmu.log.messages.size();
  EXPECT_EQ(fmu.set("hand.kp", -1.0), fmi2Error);
  EXPECT_GT(fmu.log.messages.size(), before);
}

TEST(FmuRobustness, CommunicationPointOffByAnUlpOfAHugeTimeIsNotAHugeStep) {
  Fmu fmu;
  ASSERT_EQ(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 1e300, fmi2False, 0.0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2OK);
  ASSERT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2OK);
  const auto start = std::chrono::steady_clock::now();
  const double next = std::nextafter(1e300, 2e300);  // 1.9e284 s later
  EXPECT_EQ(fmi2DoStep(fmu.c, next, 0.0045, fmi2True), fmi2Error);
  EXPECT_TRUE(fmu.logged("fmi2DoStep", "s after the FMU's time")) << fmu.log.all();
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  // At an epoch-like start time a 10 ms step is resolved well enough (2.4e-7 s apart).
  Fmu epoch;
  ASSERT_EQ(fmi2SetupExperiment(epoch.c, fmi2False, 0.0, 1.7e9, fmi2False, 0.0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(epoch.c), fmi2OK);
  ASSERT_EQ(fmi2ExitInitializationMode(epoch.c), fmi2OK);
  double t = 1.7e9;
  for (int k = 0; k < 5; ++k, t += 0.01)
    ASSERT_EQ(fmi2DoStep(epoch.c, t, 0.01, fmi2True), fmi2OK) << epoch.log.all();
}

TEST(FmuRobustness, InfiniteStopTimeSurvivesAStateRoundTrip) {
  Fmu fmu;
  ASSERT_EQ(fmi2SetupExperiment(fmu.c, fmi2False, 0.0, 0.0, fmi2True, INFINITY), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(fmu.c), fmi2OK);
  ASSERT_EQ(fmi2ExitInitializationMode(fmu.c), fmi2OK);
  ASSERT_EQ(fmi2DoStep(fmu.c, 0.0, 0.01, fmi2True), fmi2OK);
  fmi2FMUstate state = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(fmu.c, &state), fmi2OK);
  ASSERT_EQ(fmi2DoStep(fmu.c, 0.01, 0.01, fmi2True), fmi2OK);
  EXPECT_EQ(fmi2SetFMUstate(fmu.c, state), fmi2OK) << fmu.log.all();
  EXPECT_EQ(fmu.restore(fmu.serialize(state)), fmi2OK) << fmu.log.all();
  EXPECT_EQ(fmi2DoStep(fmu.c, 0.01, 0.01, fmi2True), fmi2OK) << fmu.log.all();
  fmi2FreeFMUstate(fmu.c, &state);
}

}  // namespace
