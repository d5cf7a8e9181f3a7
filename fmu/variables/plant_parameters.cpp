// The contacts and falls: the QP's friction-cone margin (tunable), and the plant's contact law
// (friction; Hunt-Crossley stiffness and damping of the soles and of the body's spheres) and how
// long a fall's condition must hold (fixed).
#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addPlantParameters(Builder& b) {
  b.parameter(
      "contact.margin", Variability::kTunable, "N", 0.0, false, 50.0,
      [](F& f, int) -> double& { return f.settings.control.contact_margin; },
      "Least normal component of each friction-cone face in the QP; at most 50 N, below a corner's "
      "share of body weight (86 N)");
  b.parameter(
      "contact.mu", Variability::kFixed, "1", 0.05, false, 2.0,
      [](F& f, int) -> double& { return f.settings.plant.contact.friction; },
      "Foot-ground friction coefficient (plant and QP; ICRA 2011: 1.0); 0.05 (ice) to 2 (rubber on "
      "rough concrete)");
  b.parameter(
      "contact.stiffness", Variability::kFixed, "N/m1.5", 1e5, false, 1e8,
      [](F& f, int) -> double& { return f.settings.plant.contact.stiffness; },
      "Hunt-Crossley contact stiffness k in f = k d^1.5 (1 + 1.5 c d'); 1e5 (a soft mat: 9 mm "
      "under a corner's share of weight) to 1e8 (0.1 mm)");
  b.parameter(
      "contact.damping", Variability::kFixed, "s/m", 0.0, false, 10.0,
      [](F& f, int) -> double& { return f.settings.plant.contact.damping; },
      "Hunt-Crossley contact damping c; at most 10 s/m, beyond the softest materials' "
      "Hunt-Crossley damping");
  b.parameter(
      "contact.body.stiffness", Variability::kFixed, "N/m1.5", 1e5, false, 1e8,
      [](F& f, int) -> double& { return f.settings.plant.body_contact_stiffness; },
      "Hunt-Crossley stiffness of the body's collision spheres (trunk, limbs, head, hands) "
      "against the ground; damping and friction as the soles'; 1e5 to 1e8, as the soles'");
  b.parameter(
      "fall.duration", Variability::kFixed, "s", 0.0, false, 10.0,
      [](F& f, int) -> double& { return f.settings.plant.fall_duration; },
      "How long the pelvis must stay below its threshold, or the body other than the soles "
      "carry ground load, for a fall (status.fallen)");
}

}  // namespace vh::fmu::table
