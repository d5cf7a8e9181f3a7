// The box carried in both hands (model/partners/box/): equilibrium at the start, the energy
// balance, following hands, a damped step response, no box at mass 0, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "partners/box/box_model.hpp"

namespace vh::box {
namespace {

constexpr double kStep = 1e-3;  // a 1 ms communication step

Hands startHands() {
  Hands h;
  h[0].position = Eigen::Vector3d(0.3, 0.2, 0.9);
  h[1].position = Eigen::Vector3d(0.3, -0.2, 0.9);
  return h;
}

// The hands' inputs for the next step: where their held velocities took them.
void moveOn(Hands& hands, double dt) {
  for (HandInput& h : hands) {
    h.position += dt * h.velocity;
    h.rotation = rotationVector(rotationOf(dt * h.angular_velocity) * rotationOf(h.rotation));
  }
}

TEST(BoxModel, HeldHandsHoldTheBoxAtRestWithHalfTheWeightEach) {
  const BoxParameters p;
  const Hands hands = startHands();
  BoxSimulation box(p);
  box.initialize(hands);
  const Eigen::Vector3d start = box.position();
  EXPECT_NEAR(start.z(), 0.9 - p.mass * p.gravity / (2 * p.stiffness), 1e-15);
  double v_max = 0, w_max = 0, balance_max = 0;
  for (int k = 0; k < 5000; ++k) {  // 5 s
    box.advance(kStep, hands);
    v_max = std::max(v_max, box.velocity().norm());
    w_max = std::max(w_max, box.angularVelocity().norm());
    balance_max = std::max(balance_max, std::fabs(box.energies(hands).balance_error));
  }
  // What we get: |v| about 5e-15 m/s (rounding), |w| 0, balance about 1e-26 J.
  EXPECT_LT(v_max, 1e-12);
  EXPECT_LT(w_max, 1e-12);
  EXPECT_LT((box.position() - start).norm(), 1e-12);
  EXPECT_LT(balance_max, 1e-12);
  for (int i = 0; i < 2; ++i) {
    const Wrench on_hand = box.wrenchOnHand(i, hands);
    EXPECT_NEAR(on_hand.force.z(), -p.mass * p.gravity / 2, 1e-9);
    EXPECT_NEAR(on_hand.force.head<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(on_hand.moment.norm(), 0.0, 1e-9);
  }
}

TEST(BoxModel, AnyStartPoseOfTheHandsIsAnEquilibrium) {
  Hands hands;
  hands[0].position = Eigen::Vector3d(0.45, 0.05, 1.1);   // the line between the hands is yawed
  hands[1].position = Eigen::Vector3d(0.25, -0.3, 0.95);  // and tilted
  hands[0].rotation = Eigen::Vector3d(0.3, -0.5, 1.2);
  hands[1].rotation = Eigen::Vector3d(-2.0, 0.4, 0.1);
  BoxSimulation box{BoxParameters()};
  box.initialize(hands);
  double v_max = 0;
  for (int k = 0; k < 2000; ++k) {
    box.advance(kStep, hands);
    v_max = std::max(v_max, box.velocity().norm() + box.angularVelocity().norm());
  }
  EXPECT_LT(v_max, 1e-9);
  // The box's y axis along the hands' line projected horizontal, z up.
  const Eigen::Matrix3d R = box.rotation();
  Eigen::Vector3d line = hands[0].position - hands[1].position;
  line.z() = 0;
  EXPECT_LT((R.col(1) - line.normalized()).norm(), 1e-12);
  EXPECT_LT((R.col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

TEST(BoxModel, HandsMovingTogetherCarryTheBoxAlong) {
  Hands hands = startHands();
  BoxSimulation box{BoxParameters()};
  box.initialize(hands);
  const Eigen::Vector3d velocity(0.2, -0.1, 0.15);
  double balance_max = 0;
  for (int k = 0; k < 3000; ++k) {
    for (HandInput& h : hands) h.velocity = velocity;
    box.advance(kStep, hands);
    moveOn(hands, kStep);
    balance_max = std::max(balance_max, std::fabs(box.energies(hands).balance_error));
  }
  EXPECT_LT((box.velocity() - velocity).norm(), 1e-6);
  EXPECT_LT(box.angularVelocity().norm(), 1e-6);
  // Still hanging by the sag below the hands' midpoint.
  const Eigen::Vector3d mid = 0.5 * (hands[0].position + hands[1].position);
  EXPECT_LT((box.position() - (mid - box.sag() * Eigen::Vector3d::UnitZ())).norm(), 1e-6);
  const BoxEnergies e = box.energies(hands);
  EXPECT_LT(std::fabs(e.input_jump_work), 1e-9);  // the inputs continue the held velocities
  EXPECT_GT(e.port_work, 0.0);                    // the hands lifted the box
  EXPECT_LT(balance_max, 1e-9);
}

TEST(BoxModel, AStepInOneHandRingsDownAndTheBalanceCloses) {
  const Hands hands = startHands();
  Hands stepped = hands;
  stepped[0].position.x() += 0.01;
  BoxSimulation box{BoxParameters()};
  box.initialize(hands);
  double speed_early = 0, speed_late = 0, balance_max = 0;
  for (int k = 0; k < 3000; ++k) {
    box.advance(kStep, stepped);
    const double speed = box.velocity().norm() + box.angularVelocity().norm();
    if (k < 200) speed_early = std::max(speed_early, speed);
    if (k >= 2000) speed_late = std::max(speed_late, speed);
    balance_max = std::max(balance_max, std::fabs(box.energies(stepped).balance_error));
  }
  EXPECT_GT(speed_early, 1e-2);
  EXPECT_LT(speed_late, 1e-6 * speed_early);
  const BoxEnergies e = box.energies(stepped);
  EXPECT_NEAR(e.input_jump_work, 0.5 * 5000 * 0.01 * 0.01, 1e-12);  // the step's spring energy
  EXPECT_GT(e.dissipated, 0.0);
  EXPECT_LT(balance_max, 1e-8);  // what we get: 4e-10 J
  // At rest again: the box moved half the step, the grips share the weight again.
  EXPECT_NEAR(box.position().x(), 0.305, 1e-6);
}

TEST(BoxModel, TheBalanceClosesUnderShakingHands) {
  Hands hands = startHands();
  BoxSimulation box{BoxParameters()};
  box.initialize(hands);
  double balance_max = 0;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * kStep;
    for (int i = 0; i < 2; ++i) {
      hands[i].velocity =
          Eigen::Vector3d(0.3 * std::sin(7 * t + i), 0.2 * std::cos(5 * t), 0.4 * std::sin(11 * t));
      hands[i].angular_velocity = Eigen::Vector3d(std::sin(3 * t), 0.5 * i, std::cos(4 * t + i));
    }
    box.advance(kStep, hands);
    moveOn(hands, kStep);
    // and the body's hands are not where the held velocities take them: an input jump
    hands[0].position.z() += 1e-5 * std::sin(13 * t);
    balance_max = std::max(balance_max, std::fabs(box.energies(hands).balance_error));
  }
  const BoxEnergies e = box.energies(hands);
  EXPECT_GT(e.dissipated, 1e-3);
  EXPECT_GT(std::fabs(e.input_jump_work), 0.0);
  EXPECT_LT(balance_max, 1e-8);
  EXPECT_NEAR(Eigen::Quaterniond(box.rotation()).norm(), 1.0, 1e-15);
  EXPECT_LT((box.rotation().transpose() * box.rotation() - Eigen::Matrix3d::Identity()).norm(),
            1e-14);
}

// The defaults' reason: coupled at a 1 ms communication step to two 0.5 kg hands (each on the
// body's hand gains, 400 N/m and 40 N.s/m, with its weight and half the box's fed forward), the
// box and the hands exchange held wrench and held pose (a Jacobi master) and a push rings down.
TEST(BoxModel, CoupledToHalfKilogramHandsAtOneMillisecondAPushRingsDown) {
  const BoxParameters p;
  const double hand_mass = 0.5, kp = 400.0, kd = 40.0;
  Hands hands = startHands();
  const Hands rest = hands;
  BoxSimulation box(p);
  box.initialize(hands);
  hands[0].velocity = Eigen::Vector3d(0.2, 0.0, -0.1);  // the push: the left hand moves off
  double speed_early = 0, speed_late = 0;
  for (int k = 0; k < 4000; ++k) {
    const std::array<Wrench, 2> on_hand = {box.wrenchOnHand(0, hands), box.wrenchOnHand(1, hands)};
    box.advance(kStep, hands);     // the box with the hands held
    for (int i = 0; i < 2; ++i) {  // the hands with the box's wrench held: 10 substeps
      HandInput& h = hands[i];
      for (int n = 0; n < 10; ++n) {
        const Eigen::Vector3d force =
            on_hand[i].force + kp * (rest[i].position - h.position) - kd * h.velocity +
            (hand_mass + p.mass / 2) * p.gravity * Eigen::Vector3d::UnitZ() -
            hand_mass * p.gravity * Eigen::Vector3d::UnitZ();
        h.velocity += kStep / 10 * force / hand_mass;
        h.position += kStep / 10 * h.velocity;
      }
    }
    const double speed = box.velocity().norm() + hands[0].velocity.norm();
    if (k < 100) speed_early = std::max(speed_early, speed);
    if (k >= 3000) speed_late = std::max(speed_late, speed);
  }
  EXPECT_GT(speed_early, 0.1);
  EXPECT_LT(speed_late, 1e-6 * speed_early);  // what we get: 0.19 m/s, 3 s later 1e-10 m/s
  EXPECT_LT((hands[0].position - rest[0].position).norm(), 1e-6);
}

TEST(BoxModel, MassZeroIsNoBox) {
  BoxParameters p;
  p.mass = 0.0;
  Hands hands = startHands();
  BoxSimulation box(p);
  box.initialize(hands);
  hands[0].velocity = Eigen::Vector3d(1, 2, 3);
  hands[1].position.x() += 0.2;
  for (int k = 0; k < 100; ++k) box.advance(kStep, hands);
  for (int i = 0; i < 2; ++i) {
    const Wrench w = box.wrenchOnHand(i, hands);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(w.force[a], 0.0);
      EXPECT_EQ(w.moment[a], 0.0);
    }
  }
  const BoxEnergies e = box.energies(hands);
  EXPECT_EQ(e.kinetic + e.potential + e.spring + e.port_work + e.balance_error, 0.0);
  EXPECT_EQ(substepProblem(p, hands), "");
}

TEST(BoxModel, TheSameInputsGiveTheSameBits) {
  const auto run = [] {
    Hands hands = startHands();
    BoxSimulation box{BoxParameters()};
    box.initialize(hands);
    for (int k = 0; k < 500; ++k) {
      hands[1].velocity = Eigen::Vector3d(0.1 * std::sin(0.01 * k), 0, 0.05);
      box.advance(0.0037, hands);
      moveOn(hands, 0.0037);
    }
    return std::make_pair(box.position(), box.velocity());
  };
  const auto a = run(), b = run();
  EXPECT_EQ(std::memcmp(a.first.data(), b.first.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(std::memcmp(a.second.data(), b.second.data(), sizeof(double) * 3), 0);
}

TEST(BoxModel, SubstepsFollowTheFastestModeAndTooFastOnesAreNamed) {
  BoxParameters p;
  EXPECT_EQ(substepFor(p, startHands()), p.max_substep);  // the defaults: 65 rad/s at most
  p.mass = 0.1;
  p.size = Eigen::Vector3d(0.05, 0.05, 0.05);
  EXPECT_LT(substepFor(p, startHands()), 1e-5);
  EXPECT_GE(substepFor(p, startHands()), kMinSubstep);
  EXPECT_EQ(substepProblem(p, startHands()), "");
  p.mass = 1e-3;
  p.stiffness = 1e6;
  const std::string why = substepProblem(p, startHands());
  EXPECT_NE(why.find("box.mass = 0.001 kg"), std::string::npos) << why;
  EXPECT_EQ(substepProblem(BoxParameters(), startHands()), "");
}

TEST(BoxModel, RotationVectorsRoundTrip) {
  for (const Eigen::Vector3d& r : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e-9, 0, 0),
                                   Eigen::Vector3d(0.3, -1.2, 0.7), Eigen::Vector3d(0, 3.1, 0)})
    EXPECT_LT((rotationVector(rotationOf(r)) - r).norm(), 1e-12) << r.transpose();
}

}  // namespace
}  // namespace vh::box
