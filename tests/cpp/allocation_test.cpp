// The loops allocate nothing: malloc is interposed in this test binary (glibc) and counted
// while a test's loop runs. Built only without the sanitizers, which interpose malloc themselves.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "contact/geometry/broad_phase.hpp"
#include "model_fixture.hpp"
#include "plant/plant_newton.hpp"
#include "plant/standing_posture.hpp"
#include "qp_engines.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/scenario.hpp"
#include "solver/support_region.hpp"

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* __libc_calloc(std::size_t count, std::size_t size);
extern "C" void* __libc_realloc(void* pointer, std::size_t size);

namespace {
thread_local bool counting = false;  // test-only state: which thread's allocations to count
thread_local long allocations = 0;
}  // namespace

extern "C" void* malloc(std::size_t size) {
  if (counting) ++allocations;
  return __libc_malloc(size);
}
extern "C" void* calloc(std::size_t count, std::size_t size) {
  if (counting) ++allocations;
  return __libc_calloc(count, size);
}
extern "C" void* realloc(void* pointer, std::size_t size) {
  if (counting) ++allocations;
  return __libc_realloc(pointer, size);
}

namespace vh::test {
namespace {

// Allocations made by f().
template <class F>
long allocationsOf(F f) {
  allocations = 0;
  counting = true;
  f();
  counting = false;
  return allocations;
}

TEST(NoAllocation, PlantRightHandSideJacobianAndNewtonSystem) {
  const Plant plant(virtualHuman(), PlantParameters());
  PlantData data(plant);
  const Eigen::VectorXd y = standingState(plant, data, standingPosture(plant.model));
  PlantInputs inputs(plant);
  staticHoldingTorques(plant, data, y, inputs.tau);
  Eigen::VectorXd ydot(plant.layout.size);
  Eigen::MatrixXd J(plant.layout.size, plant.layout.size);
  PlantNewtonSystem newton(plant);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(plant.layout.size);
  EXPECT_EQ(allocationsOf([&] {
              for (int k = 0; k < 100; ++k) plantDerivative(plant, data, inputs, y, ydot);
            }),
            0);
  EXPECT_EQ(allocationsOf([&] {
              for (int k = 0; k < 10; ++k)
                plantJacobian(plant, data, inputs, y, newton.jacobian, J);
            }),
            0);
  EXPECT_EQ(allocationsOf([&] {
              for (int k = 0; k < 10; ++k) {
                evaluatePlantJacobian(plant, data, inputs, y, newton.jacobian);
                setupPlantNewton(plant, newton, 1e-3);
                solvePlantNewton(plant, newton, x);
              }
            }),
            0);
}

// With each QP engine: CVODE and the plant never allocate; the controller does not with DAQP's
// active set (its workspace is set up once), and NLopt's SLSQP mallocs its work array once per
// nlopt_optimize call, i.e. once per period. With the default contact margin S1's QPs have the
// equalities active only; with 65 N friction faces enter and leave the solution (DAQP adds and
// drops constraints, our KKT check fits many multipliers).
class NoAllocationWithEngine : public ::testing::TestWithParam<QpEngine> {};

TEST_P(NoAllocationWithEngine, ClosedLoopPeriods) {
  const Plant plant(virtualHuman(), PlantParameters());
  for (double margin : {5.0, 65.0}) {
    ControllerParameters parameters;
    parameters.qp_engine = GetParam();
    parameters.contact_margin = margin;
    ClosedLoop loop(plant, parameters, PlantSimulatorOptions());
    const ControllerTargets targets = scenarioTargets(Scenario::kFront, loop);
    for (int k = 0; k < 5; ++k)
      ASSERT_TRUE(loop.step(targets, true).ok);  // CVODE's first-use allocations
    long control = 0, recompute = 0, plant_steps = 0, iterations = 0;
    constexpr int kPeriods = 150;
    for (int k = 0; k < kPeriods; ++k) {
      control += allocationsOf([&] {
        const QpResult& qp = loop.control(targets, true).qp;
        ASSERT_EQ(qp.status, QpStatus::kSolved);
        iterations += qp.iterations;
      });
      // A second control() at the same instant (new inputs at a control instant): from the
      // same warm start again.
      recompute += allocationsOf([&] { loop.control(targets, true); });
      plant_steps += allocationsOf([&] { ASSERT_TRUE(loop.advance().ok); });
    }
    EXPECT_EQ(plant_steps, 0) << "CVODE, the plant and its restarts at torque jumps";
    std::printf(
        "[ info ] %s, contact margin %g N: %ld allocations in %d control periods (%ld QP "
        "iterations; and %ld allocations in their recomputations), %ld in the plant\n",
        qpEngineName(GetParam()), margin, control, kPeriods, iterations, recompute, plant_steps);
    if (GetParam() == QpEngine::kActiveSet) {
      EXPECT_EQ(control, 0) << "the controller with DAQP";
      EXPECT_EQ(recompute, 0);
    } else {
      EXPECT_LE(control, kPeriods) << "NLopt's SLSQP: its work array, once per nlopt_optimize";
      EXPECT_LE(recompute, kPeriods);
    }
  }
}

// The contact geometry: every pair type, touching, and the broad phase into a reserved list.
TEST(NoAllocation, ContactGeometry) {
  BodyShapes body;
  body.spheres = {{{0.0, 0.0, 0.05}, 0.06}};
  body.capsules = {{{0.0, 0.0, 0.05}, {0.3, 0.0, 0.05}, 0.06}};
  body.boxes = {{Eigen::Matrix3d::Identity(), {0.1, 0.0, 0.029}, {0.13, 0.05, 0.03}}};
  Surfaces scene;
  scene.planes = {{Eigen::Vector3d::UnitZ(), 0.0}};
  scene.boxes = {{Eigen::Matrix3d::Identity(), {0.0, 0.0, -0.1}, {1.0, 1.0, 0.1}}};
  std::vector<ShapePair> pairs;
  pairs.reserve(6);
  const GeometryTolerances tol;
  Contacts out;
  int candidates = 0;
  EXPECT_EQ(allocationsOf([&] {
              listPairs(body, scene, 0.01, pairs);
              for (const ShapePair& pair : pairs) {
                collide(body, scene, pair, tol, out);
                candidates += out.size();
              }
            }),
            0);
  EXPECT_EQ(pairs.size(), 6u);
  EXPECT_EQ(candidates, 2 * (1 + 2 + 4));
}

INSTANTIATE_TEST_SUITE_P(Engines, NoAllocationWithEngine, bothQpEngines(), qpEngineTestName);

// The support region, once its workspace and result are sized: DAQP's LP workspace is set up
// once, the projection's lists and the polygons are preallocated.
TEST(NoAllocation, SupportRegion) {
  SupportRegionWorkspace workspace(8, 64, SupportRegionOptions());
  SupportRegion region(64);
  std::vector<SupportContact> contacts(6);
  for (int i = 0; i < 6; ++i) {
    contacts[i].position = Eigen::Vector3d(0.1 * i, 0.05 * (i % 3), 0.03 * i);
    contacts[i].normal = Eigen::Vector3d(0.1 * (i % 2), -0.05 * i, 1.0).normalized();
    contacts[i].friction = 0.5;
  }
  computeSupportRegion(contacts, 70.0, 9.81, workspace, region);
  ASSERT_EQ(region.status, SupportRegionStatus::kPolygon);
  EXPECT_EQ(allocationsOf([&] {
              for (int k = 0; k < 5; ++k)
                computeSupportRegion(contacts, 70.0, 9.81, workspace, region);
            }),
            0);
}

}  // namespace
}  // namespace vh::test
