// Where the tasks' points are, at the current time: the CoM (position, velocity, distance from its
// target) and the hands.
#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addTaskOutputs(Builder& b) {
  b.vector3(
      "com", "m", FT::kNone, [](O o, int i) { return o.plant.com[i]; }, "Centre of mass");
  constexpr const char* kVelocity[3] = {"vx", "vy", "vz"};
  b.vector3(
      "com", "m/s", FT::kNone, [](O o, int i) { return o.plant.com_velocity[i]; },
      "Centre of mass velocity", kVelocity);
  b.real(
      "com.distance", "m", FT::kComTarget, [](O o, int) { return o.plant.com_distance; },
      "Distance of the CoM from its target");
  b.vector3(
      "lhand", "m", FT::kNone, [](O o, int i) { return o.plant.lhand[i]; }, "Left hand position");
  b.vector3(
      "rhand", "m", FT::kNone, [](O o, int i) { return o.plant.rhand[i]; }, "Right hand position");
}

}  // namespace vh::fmu::table
