// The energy: the kinetic energy, the potentials, storage and bound of the paper's two levels at
// the control instant (eq. 13-15), and the plant's energy balance (a check of the integration).
#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

void addEnergyOutputs(Builder& b) {
  b.real(
      "energy.kinetic", "J", FT::kNone, [](O o, int) { return o.plant.kinetic_energy; },
      "Kinetic energy E = 1/2 v^T M v");
  b.real(
      "energy.U_com", "J", FT::kComTarget, [](O o, int) { return o.control.constraint.U_com; },
      "CoM task potential at the control instant (eq. 13)");
  b.real(
      "energy.U_hands", "J", FT::kHandTargets, [](O o, int) { return o.control.constraint.U_low; },
      "Low-priority potentials at the original targets, control instant (eq. 13)");
  b.real(
      "energy.U_hands_constrained", "J", FT::kAllInputs,
      [](O o, int) { return o.control.constraint.U_low_constrained; },
      "Low-priority potentials at the shrunk targets, control instant (eq. 17)");
  b.real(
      "energy.theta1", "J", FT::kComTarget, [](O o, int) { return o.control.constraint.theta1; },
      "Theta1 = E + U_com at the control instant (eq. 14)");
  b.real(
      "energy.bound", "J", FT::kComTarget, [](O o, int) { return o.control.constraint.bound; },
      "Bound U_com_max - Theta1 at the control instant (eq. 15)");
  b.real(
      "energy.balance_error", "J", FT::kNone, [](O o, int) { return o.plant.balance_error; },
      "(E + V)(t) - (E + V)(0) - work of actuators, contacts, stops and interaction ports "
      "(energy.port_work)");
}

}  // namespace vh::fmu::table
