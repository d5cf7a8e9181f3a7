// The virtual human loaded once per test binary, and random states for the identities.
#pragma once

#include <random>

#include <gtest/gtest.h>

#include "dynamics/configuration.hpp"
#include "multibody/data.hpp"
#include "multibody/model_error.hpp"
#include "multibody/urdf_loader.hpp"

namespace vh::test {

inline const Model& virtualHuman() {
  static const Model model = loadUrdfModel(VH_DEFAULT_URDF);
  return model;
}

struct State {
  Eigen::VectorXd q, v, tau;
};

inline State randomState(const Model& model, std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  State s;
  s.q = randomConfiguration(model, rng);
  s.v = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return normal(rng); });
  s.tau = Eigen::VectorXd::NullaryExpr(model.nv, [&] { return 10.0 * normal(rng); });
  return s;
}

// Relative difference scaled by the larger norm (1 where both are zero-free of meaning).
template <class A, class B>
double relativeError(const A& a, const B& b) {
  const double scale = std::max({a.norm(), b.norm(), 1e-300});
  return (a - b).norm() / scale;
}

}  // namespace vh::test
