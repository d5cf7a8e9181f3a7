#include "control/priority_levels.hpp"

#include <algorithm>

namespace vh {

const char* boundedTaskName(BoundedTask task) {
  switch (task) {
    case BoundedTask::kCom:
      return "com";
    case BoundedTask::kWaist:
      return "waist";
    case BoundedTask::kPosture:
      return "posture";
    case BoundedTask::kLhandPosition:
      return "lhand.position";
    case BoundedTask::kLhandOrientation:
      return "lhand.orientation";
    case BoundedTask::kRhandPosition:
      return "rhand.position";
    case BoundedTask::kRhandOrientation:
      return "rhand.orientation";
  }
  return "unknown";
}

TaskLevels paperTaskLevels() {
  TaskLevels levels{};
  levels[static_cast<int>(BoundedTask::kCom)] = 1;
  levels[static_cast<int>(BoundedTask::kWaist)] = 0;
  levels[static_cast<int>(BoundedTask::kPosture)] = 2;
  levels[static_cast<int>(BoundedTask::kLhandPosition)] = 2;
  levels[static_cast<int>(BoundedTask::kLhandOrientation)] = 0;
  levels[static_cast<int>(BoundedTask::kRhandPosition)] = 2;
  levels[static_cast<int>(BoundedTask::kRhandOrientation)] = 0;
  return levels;
}

std::string taskLevelsError(const TaskLevels& levels) {
  for (int t = 0; t < kBoundedTaskCount; ++t)
    if (levels[t] < 0 || levels[t] > kMaxPriorityLevels)
      return std::string("level.") + boundedTaskName(static_cast<BoundedTask>(t)) + " = " +
             std::to_string(levels[t]) + ": a level is 0 (outside the bound) to " +
             std::to_string(kMaxPriorityLevels);
  if (levelOf(levels, BoundedTask::kCom) != 1 && levelOf(levels, BoundedTask::kWaist) != 1)
    return "level 1 holds neither the CoM (level.com = " +
           std::to_string(levelOf(levels, BoundedTask::kCom)) + ") nor the waist (level.waist = " +
           std::to_string(levelOf(levels, BoundedTask::kWaist)) +
           "): the energy bound of the levels below needs an admissible domain on level 1";
  return "";
}

int levelCount(const TaskLevels& levels) {
  return std::max(1, *std::max_element(levels.begin(), levels.end()));
}

}  // namespace vh
