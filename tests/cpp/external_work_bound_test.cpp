// What the energy bound keeps when a partner does work on the body (docs/energy_bound.md,
// "When a partner does work"): between control instants the bounded storage S rises by at most
// the port work the partner did over the period (EB-12), so a passive partner (cumulative port
// work <= 0, a damper at the pelvis) leaves every domain as safe as a passive world, and an
// active one (a push along the motion) can raise S by what it injects, and no more.
#include <algorithm>
#include <cstdio>

#include "dynamics/center_of_mass.hpp"
#include "dynamics/kinematics.hpp"
#include "model_fixture.hpp"
#include "simulation/scenario.hpp"

namespace vh::test {
namespace {

const Plant& plantOnce() {
  static const Plant plant(virtualHuman(), PlantParameters());
  return plant;
}

struct PartnerRun {
  double worst_excess = -1e300;            // max over periods of storage rise - port work, J
  double worst_rise_unaccounted = -1e300;  // storage rise alone, J (after the first period)
  double port_work = 0.0;                  // total, J
  double max_cumulative_port_work = -1e300;
  double max_com_distance = 0.0;
  double radius = 0.0;
};

// S1 with the constraint for `duration`, the master stepping 1 ms and setting the pelvis force
// from `partner(pelvis velocity)` before each step.
template <class Partner>
PartnerRun runWithPartner(Partner partner, double duration) {
  const Plant& plant = plantOnce();
  ClosedLoop loop(plant, ControllerParameters(), PlantSimulatorOptions());
  const Controller& controller = loop.controller();
  const ControllerTargets targets = scenarioTargets(Scenario::kFront, loop);
  Data kinematics(plant.model);
  TaskState state;
  TaskGoals held;
  PartnerRun run;
  run.radius = controller.params.domain_radius;
  const auto work = [&](WorkTerm term) { return loop.state()[plant.layout.work + term]; };
  double storage_before = 0.0, stop_before = 0.0, port_before = 0.0;
  const int periods = static_cast<int>(duration / loop.period());
  for (int k = 0; k <= periods; ++k) {
    const ControllerOutput& out = loop.control(targets, true);
    if (k > 0) {
      const Eigen::VectorXd q_unit = loop.controlData().q;  // normalized at this instant
      forwardKinematics(plant.model, kinematics, q_unit);
      updateFramePlacements(plant.model, kinematics);
      kinematics.com = centerOfMass(plant.model, kinematics, q_unit);
      fillTaskState(controller, kinematics, q_unit, state);
      // As in Scenarios/EveryLevel: what the plant's joint stops give back is not the
      // controller's.
      const double stop_returned = std::max(0.0, work(kJointStopWork) - stop_before);
      const double rise = boundedStorage(controller, out.kinetic_energy, state, held) -
                          storage_before - stop_returned;
      const double port = work(kExternalWork) - port_before;
      if (k > 1) {
        run.worst_excess = std::max(run.worst_excess, rise - port);
        run.worst_rise_unaccounted = std::max(run.worst_rise_unaccounted, rise);
      }
    }
    run.max_com_distance = std::max(run.max_com_distance, (out.com - targets.com).norm());
    fillHeldGoals(out, held);
    storage_before = out.constraint.level_theta[out.constraint.levels - 1];
    stop_before = work(kJointStopWork);
    port_before = work(kExternalWork);
    if (k == periods) break;
    for (int sub = 1; sub <= 10; ++sub) {  // a 1 ms master inside the 10 ms period
      const PlantData& data = loop.plant().evaluate();
      const Eigen::Vector3d pelvis_velocity =
          data.dyn.oMi[0].R * loop.state().segment<3>(plant.layout.v);
      InteractionWrenches w;
      w.pelvis_force = partner(pelvis_velocity);
      loop.setInteraction(w);
      const double t_out =
          sub == 10 ? loop.periodEnd() : loop.periodStart() + 0.1 * sub * loop.period();
      EXPECT_TRUE(loop.advanceTo(t_out).ok);
      run.max_cumulative_port_work = std::max(run.max_cumulative_port_work, work(kExternalWork));
    }
  }
  run.port_work = work(kExternalWork);
  return run;
}

// A push along the body's forward lean (35 N forward) does positive work: the storage rises in a
// period by far more than the passive world's tolerance (1e-5 J, Scenarios/EveryLevel), and by
// no more than that period's port work plus it. (At 40 N the body rocks on its soles, and the
// torques held over the period add up to 2.7 mJ beyond the port work in a period.)
TEST(ExternalWorkBound, StorageRisesByAtMostThePortWork) {
  const PartnerRun run =
      runWithPartner([](const Eigen::Vector3d&) { return Eigen::Vector3d(35.0, 0.0, 0.0); }, 3.0);
  std::printf(
      "active partner: port work %.4f J; storage rise per period at most %.2e J, minus "
      "the period's port work at most %.2e J; CoM up to %.1f mm from its target\n",
      run.port_work, run.worst_rise_unaccounted, run.worst_excess, 1e3 * run.max_com_distance);
  EXPECT_GT(run.port_work, 0.05);
  EXPECT_GT(run.worst_rise_unaccounted, 1e-2);  // the partner's work shows in the storage
  EXPECT_LT(run.worst_excess, 1e-5);            // ... and is all the storage gains
}

// A damper at the pelvis (200 N s/m) takes energy and gives none: its cumulative port work stays
// <= 0, and S1's CoM stays inside its sphere as with no partner.
TEST(ExternalWorkBound, PassivePartnerKeepsTheDomain) {
  const PartnerRun run = runWithPartner([](const Eigen::Vector3d& v) { return -200.0 * v; }, 3.0);
  std::printf(
      "passive partner: port work %.4f J (cumulative at most %.2e J); storage rise minus "
      "port work at most %.2e J; CoM up to %.1f mm (radius %.0f mm)\n",
      run.port_work, run.max_cumulative_port_work, run.worst_excess, 1e3 * run.max_com_distance,
      1e3 * run.radius);
  EXPECT_LE(run.max_cumulative_port_work, 0.0);
  EXPECT_LT(run.worst_excess, 1e-5);
  EXPECT_LT(run.max_com_distance, run.radius);
}

}  // namespace
}  // namespace vh::test
