// The variable table: built area by area (fmu/variables/), then the elements of FMI 3.0's arrays
// marked; and what is asked of it (look-ups, ranges, the start values).
#include "fmu/variable_table.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "fmu/variables/areas.hpp"
#include "fmu/variables/table_builder.hpp"

namespace vh::fmu {
namespace {

// What FMI 3.0's arrays hold, element by element (each element's own description says it too).
std::string arrayDescription(const std::string& array) {
  if (array == "q")
    return "Configuration (46): root position in m (1-3), root orientation quaternion x, y, z, w "
           "(4-7), joint angles in rad (8-46), depth-first URDF order";
  if (array == "v")
    return "Velocity (45): root linear velocity in m/s, root frame (1-3), root angular velocity "
           "in rad/s, root frame (4-6), joint velocities in rad/s (7-45)";
  if (array == "tau") return "Joint torques (39), held over the control period (eq. 5)";
  if (array == "contact.fn") return "Normal force at the 8 sole corners (1-4 left, 5-8 right)";
  if (array == "constraint.alpha_levels")
    return "Shrink factor alpha_k of each priority level's targets (EB-8), levels 1-5 "
           "(FMI 2.0: constraint.alpha[k])";
  if (array == "energy.theta_levels")
    return "Storage Theta_k = E + potentials of levels 1..k at their shrunk targets (EB-6), levels "
           "1-5 (FMI 2.0: energy.theta[k])";
  if (array == "energy.bound_levels")
    return "Energy B_k left below level k: U^max_k - Theta_k (EB-7), levels 1-5 (FMI 2.0: "
           "energy.bound[k])";
  throw std::logic_error("no description for the array '" + array + "'");
}

// FMI 3.0's name of the array whose elements FMI 2.0 calls "base[k]": the base, except where a
// scalar already has that name (constraint.alpha, energy.bound: the per-level arrays get
// "_levels", energy.theta too, so that the three read alike).
std::string fmi3ArrayName(const std::string& base) {
  if (base == "constraint.alpha" || base == "energy.bound" || base == "energy.theta")
    return base + "_levels";
  return base;
}

// The elements named "name[k]" form FMI 3.0's array "name": they are consecutive in the table,
// k from 1; the first holds the length and the array's description.
void markArrays(std::vector<Variable>& table) {
  for (std::size_t i = 0; i < table.size(); ++i) {
    const std::string& name = table[i].name;
    const std::size_t bracket = name.find('[');
    if (bracket == std::string::npos) continue;
    table[i].array = fmi3ArrayName(name.substr(0, bracket));
    const bool first = i == 0 || table[i - 1].array != table[i].array;
    table[i].array_length = first ? 1 : 0;
    if (first) table[i].array_description = arrayDescription(table[i].array);
    if (!first) {
      std::size_t start = i;
      while (start > 0 && table[start - 1].array == table[i].array) --start;
      ++table[start].array_length;
    }
  }
}

std::vector<Variable> buildTable() {
  table::Builder b;
  table::addTaskParameters(b);
  table::addLevelParameters(b);
  table::addPlantParameters(b);
  table::addRunParameters(b);
  table::addBodyParameters(b);
  table::addTargetInputs(b);
  table::addTaskOutputs(b);
  table::addEnergyOutputs(b);
  table::addConstraintOutputs(b);
  table::addQpOutputs(b);
  table::addStateOutputs(b);
  table::addContactOutputs(b);
  table::addStatusOutputs(b);
  table::addInteractionPorts(b);
  // A new area (the interaction ports) is added here, after the last: see variables/areas.hpp.
  markArrays(b.table);
  return b.table;
}

}  // namespace

std::string rangeText(const Variable& v) {
  return std::string(v.min_exclusive ? "(" : "[") + formatNumber(v.min) + ", " +
         (std::isinf(v.max) ? std::string("inf)") : formatNumber(v.max) + "]");
}

bool acceptable(const Variable& v, double x) {
  const bool below = v.min_exclusive ? !(x > v.min) : !(x >= v.min);
  return std::isfinite(x) && !below && !(x > v.max);
}

const std::vector<Variable>& variables() {
  static const std::vector<Variable> table = buildTable();  // immutable once built
  return table;
}

const Variable& timeVariable() {
  static const Variable time = [] {
    Variable v;
    v.name = "time";
    v.causality = Causality::kIndependent;
    v.variability = Variability::kContinuous;
    v.unit = "s";
    v.description = "Simulation time";
    return v;
  }();
  return time;
}

const Variable& variableNamed(const std::string& name) {
  for (const Variable& v : variables())
    if (v.name == name) return v;
  throw std::logic_error("no FMU variable named '" + name + "'");
}

FmuValues defaultValues(const std::string& resource_urdf, const CoSimulation& simulation) {
  FmuValues values;
  values.settings = CoSimulationSettings();
  values.settings.urdf_path = resource_urdf;
  values.settings.control.friction = values.settings.plant.contact.friction;
  values.urdf.clear();
  values.qp_solver = static_cast<int>(values.settings.control.qp_engine);
  values.inputs.targets = simulation.initialTargets();
  values.inputs.constraint_enabled = values.settings.control.constraint_enabled;
  return values;
}

}  // namespace vh::fmu
