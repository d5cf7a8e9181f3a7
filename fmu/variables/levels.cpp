// The priority level of each bounded task in the energy bound (level.com, level.lhand, ...): one
// Integer parameter per BoundedTask, in its order, so that a task added there gets its own here.
#include <string>
#include <utility>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {
namespace {

template <int kTask>
int& taskLevel(FmuValues& f) {
  return f.settings.control.task_levels[kTask];
}

template <int... kTasks>
void addLevelParameters(Builder& b, std::integer_sequence<int, kTasks...>) {
  const TaskLevels paper = paperTaskLevels();
  (
      [&] {
        const auto task = static_cast<BoundedTask>(kTasks);
        Variable& v = b.add(std::string("level.") + boundedTaskName(task), VariableType::kInteger,
                            Causality::kParameter, Variability::kFixed,
                            std::string("Priority level of the ") + boundedTaskName(task) +
                                " task in the energy bound: 1 highest, 0 outside the bound (acts "
                                "whole, never shrunk); the paper's is " +
                                std::to_string(paper[kTasks]) +
                                ". Level 1 must hold the CoM or the waist (docs/energy_bound.md)");
        v.min = 0;
        v.max = kMaxPriorityLevels;
        v.integer = &taskLevel<kTasks>;
      }(),
      ...);
}

}  // namespace

void addLevelParameters(Builder& b) {
  addLevelParameters(b, std::make_integer_sequence<int, kBoundedTaskCount>());
}

}  // namespace vh::fmu::table
