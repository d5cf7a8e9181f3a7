// Times the dynamics algorithms on random states of the virtual human (figures, not a test).
//
//   vh_dynamics_benchmark [URDF] [--json] [--seconds S]
//
// Prints one line "name microseconds_per_call" per algorithm (or one JSON object with --json):
// the median over several batches, each batch cycling through the same precomputed states.
// --seconds is the time budget per algorithm (default 0.3; small values suit valgrind).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "dynamics/aba.hpp"
#include "dynamics/center_of_mass.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/jacobians.hpp"
#include "dynamics/rnea.hpp"
#include "multibody/urdf_loader.hpp"

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kNumStates = 100;
constexpr int kNumBatches = 7;  // odd, so the median is one batch's figure

struct State {
  Eigen::VectorXd q, v, a, tau;
};

struct Result {
  std::string name;
  double microseconds;
};

// Runs `call` on states [0, n) cyclically; returns the elapsed seconds.
template <typename Call>
double runCalls(const std::vector<State>& states, long n, Call& call) {
  const Clock::time_point start = Clock::now();
  for (long k = 0; k < n; ++k) call(states[static_cast<std::size_t>(k % kNumStates)]);
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Median microseconds per call. The batch size is calibrated first so that all batches together
// take about `budget` seconds, which keeps clock resolution and call overhead negligible.
template <typename Call>
double timeAlgorithm(const std::vector<State>& states, double budget, Call call) {
  long n = kNumStates;
  double elapsed = runCalls(states, n, call);  // also warms caches and branch predictors
  while (elapsed < 0.01 * budget && n < (1L << 40)) {
    n *= 2;
    elapsed = runCalls(states, n, call);
  }
  const double per_call = elapsed / static_cast<double>(n);
  const long batch = std::max(1L, static_cast<long>(budget / kNumBatches / per_call));
  std::vector<double> samples;
  for (int b = 0; b < kNumBatches; ++b)
    samples.push_back(1e6 * runCalls(states, batch, call) / static_cast<double>(batch));
  std::nth_element(samples.begin(), samples.begin() + kNumBatches / 2, samples.end());
  return samples[kNumBatches / 2];
}

int run(const std::string& urdf, bool json, double budget) {
  const vh::Model model = vh::loadUrdfModel(urdf);
  vh::Data data(model);

  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<State> states(kNumStates);
  for (State& s : states) {
    s.q = vh::randomConfiguration(model, rng);
    s.v = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return unit(rng); });
    s.a = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return unit(rng); });
    s.tau = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 10.0 * unit(rng); });
  }

  const char* frame_names[] = {"lhand",    "rhand",    "lfoot_c1", "lfoot_c2", "lfoot_c3",
                               "lfoot_c4", "rfoot_c1", "rfoot_c2", "rfoot_c3", "rfoot_c4"};
  std::vector<int> frames;
  std::vector<vh::Matrix6x> frame_jacobians;
  for (const char* name : frame_names) {
    frames.push_back(model.frameId(name));
    frame_jacobians.emplace_back(vh::Matrix6x::Zero(6, model.nv));
  }

  // Every call folds one output entry into `sink`, printed at the end, so that the compiler
  // cannot drop the work.
  double sink = 0.0;
  std::vector<Result> results;
  results.push_back({"rnea", timeAlgorithm(states, budget, [&](const State& s) {
                       sink += vh::rnea(model, data, s.q, s.v, s.a)[0];
                     })});
  results.push_back({"crba", timeAlgorithm(states, budget, [&](const State& s) {
                       sink += vh::crba(model, data, s.q)(0, 0);
                     })});
  results.push_back({"aba", timeAlgorithm(states, budget, [&](const State& s) {
                       sink += vh::aba(model, data, s.q, s.v, s.tau)[0];
                     })});
  // Jacobian of the centre of mass only (it also yields the CoM position), as
  // pinocchio.jacobianCenterOfMass.
  results.push_back({"com_jacobian", timeAlgorithm(states, budget, [&](const State& s) {
                       vh::jacobianCenterOfMass(model, data, s.q);
                       sink += data.Jcom(0, 0);
                     })});
  results.push_back({"task_jacobians", timeAlgorithm(states, budget, [&](const State& s) {
                       vh::computeJointJacobians(model, data, s.q);
                       vh::updateFramePlacements(model, data);
                       for (std::size_t k = 0; k < frames.size(); ++k) {
                         vh::frameJacobian(model, data, frames[k], frame_jacobians[k]);
                         sink += frame_jacobians[k](0, 0);
                       }
                     })});

  if (json) {
    std::printf("{\"urdf\": \"%s\", \"nv\": %d, \"unit\": \"us\", \"results\": {", urdf.c_str(),
                model.nv);
    for (std::size_t k = 0; k < results.size(); ++k)
      std::printf("%s\"%s\": %.4f", k ? ", " : "", results[k].name.c_str(),
                  results[k].microseconds);
    std::printf("}}\n");
  } else {
    for (const Result& r : results) std::printf("%s %.4f\n", r.name.c_str(), r.microseconds);
  }
  std::fprintf(stderr, "(checksum %g)\n", sink);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf = VH_DEFAULT_URDF;
  bool json = false;
  double budget = 0.3;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--json") == 0) {
      json = true;
    } else if (std::strcmp(argv[k], "--seconds") == 0 && k + 1 < argc) {
      budget = std::atof(argv[++k]);
    } else if (argv[k][0] == '-') {
      std::fprintf(stderr, "usage: %s [URDF] [--json] [--seconds S]\n", argv[0]);
      return 2;
    } else {
      urdf = argv[k];
    }
  }
  try {
    return run(urdf, json, budget);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vh_dynamics_benchmark: %s\n", e.what());
    return 1;
  }
}
