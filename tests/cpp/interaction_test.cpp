// The interaction ports of the simulation core: a partner's wrenches at the hands and the
// pelvis, held over each communication step. Their work is integrated in the plant's state
// (port work) and closes the energy balance; a held force's work over a step is F . (p_end -
// p_start) of its point, which a master can check from the motion outputs; the statics and the
// signs are the ones Newton says; feedforward compensates a held load; a saved state replays a
// step whose wrenches changed mid-period bit for bit.
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "plant/standing_posture.hpp"
#include "simulation/cosimulation.hpp"

namespace vh::test {
namespace {

CoSimulationSettings defaultSettings() {
  CoSimulationSettings settings;
  settings.urdf_path = VH_DEFAULT_URDF;
  return settings;
}

// Steps of `step` to `duration` with the wrenches held, the sums a master computes from the
// outputs: F . dp of each step (exact for a held force), and M . omega dt by the trapezoidal rule
// on 0.25 ms samples (stops within a step do not change CVODE's steps).
struct PortWorkFromOutputs {
  double force_work = 0.0, moment_work = 0.0;
};

PortWorkFromOutputs runHeld(CoSimulation& sim, const InteractionWrenches& wrenches, double step,
                            double duration) {
  CoSimulationInputs inputs = sim.inputs();
  inputs.interaction = wrenches;
  sim.setInputs(inputs);
  PortWorkFromOutputs work;
  const double t0 = sim.time();
  const int steps = static_cast<int>(std::lround(duration / step));
  const int samples = std::max(1, static_cast<int>(std::lround(step / 0.00025)));
  const auto moment_power = [&](const CoSimulationOutputs& o) {
    return wrenches.lhand.tail<3>().dot(o.lhand_motion.angular_velocity) +
           wrenches.rhand.tail<3>().dot(o.rhand_motion.angular_velocity);
  };
  for (int k = 0; k < steps; ++k) {
    const CoSimulationOutputs before = sim.outputs();
    double power_before = moment_power(before);
    const double t_start = t0 + static_cast<double>(k) * step;
    for (int j = 1; j <= samples; ++j) {
      const double t = j == samples ? t0 + static_cast<double>(k + 1) * step
                                    : t_start + step * static_cast<double>(j) / samples;
      EXPECT_TRUE(sim.advanceTo(t).ok);
      const double power = moment_power(sim.outputs());
      work.moment_work += 0.5 * (step / samples) * (power_before + power);
      power_before = power;
    }
    const CoSimulationOutputs& after = sim.outputs();
    work.force_work +=
        wrenches.pelvis_force.dot(after.pelvis_motion.position - before.pelvis_motion.position);
    work.force_work +=
        wrenches.lhand.head<3>().dot(after.lhand_motion.position - before.lhand_motion.position);
    work.force_work +=
        wrenches.rhand.head<3>().dot(after.rhand_motion.position - before.rhand_motion.position);
  }
  return work;
}

// The energy scale of the body: its weight times a metre.
double energyScale(const CoSimulation& sim) {
  return sim.mass() * 9.81;
}

struct PortWorkCase {
  double step;  // s
  double rtol, atol;
};

class PortWork : public ::testing::TestWithParam<PortWorkCase> {};

// A held pelvis push (40 N forward, 20 N left, 1 s), then a force and a moment on the right hand
// (1 s): the port work equals the master's sums from the outputs, and the balance closes.
TEST_P(PortWork, EqualsTheWorkComputedFromTheMotionOutputs) {
  const PortWorkCase c = GetParam();
  CoSimulationSettings settings = defaultSettings();
  settings.rtol = c.rtol;
  settings.atol = c.atol;
  CoSimulation sim(settings);
  InteractionWrenches push;
  push.pelvis_force = Eigen::Vector3d(40.0, 20.0, 0.0);
  const PortWorkFromOutputs pelvis = runHeld(sim, push, c.step, 1.0);
  const double push_work = sim.outputs().port_work;
  InteractionWrenches hand;
  hand.rhand << 0.0, -10.0, 15.0, 0.5, 0.0, 1.0;  // N, N m
  const PortWorkFromOutputs held = runHeld(sim, hand, c.step, 1.0);
  const double hand_work = sim.outputs().port_work - push_work;
  const double balance = sim.outputs().balance_error;
  std::printf(
      "step %g s, rtol %g: pelvis push %.9f J, F.dp %.9f J (relative difference %.1e); "
      "hand %.9f J, F.dp %.9f J + M.w dt %.9f J (relative difference %.1e); balance "
      "error %.1e J\n",
      c.step, c.rtol, push_work, pelvis.force_work, (push_work - pelvis.force_work) / push_work,
      hand_work, held.force_work, held.moment_work,
      (hand_work - held.force_work - held.moment_work) / hand_work, balance);
  EXPECT_GT(push_work, 0.1);  // the push moves the pelvis along it
  EXPECT_GT(std::abs(held.force_work), 1e-2);
  EXPECT_GT(std::abs(held.moment_work), 1e-2);
  // CVODE integrates the work and the positions each to its own tolerance, so F . dp from the
  // outputs agrees to about rtol (measured: 4.6e-6 at 1e-4, 5.9e-12 at 1e-9).
  EXPECT_NEAR(push_work, pelvis.force_work, c.rtol * std::abs(push_work));
  // The moment's part adds the quadrature's error: 0.25 ms trapezoids, second order (measured:
  // 5.1e-7 at rtol 1e-9). CVODE holds the local error to rtol; over the second's hundreds of
  // steps the global error of the two integrals is a few times that (measured 1.4e-4 in all at
  // rtol 1e-4).
  EXPECT_NEAR(hand_work, held.force_work + held.moment_work,
              (3 * c.rtol + 1e-6) * std::abs(hand_work));
  EXPECT_LT(std::abs(balance), 1e-4 * energyScale(sim));
}

INSTANTIATE_TEST_SUITE_P(Steps, PortWork,
                         ::testing::Values(PortWorkCase{0.001, 1e-4, 1e-6},
                                           PortWorkCase{0.01, 1e-4, 1e-6},
                                           PortWorkCase{0.001, 1e-9, 1e-11},
                                           PortWorkCase{0.01, 1e-9, 1e-11}),
                         [](const ::testing::TestParamInfo<PortWorkCase>& info) {
                           return std::string(info.param.step < 0.005 ? "Step1ms" : "Step10ms") +
                                  (info.param.rtol < 1e-6 ? "Tight" : "Default");
                         });

// The force's work over a step held within a control period: a 1 ms master step changes the
// wrench 10 times a period, and the plant feels each from its step's start (at rtol 1e-9, so
// that the sum shows that, not CVODE's tolerance).
TEST(Interaction, ForceHeldOverEachStepWithinThePeriod) {
  CoSimulationSettings settings = defaultSettings();
  settings.rtol = 1e-9;
  settings.atol = 1e-11;
  CoSimulation sim(settings);
  double expected = 0.0;
  for (int k = 0; k < 200; ++k) {
    InteractionWrenches w;
    w.pelvis_force = Eigen::Vector3d(30.0 * std::sin(0.1 * k), 0.0, 0.0);
    CoSimulationInputs inputs = sim.inputs();
    inputs.interaction = w;
    sim.setInputs(inputs);
    const Eigen::Vector3d before = sim.outputs().pelvis_motion.position;
    ASSERT_TRUE(sim.advanceTo(0.001 * (k + 1)).ok);
    expected += w.pelvis_force.dot(sim.outputs().pelvis_motion.position - before);
  }
  EXPECT_NEAR(sim.outputs().port_work, expected, 1e-8 * std::abs(expected));
  EXPECT_GT(std::abs(expected), 1e-4);
}

// +x on the pelvis moves the CoM +x (and -y moves it -y).
TEST(Interaction, PelvisPushMovesTheComAlongIt) {
  for (const Eigen::Vector3d& direction : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0)}) {
    CoSimulation sim(defaultSettings());
    const Eigen::Vector3d start = sim.outputs().com;
    InteractionWrenches push;
    push.pelvis_force = 30.0 * direction;
    runHeld(sim, push, 0.01, 0.5);
    const Eigen::Vector3d moved = sim.outputs().com - start;
    std::printf("push along (%g, %g, 0): CoM moved (%.4f, %.4f, %.4f) m\n", direction.x(),
                direction.y(), moved.x(), moved.y(), moved.z());
    EXPECT_GT(moved.dot(direction), 1e-3);
  }
}

double soleLoad(const CoSimulationOutputs& o) {
  double sum = 0.0;
  for (double f : o.normal_force) sum += f;
  return sum;
}

// A constant downward force on both hands is carried by the soles at rest: their normal forces
// sum to the weight plus that force, within 1 %.
TEST(Interaction, DownwardHandForcesAreCarriedByTheSoles) {
  CoSimulation sim(defaultSettings());
  const double weight = sim.mass() * 9.81;
  const double standing = soleLoad(sim.outputs());
  EXPECT_NEAR(standing, weight, 1e-6 * weight);
  InteractionWrenches load;
  const double per_hand = 40.0;
  load.lhand[2] = -per_hand;
  load.rhand[2] = -per_hand;
  runHeld(sim, load, 0.01, 4.0);
  const CoSimulationOutputs& at_rest = sim.outputs();
  const double added = soleLoad(at_rest) - standing;
  std::printf(
      "soles carry %.3f N more under %.1f N on the hands (%.3f %%); kinetic energy %.2e J\n", added,
      2 * per_hand, 100.0 * (added / (2 * per_hand) - 1.0), at_rest.kinetic_energy);
  EXPECT_LT(at_rest.kinetic_energy, 1e-3);
  EXPECT_NEAR(added, 2 * per_hand, 0.01 * 2 * per_hand);
}

// Zero wrenches set explicitly change nothing: the same bits as a run that never set them.
TEST(Interaction, ZeroWrenchesChangeNothing) {
  CoSimulation a(defaultSettings()), b(defaultSettings());
  CoSimulationInputs inputs = a.inputs();
  inputs.targets.rhand += Eigen::Vector3d(0.3, 0.0, 0.2);
  a.setInputs(inputs);
  b.setInputs(inputs);
  for (int k = 1; k <= 50; ++k) {
    b.setInputs(inputs);  // the same zero interaction, set again every step
    ASSERT_TRUE(a.advanceTo(0.005 * k).ok);
    ASSERT_TRUE(b.advanceTo(0.005 * k).ok);
  }
  EXPECT_EQ(a.outputs().q, b.outputs().q);
  EXPECT_EQ(a.outputs().port_work, 0.0);
}

// A master that reads the outputs after setting the wrenches and before the step (a
// Gauss-Seidel master reads the partner's inputs from them) gets the same steps as one that does
// not, with feedforward: the control instant sees the wrenches either way.
TEST(Interaction, ReadingOutputsBeforeAStepChangesNothing) {
  CoSimulationSettings settings = defaultSettings();
  settings.control.interaction_feedforward = true;
  CoSimulation reading(settings), blind(settings);
  CoSimulationInputs inputs = reading.inputs();
  for (int k = 0; k < 40; ++k) {
    inputs.interaction.lhand[2] = -20.0 - 0.5 * k;
    inputs.interaction.pelvis_force[0] = 5.0 * std::sin(0.3 * k);
    reading.setInputs(inputs);
    blind.setInputs(inputs);
    (void)reading.outputs();
    (void)reading.control();
    ASSERT_TRUE(reading.advanceTo(0.005 * (k + 1)).ok);
    ASSERT_TRUE(blind.advanceTo(0.005 * (k + 1)).ok);
    ASSERT_EQ(reading.outputs().q, blind.outputs().q) << "after step " << k;
  }
}

// The hands hold a load (25 N down on each, 1 s of 10 ms steps): with feedforward the hands sag
// less and the CoM moves less than when the load is met only through the tasks' errors.
TEST(Interaction, FeedforwardCompensatesAHeldLoad) {
  const auto sag = [](bool feedforward, double& com_excursion) {
    CoSimulationSettings settings = defaultSettings();
    settings.control.interaction_feedforward = feedforward;
    CoSimulation sim(settings);
    const Eigen::Vector3d com0 = sim.outputs().com;
    const Eigen::Vector3d lhand0 = sim.outputs().lhand, rhand0 = sim.outputs().rhand;
    CoSimulationInputs inputs = sim.inputs();
    inputs.interaction.lhand[2] = -25.0;
    inputs.interaction.rhand[2] = -25.0;
    sim.setInputs(inputs);
    double worst = 0.0;
    com_excursion = 0.0;
    for (int k = 1; k <= 100; ++k) {
      EXPECT_TRUE(sim.advanceTo(0.01 * k).ok);
      const CoSimulationOutputs& o = sim.outputs();
      worst = std::max({worst, (o.lhand - lhand0).norm(), (o.rhand - rhand0).norm()});
      com_excursion = std::max(com_excursion, (o.com - com0).norm());
    }
    return worst;
  };
  double com_without = 0.0, com_with = 0.0;
  const double without = sag(false, com_without), with = sag(true, com_with);
  std::printf(
      "hand tracking error under 2 x 25 N: %.2f mm without feedforward, %.2f mm with; "
      "CoM excursion %.2f mm, %.2f mm\n",
      1e3 * without, 1e3 * with, 1e3 * com_without, 1e3 * com_with);
  EXPECT_LT(with, 0.5 * without);
  EXPECT_LT(com_with, 0.05);
}

// A state saved after the wrenches changed within a control period replays that stretch bit
// for bit: the restored run continues as the original.
TEST(Interaction, RestoredStateReplaysAChangedWrenchBitForBit) {
  CoSimulation a(defaultSettings());
  CoSimulationInputs inputs = a.inputs();
  for (int k = 1; k <= 23; ++k) {  // 23 ms: inside the third period, wrenches changed at 21 ms
    inputs.interaction.pelvis_force = Eigen::Vector3d(10.0 * k, 0.0, 0.0);
    inputs.interaction.lhand[5] = 0.1 * k;
    a.setInputs(inputs);
    ASSERT_TRUE(a.advanceTo(0.001 * k).ok);
  }
  SnapshotWriter writer;
  a.save(writer);
  CoSimulation b(defaultSettings());
  ASSERT_TRUE(b.advanceTo(0.05).ok);  // somewhere else entirely
  SnapshotReader reader(writer.bytes().data(), writer.bytes().size());
  b.restore(reader);
  for (int k = 24; k <= 60; ++k) {
    inputs.interaction.pelvis_force = Eigen::Vector3d(10.0 * k, 0.0, 0.0);
    a.setInputs(inputs);
    b.setInputs(inputs);
    ASSERT_TRUE(a.advanceTo(0.001 * k).ok);
    ASSERT_TRUE(b.advanceTo(0.001 * k).ok);
    ASSERT_EQ(a.outputs().q, b.outputs().q) << "at step " << k;
    ASSERT_EQ(a.outputs().port_work, b.outputs().port_work);
  }
}

}  // namespace
}  // namespace vh::test

namespace vh::test {
namespace {

// The holding start pose: the hands in front of the pelvis, the body at rest in static
// equilibrium at t = 0 (no start transient), and it stands still there.
TEST(StartPose, HoldingStandsStillWithTheHandsInFrontOfThePelvis) {
  CoSimulationSettings settings = defaultSettings();
  settings.start_pose = StartPose::kHolding;
  CoSimulation sim(settings);
  const CoSimulationOutputs start = sim.outputs();
  const Eigen::Vector3d pelvis = start.pelvis_motion.position;
  for (const Eigen::Vector3d& hand : {start.lhand, start.rhand}) {
    EXPECT_GT(hand.x() - pelvis.x(), 0.3);
    EXPECT_LT(std::abs(hand.z() - pelvis.z()), 0.2);
  }
  EXPECT_NEAR(start.lhand.y(), -start.rhand.y(), 1e-9);
  ASSERT_TRUE(sim.advanceTo(2.0).ok);
  const CoSimulationOutputs& later = sim.outputs();
  std::printf(
      "holding pose: hands at (%.3f, +-%.3f, %.3f) m, pelvis at (%.3f, 0, %.3f) m; CoM "
      "moved %.2e m in 2 s\n",
      start.lhand.x(), start.lhand.y(), start.lhand.z(), pelvis.x(), pelvis.z(),
      (later.com - start.com).norm());
  EXPECT_LT((later.com - start.com).norm(), 1e-3);
  EXPECT_LT((later.lhand - start.lhand).norm(), 2e-3);
  EXPECT_FALSE(later.fallen);
}

}  // namespace
}  // namespace vh::test
