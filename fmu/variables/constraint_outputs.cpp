// The motion constraint at the control instant: the shrink factor (overall and per priority
// level), whether it acts, the waist's angle, each level's storage and the energy left below it,
// and the hand targets after shrinking.
#include <string>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addConstraintOutputs(Builder& b) {
  b.real(
      "constraint.alpha", "1", FT::kAllInputs, [](O o, int) { return o.control.constraint.alpha; },
      "Shrink factor of the low-priority targets (eq. 17): the smallest of constraint.alpha[k]");
  b.output(
      "constraint.active", VariableType::kBoolean, "", FT::kAllInputs,
      [](O o, int) { return o.control.constraint.active ? 1.0 : 0.0; }, 0,
      "The motion constraint shrinks the targets (alpha < 1)");
  b.real(
      "waist.angle", "rad", FT::kNone, [](O o, int) { return o.control.waist_angle; },
      "Angle of the waist (pelvis) from upright at the control instant");
  for (int k = 1; k <= kMaxPriorityLevels; ++k)
    b.real(
        "constraint.alpha[" + std::to_string(k) + "]", "1", FT::kAllInputs,
        [](O o, int l) { return o.control.constraint.level_alpha[l]; },
        "Shrink factor of priority level " + std::to_string(k) + "'s targets (EB-8)", k - 1);
  for (int k = 1; k <= kMaxPriorityLevels; ++k)
    b.real(
        "energy.theta[" + std::to_string(k) + "]", "J", FT::kAllInputs,
        [](O o, int l) { return o.control.constraint.level_theta[l]; },
        "Storage of levels 1.." + std::to_string(k) +
            ": E + their potentials at the shrunk "
            "targets (EB-6)",
        k - 1);
  for (int k = 1; k <= kMaxPriorityLevels; ++k)
    b.real(
        "energy.bound[" + std::to_string(k) + "]", "J", FT::kAllInputs,
        [](O o, int l) { return o.control.constraint.level_bound[l]; },
        "Energy left below level " + std::to_string(k) + ": U^max_k - Theta_k (EB-7)", k - 1);
  b.vector3(
      "target.lhand_constrained", "m", FT::kAllInputs,
      [](O o, int i) { return o.control.lhand_constrained[i]; },
      "Left hand target after the constraint");
  b.vector3(
      "target.rhand_constrained", "m", FT::kAllInputs,
      [](O o, int i) { return o.control.rhand_constrained[i]; },
      "Right hand target after the constraint");
}

}  // namespace vh::fmu::table
