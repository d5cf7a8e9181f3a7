// The tasks whose potentials the energy bound counts, and the priority level of each
// (docs/energy_bound.md). Level 1 is the highest; level 0 keeps a task out of the bound: it acts
// with its whole target and its potential is not counted, as the paper does with orientations.
#pragma once

#include <array>
#include <string>

namespace vh {

// In this order the potentials of one level are summed (the paper's two levels then give the
// same floating-point sums as before the levels existed: posture, left hand, right hand).
enum class BoundedTask : int {
  kCom = 0,
  kWaist,    // pelvis orientation
  kPosture,  // the joint posture spring
  kLhandPosition,
  kLhandOrientation,
  kRhandPosition,
  kRhandOrientation,
};
inline constexpr int kBoundedTaskCount = 7;
inline constexpr int kMaxPriorityLevels = 5;

// "com", "waist", "posture", "lhand.position", ... (the FMU's level.<name> parameters).
const char* boundedTaskName(BoundedTask task);

using TaskLevels = std::array<int, kBoundedTaskCount>;

inline int levelOf(const TaskLevels& levels, BoundedTask task) {
  return levels[static_cast<int>(task)];
}

// ROBIO 2011: the CoM on level 1; hands (positions) and, ours, the posture spring on level 2;
// orientations (hands, waist) outside the bound ("translation movements only").
TaskLevels paperTaskLevels();

// Empty if the assignment is usable, else why not: every level in 0..kMaxPriorityLevels, and
// level 1 holds a task with an admissible domain (the CoM or the waist), on which every bound
// below rests.
std::string taskLevelsError(const TaskLevels& levels);

// The highest level that holds a task (1 if only level 1 does).
int levelCount(const TaskLevels& levels);

}  // namespace vh
