// The plant's state at the current time: the configuration q[1..46] and the velocity v[1..45].
#include <string>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addStateOutputs(Builder& b) {
  for (int j = 0; j < kInterfaceNq; ++j) {
    const char* unit = j < 3 ? "m" : (j < 7 ? "1" : "rad");
    const std::string what = j < 3   ? "root position"
                             : j < 7 ? "root orientation quaternion (x, y, z, w)"
                                     : "joint angle " + std::to_string(j - 6);
    b.real(
        "q[" + std::to_string(j + 1) + "]", unit, FT::kNone,
        [](O o, int k) { return o.plant.q[k]; }, "Configuration: " + what, j);
  }
  for (int j = 0; j < kInterfaceNv; ++j) {
    const char* unit = j < 3 ? "m/s" : "rad/s";
    const std::string what = j < 3   ? "root linear velocity, root frame"
                             : j < 6 ? "root angular velocity, root frame"
                                     : "joint velocity " + std::to_string(j - 5);
    b.real(
        "v[" + std::to_string(j + 1) + "]", unit, FT::kNone,
        [](O o, int k) { return o.plant.v[k]; }, "Velocity: " + what, j);
  }
}

}  // namespace vh::fmu::table
