// The paper's two-level results (S1-S3, with and without the constraint) condensed for a
// bit-for-bit comparison: every control instant's controller and plant figures go into one
// FNV-1a hash of their bits, and every 50th instant is kept as text (17 significant digits) so
// that a mismatch says where and by how much. tests/data/paper_two_level_reference.txt was
// written by vh_write_paper_reference from the controller before N priority levels and
// orientation in the bound were added; the defaults must reproduce it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "simulation/scenario.hpp"

namespace vh::test {

struct ReferenceRun {
  std::string name;  // "front constrained"
  std::uint64_t hash = 1469598103934665603ull;
  int rows = 0;
  std::vector<std::vector<double>> samples;  // every kReferenceStride-th row
};

inline constexpr int kReferenceStride = 50;

inline std::vector<double> referenceFigures(const ScenarioRow& r) {
  return {r.time,
          r.com.x(),
          r.com.y(),
          r.com.z(),
          r.lhand_force,
          r.rhand_force,
          r.com_force,
          r.constraint.alpha,
          r.constraint.theta1,
          r.constraint.bound,
          r.constraint.U_low,
          r.constraint.U_low_constrained,
          r.kinetic_energy,
          r.normal_force[0],
          r.normal_force[7],
          r.balance_error};
}

inline ReferenceRun condense(const std::string& name, const ScenarioResult& result) {
  ReferenceRun run;
  run.name = name;
  for (const ScenarioRow& row : result.rows) {
    const std::vector<double> figures = referenceFigures(row);
    for (double x : figures) {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        run.hash ^= (bits >> (8 * b)) & 0xffu;
        run.hash *= 1099511628211ull;
      }
    }
    if (run.rows % kReferenceStride == 0) run.samples.push_back(figures);
    ++run.rows;
  }
  return run;
}

// The six runs, as the Paper tests make them (the unconstrained ones stop 1 s after a fall).
inline std::vector<ReferenceRun> paperTwoLevelRuns(const Plant& plant) {
  std::vector<ReferenceRun> runs;
  for (Scenario s : {Scenario::kFront, Scenario::kRight, Scenario::kGround}) {
    for (bool constraint : {true, false}) {
      ClosedLoop loop(plant, ControllerParameters(), PlantSimulatorOptions());
      ScenarioOptions options;
      options.scenario = s;
      options.constraint = constraint;
      options.stop_after_fall = 1.0;
      runs.push_back(
          condense(std::string(scenarioName(s)) + (constraint ? " constrained" : " unconstrained"),
                   runScenario(loop, options)));
    }
  }
  return runs;
}

// Text: per run a line "run <scenario> <kind> <rows> <hash hex>", then its sample lines.
inline void writeReference(const std::vector<ReferenceRun>& runs, std::FILE* out) {
  for (const ReferenceRun& run : runs) {
    std::fprintf(out, "run %s %d %016llx\n", run.name.c_str(), run.rows,
                 static_cast<unsigned long long>(run.hash));
    for (const auto& sample : run.samples) {
      for (std::size_t i = 0; i < sample.size(); ++i)
        std::fprintf(out, i ? " %.17g" : "%.17g", sample[i]);
      std::fprintf(out, "\n");
    }
  }
}

}  // namespace vh::test
