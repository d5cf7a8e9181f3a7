// How the run goes: whether the VH has fallen and since when, whether the CoM is inside its
// domain, and the QP's status.
#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addStatusOutputs(Builder& b) {
  b.output(
      "status.fallen", VariableType::kBoolean, "", FT::kNone,
      [](O o, int) { return o.plant.fallen ? 1.0 : 0.0; }, 0,
      "The VH has fallen: the pelvis below 0.45 m, or the body other than the soles carrying "
      "more than 20 N, for fall.duration; latched");
  b.real(
      "status.fall_time", "s", FT::kNone, [](O o, int) { return o.plant.fall_time; },
      "When the condition that made it a fall began; -1 until status.fallen");
  b.output(
      "status.com_in_domain", VariableType::kBoolean, "", FT::kComTarget,
      [](O o, int) { return o.plant.com_in_domain ? 1.0 : 0.0; }, 0,
      "The CoM is inside its admissible sphere");
  b.output(
      "qp.status", VariableType::kInteger, "", FT::kAllInputs,
      [](O o, int) { return static_cast<double>(o.control.qp.status); }, 0,
      "QP of the control instant: 0 solved, 1 inaccurate, 2 failed (fallback: gravity "
      "compensation), 3 not run (fallen, control.relax_when_fallen)");
}

}  // namespace vh::fmu::table
