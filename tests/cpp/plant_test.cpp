// The plant: contacts, CVODE integration, energy bookkeeping (issue: standing on the ground).
#include <cmath>
#include <cstdio>
#include <limits>

#include "contact/ground_contact.hpp"
#include "dynamics/center_of_mass.hpp"
#include "dynamics/energy.hpp"
#include "plant/standing_posture.hpp"
#include "plant_fixture.hpp"

namespace vh::test {
namespace {

double energyScale(const Plant& plant) {  // m g h with h the standing CoM height
  return plant.model.total_mass * plant.params.gravity.norm() * 1.0;
}

TEST(GroundContact, NormalForceNeverPullsAndFrictionIsBounded) {
  const ContactParameters p;
  ContactPointState s{{0.0, 0.0, 0.001}, {0.0, 0.0, 0.0}, {0.0, 0.0}};
  EXPECT_EQ(groundContact(p, s).force.norm(), 0.0) << "above the ground: no force";
  s.position.z() = -0.0005;
  s.velocity.z() = 10.0;  // leaving fast: damping would pull
  EXPECT_EQ(groundContact(p, s).normal_force, 0.0);
  s.velocity.z() = 0.0;
  const ContactResponse r = groundContact(p, s);
  EXPECT_NEAR(r.normal_force, p.stiffness * std::pow(0.0005, 1.5), 1e-9);
  EXPECT_NEAR(staticPenetration(p, r.normal_force), 0.0005, 1e-15);
  s.position.x() = 0.01;  // far past the elastic limit: Coulomb bound, anchor dragged
  const ContactResponse slide = groundContact(p, s);
  EXPECT_NEAR(slide.force.head<2>().norm(), p.friction * slide.normal_force, 1e-9);
  EXPECT_LT(slide.force.x(), 0.0);
  EXPECT_GT(slide.anchor_rate.x(), 0.0);
  s.position.x() =
      0.5 * 0.7 * p.friction * r.normal_force / p.tangential_stiffness;  // below breakaway
  s.velocity.x() = 0.01;
  EXPECT_EQ(groundContact(p, s).anchor_rate.norm(), 0.0)
      << "true stiction: the anchor does not creep";
}

TEST(Plant, ZeroGravityFreeFlightConservesEnergyAndMomentum) {
  PlantParameters params;
  params.gravity.setZero();
  params.stops.stiffness = 0.0;  // no stops: the joints are free, energy is only kinetic
  params.stops.damping = 0.0;
  params.stops.overspeed_damping = 0.0;
  const Plant plant(virtualHuman(), params);
  PlantData data(plant);
  std::mt19937_64 rng(21);
  std::normal_distribution<double> normal;
  Eigen::VectorXd y0 = Eigen::VectorXd::Zero(plant.layout.size);
  y0.head(plant.model.nq) = plant.model.neutralConfiguration();
  y0[2] = 10.0;  // far above the ground
  for (int k = 0; k < plant.model.nv; ++k) y0[plant.layout.v + k] = 0.5 * normal(rng);
  PlantSimulatorOptions options = accurateOptions();
  options.integrator.rtol = 1e-10;
  options.integrator.atol = 1e-12;
  PlantSimulator sim(plant, options);
  sim.reset(0.0, y0);
  const StateLayout& s = plant.layout;
  const double e0 =
      kineticEnergy(plant.model, data.dyn, y0.segment(s.q, s.nq), y0.segment(s.v, s.nv));
  const Vector6 h0 =
      spatialMomentum(plant.model, data.dyn, y0.segment(s.q, s.nq), y0.segment(s.v, s.nv));
  runFor(sim, 2.0, [](PlantSimulator&, PlantInputs&) {});
  Eigen::VectorXd q = sim.state().segment(s.q, s.nq);
  q.segment<4>(3).normalize();
  const double e1 = kineticEnergy(plant.model, data.dyn, q, sim.state().segment(s.v, s.nv));
  const Vector6 h1 = spatialMomentum(plant.model, data.dyn, q, sim.state().segment(s.v, s.nv));
  EXPECT_LT(std::abs(e1 - e0) / e0, 1e-6) << e0 << " -> " << e1;
  EXPECT_LT((h1 - h0).norm() / h0.norm(), 1e-6) << h0.transpose() << " -> " << h1.transpose();
  EXPECT_LT(std::abs(sim.state().segment<4>(s.q + 3).norm() - 1.0), 1e-9) << "quaternion kept unit";
}

TEST(Plant, StandingStateIsStaticEquilibrium) {
  const Plant plant(virtualHuman(), PlantParameters());
  PlantData data(plant);
  const Eigen::VectorXd y0 = standingState(plant, data, standingPosture(plant.model));
  PlantInputs inputs(plant);
  staticHoldingTorques(plant, data, y0, inputs.tau);
  Eigen::VectorXd ydot(plant.layout.size);
  ASSERT_EQ(plantDerivative(plant, data, inputs, y0, ydot), 0);
  EXPECT_LT(ydot.segment(plant.layout.v, plant.model.nv).lpNorm<Eigen::Infinity>(), 1e-9);
  double total = 0.0;
  for (int j = 0; j < plant.contactCount(); ++j) {
    const double f = data.contacts[j].normal_force;
    if (j < kSoleContactCount) {
      EXPECT_GT(f, 0.0) << plant.contacts[j].name;
    } else {
      EXPECT_EQ(f, 0.0) << plant.contacts[j].name << " touches the ground standing";
    }
    total += f;
  }
  EXPECT_NEAR(total, plant.model.total_mass * 9.81, 1e-9 * total);
}

TEST(Plant, DropFromFiveCentimetresLandsAndSettles) {
  const Plant plant(virtualHuman(), PlantParameters());
  PlantSimulator sim(plant, accurateOptions());
  Eigen::VectorXd y0 = standingState(plant, sim.data(), standingPosture(plant.model));
  const PostureHold hold(plant, sim.data(), y0);
  y0[plant.layout.q + 2] += 0.05;
  sim.reset(0.0, y0);
  ASSERT_FALSE(sim.evaluate().contacts[0].normal_force > 0.0) << "starts in the air";
  runFor(sim, 5.0, hold);  // the sway after the landing decays in about 4 s
  ASSERT_FALSE(sim.balance().fallen);
  // Settled: the contact law carries the weight.
  const PlantData& d = sim.evaluate();
  double total = 0.0, mean_depth = 0.0;
  for (int j = 0; j < kSoleContactCount; ++j) {
    total += d.contacts[j].normal_force;
    mean_depth += -d.points[j].position.z() / kSoleContactCount;
  }
  const double weight = plant.model.total_mass * 9.81;
  EXPECT_NEAR(total, weight, 0.01 * weight);
  const double law_depth = staticPenetration(plant.params.contact, weight / kSoleContactCount);
  EXPECT_NEAR(mean_depth, law_depth, 0.10 * law_depth) << "static penetration vs the contact law";
  std::printf(
      "settled: mean penetration %.4f mm, contact law %.4f mm, energy balance error %.2e J\n",
      1e3 * mean_depth, 1e3 * law_depth, sim.energyBalanceError());
  // Then stands: the corners drift less than 1 mm over 5 s.
  std::array<Eigen::Vector3d, kSoleContactCount> before;
  for (int j = 0; j < kSoleContactCount; ++j) before[j] = d.points[j].position;
  runFor(sim, 5.0, hold);
  double drift = 0.0;
  for (int j = 0; j < kSoleContactCount; ++j)
    drift = std::max(drift, (sim.evaluated().points[j].position - before[j]).norm());
  EXPECT_LT(drift, 1e-3);
  EXPECT_FALSE(sim.balance().fallen);
  EXPECT_LT(std::abs(sim.energyBalanceError()), 1e-4 * energyScale(plant));
}

TEST(Plant, EnergyBalanceWithRandomJointTorques) {
  const Plant plant(virtualHuman(), PlantParameters());
  PlantSimulator sim(plant, PlantSimulatorOptions());  // default tolerances
  const Eigen::VectorXd y0 = standingState(plant, sim.data(), standingPosture(plant.model));
  const PostureHold hold(plant, sim.data(), y0);
  sim.reset(0.0, y0);
  std::mt19937_64 rng(31);
  std::normal_distribution<double> normal;
  runFor(sim, 3.0, [&](PlantSimulator& s, PlantInputs& inputs) {
    hold(s, inputs);
    for (int j = 0; j < plant.model.nActuated(); ++j)
      inputs.tau[j] += 5.0 * normal(rng);  // jumps every period
  });
  const PlantEnergies e = sim.energies();
  std::printf(
      "random torques: actuator work %.3f J, contact %.3f J, stops %.3f J, balance error %.2e J\n",
      e.work[kActuatorWork], e.work[kContactWork], e.work[kJointStopWork],
      sim.energyBalanceError());
  EXPECT_GT(std::abs(e.work[kActuatorWork]), 1e-3) << "the torques did work";
  EXPECT_LT(std::abs(sim.energyBalanceError()), 1e-4 * energyScale(plant));
}

// Pushes the held body at the pelvis with a horizontal force of `fraction` times mu m g, with a
// low mu so that the push that slides it does not tip it over. Returns the feet's travel.
double pushedTravel(double fraction, double* slip,
                    const PlantSimulatorOptions& options = PlantSimulatorOptions()) {
  PlantParameters params;
  params.contact.friction = 0.05;
  const Plant plant(virtualHuman(), params);
  PlantSimulator sim(plant, options);
  const Eigen::VectorXd y0 = standingState(plant, sim.data(), standingPosture(plant.model));
  const PostureHold hold(plant, sim.data(), y0);
  sim.reset(0.0, y0);
  const double push = fraction * params.contact.friction * plant.model.total_mass * 9.81;
  runFor(sim, 1.0, [&](PlantSimulator& s, PlantInputs& inputs) {
    hold(s, inputs);
    inputs.interaction.pelvis_force = Eigen::Vector3d(push, 0.0, 0.0);
  });
  EXPECT_FALSE(sim.balance().fallen);
  EXPECT_LT(std::abs(sim.energyBalanceError()), 1e-4 * energyScale(plant));
  *slip = sim.balance().slip_max;
  // travel of the feet (the body above leans on its compliant joint servo)
  const PlantData& end = sim.evaluate();
  PlantData start(plant);
  evaluateContacts(plant, start, y0);
  double travel = 0.0;
  for (int j = 0; j < kSoleContactCount; ++j)
    travel = std::max(travel, end.points[j].position.x() - start.points[j].position.x());
  return travel;
}

TEST(Plant, PushBelowFrictionLimitHolds) {
  // The worst corner carries 90 % of its friction limit, past the bristle's 70 % breakaway, so
  // its anchor moves a little (pre-sliding): 4.2e-6 m converged (rtol 1e-8 and 1e-10 agree).
  // Resolving that needs rtol 1e-6 (4.9e-6 m); the plant's default 1e-4 gives 1.5e-5 m.
  PlantSimulatorOptions options;
  options.integrator.rtol = 1e-6;
  options.integrator.atol = 1e-8;
  double slip = 0.0;
  const double travel = pushedTravel(0.5, &slip, options);
  EXPECT_LT(std::abs(travel), 1e-3);
  EXPECT_LT(slip, 1e-5) << "stiction: no slip below the limit";
}

TEST(Plant, PushAboveFrictionLimitSlides) {
  double slip = 0.0;
  const double travel = pushedTravel(1.5, &slip);
  EXPECT_GT(travel, 0.05);  // (1.5 - 1) mu g / 2 * 1 s^2 = 0.12 m for a rigid slide
  EXPECT_GT(slip, 0.05);
}

// The lowest point of the whole body (its contact points) at state y.
double lowestPoint(const Plant& plant, PlantData& data, const Eigen::VectorXd& y) {
  evaluateContacts(plant, data, y);
  double lowest = std::numeric_limits<double>::infinity();
  for (const ContactPointState& p : data.points) lowest = std::min(lowest, p.position.z());
  return lowest;
}

TEST(Plant, BodyDroppedLyingFlatLandsOnItsBackAndSettles) {
  // The standing posture turned onto its back (pitched -90 degrees about y), its lowest point
  // 0.2 m above the ground, at rest; the joints only damped inside the plant, as the relaxed
  // controller does after a fall. It lands on the trunk, head, arms and heels.
  const Plant plant(virtualHuman(), PlantParameters());
  PlantSimulator sim(plant, PlantSimulatorOptions());  // default tolerances
  PlantData work(plant);
  Eigen::VectorXd y0 = standingState(plant, work, standingPosture(plant.model));
  const Eigen::Quaterniond lying(Eigen::AngleAxisd(-0.5 * M_PI, Eigen::Vector3d::UnitY()));
  y0.segment<4>(plant.layout.q + 3) = lying.coeffs();
  y0[plant.layout.q + 2] = 0.0;
  y0[plant.layout.q + 2] = 0.2 - lowestPoint(plant, work, y0);
  for (int j = 0; j < plant.contactCount(); ++j)  // bristles unstretched
    y0.segment<2>(plant.layout.anchors + 2 * j) = work.points[j].position.head<2>();
  ASSERT_NEAR(lowestPoint(plant, work, y0), 0.2, 1e-12);
  const JointPostureGains gains = postureGainsFromInertia(
      plant.model, work.dyn, y0.segment(plant.layout.q, plant.model.nq), 4.0, 1.0);
  sim.reset(0.0, y0);
  double deepest = 0.0, first_touch = -1.0;
  int touching = 0;
  runFor(sim, 2.0, [&](PlantSimulator& s, PlantInputs& inputs) {
    inputs.servo_damping = gains.damping;
    const PlantData& d = s.evaluated();
    deepest = std::max(deepest, deepestContact(plant, d));
    if (first_touch < 0.0 && s.balance().body_contacts > 0) first_touch = s.time();
    touching = s.balance().body_contacts;
  });
  const PlantEnergies e = sim.energies();
  std::printf(
      "dropped lying flat from 0.2 m: first touch at %.2f s, %d spheres on the ground at 2 s, "
      "deepest %.1f mm, kinetic energy %.3g J, energy balance error %.2e J\n",
      first_touch, touching, 1e3 * deepest, e.kinetic, sim.energyBalanceError());
  EXPECT_NEAR(first_touch, std::sqrt(2.0 * 0.2 / 9.81), 0.02);  // free fall, sampled at 10 ms
  EXPECT_GE(touching, 4);
  EXPECT_LT(e.kinetic, 1.0);
  EXPECT_LT(deepest, 0.02);
  EXPECT_TRUE(sim.balance().fallen) << "the pelvis lies below its threshold";
  EXPECT_LT(std::abs(sim.energyBalanceError()), 1e-3 * energyScale(plant));
}

TEST(Plant, StandsFiveSecondsOnGravityCompensationAlone) {
  // tau = g_act(q) - (J_c(q)^T f_c)_act with the static contact forces, updated every period,
  // no feedback on the posture: the upright equilibrium is unstable (an inverted pendulum), so
  // this stands for 5 s only if the initial equilibrium and the torques are exact.
  const Plant plant(virtualHuman(), PlantParameters());
  PlantSimulator sim(plant, accurateOptions());
  const Eigen::VectorXd y0 =
      standingState(plant, sim.data(), Eigen::VectorXd::Zero(plant.model.nActuated()));
  sim.reset(0.0, y0);
  PlantData work(plant);
  const ContactForces static_forces = contactForces(plant, work, y0);
  const Vector3 com0 = sim.data().dyn.com;
  runFor(sim, 5.0, [&](PlantSimulator& s, PlantInputs& inputs) {
    gravityCompensationTorques(plant, work, s.state(), static_forces, inputs.tau);
  });
  EXPECT_FALSE(sim.balance().fallen);
  EXPECT_LT((sim.evaluated().dyn.com - com0).norm(), 1e-3);
  EXPECT_LT(sim.balance().slip_max, 1e-3);
}

}  // namespace
}  // namespace vh::test
