// The ground contacts at the current time: the sole corners' normal forces and largest slip, the
// load and count of the body's other contacts, the deepest penetration.
#include <string>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addContactOutputs(Builder& b) {
  for (int j = 0; j < kSoleContactCount; ++j)
    b.real(
        "contact.fn[" + std::to_string(j + 1) + "]", "N", FT::kNone,
        [](O o, int k) { return o.plant.normal_force[k]; },
        "Normal force at sole corner " + std::to_string(j + 1) + " (1-4 left, 5-8 right)", j);
  b.real(
      "contact.slip_max", "m", FT::kNone, [](O o, int) { return o.plant.slip_max; },
      "Largest tangential travel of a sole corner since its touchdown");
  b.real(
      "contact.body.fn_total", "N", FT::kNone, [](O o, int) { return o.plant.body_load; },
      "Sum of the ground's normal forces on the body other than the soles (trunk, limbs, head, "
      "hands)");
  b.output(
      "contact.body.count", VariableType::kInteger, "", FT::kNone,
      [](O o, int) { return static_cast<double>(o.plant.body_contacts); }, 0,
      "How many of the body's collision spheres touch the ground");
  b.real(
      "contact.depth_max", "m", FT::kNone, [](O o, int) { return o.plant.depth_max; },
      "The deepest any contact point (sole corner or sphere) is below the ground now");
}

}  // namespace vh::fmu::table
