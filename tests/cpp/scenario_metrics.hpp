// Figures of a scenario's rows, for the acceptance tests.
#pragma once

#include <algorithm>

#include "simulation/scenario.hpp"

namespace vh::test {

// The largest `figure(row)` over the rows (0 for none).
template <class Figure>
double largestOver(const ScenarioResult& r, Figure figure) {
  double m = 0.0;
  for (const ScenarioRow& row : r.rows) m = std::max(m, figure(row));
  return m;
}

inline double maxCoMExcursion(const ScenarioResult& r) {
  return largestOver(r, [](const ScenarioRow& row) { return (row.com - row.com_target).norm(); });
}

}  // namespace vh::test
