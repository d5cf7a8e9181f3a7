// The FMU's variables, once: names, value references, types, causality, variability, units,
// descriptions, allowed ranges and how each reads or writes the simulation. modelDescription.xml
// is generated from this table (modelDescription/), and a test checks that the checked-in file
// is what the table gives.
#pragma once

#include <string>
#include <vector>

#include "fmu/core/model_description_text.hpp"
#include "simulation/cosimulation.hpp"

namespace vh::fmu {

// The interface's body: 6 root + 39 joint DoF (ROBIO 2011). A URDF with other sizes is refused.
inline constexpr int kInterfaceNq = 46, kInterfaceNv = 45;

// VariableType, Causality, Variability: fmu/core/model_description_text.hpp.
// Which inputs an output depends on directly at a communication point (the held controller
// outputs are computed from the inputs set at the control instant that starts there).
enum class Feedthrough { kNone, kComTarget, kHandTargets, kAllInputs };

// What the master sets: parameters (fixed ones become CoSimulationSettings) and inputs.
struct FmuValues {
  CoSimulationSettings settings;
  std::string urdf;  // as set: empty means the URDF in the FMU's resources
  // As set: the value of a QpEngine (1 active set, 2 SLSQP), settings.control.qp_engine when
  // the simulation is built.
  int qp_solver = static_cast<int>(QpEngine::kActiveSet);
  // As set: settings.start_pose (kHolding if true) when the simulation is built.
  bool hold_pose = false;
  CoSimulationInputs inputs;
};

// What outputs and calculated parameters are read from, at the current time.
struct OutputView {
  const CoSimulation& simulation;
  const CoSimulationOutputs& plant;
  const ControllerOutput& control;
};

struct Variable {
  std::string name;
  VariableType type = VariableType::kReal;
  Causality causality = Causality::kOutput;
  Variability variability = Variability::kContinuous;
  const char* unit = "";
  std::string description;
  // Parameters: the allowed range (Real and Integer); a value outside it is refused with
  // fmi2Error.
  double min = -1e300, max = 1e300;
  bool min_exclusive = false;
  Feedthrough feedthrough = Feedthrough::kNone;
  int index = 0;  // the component an accessor reads (x/y/z, or the entry of tau, q, v ...)
  // FMI 3.0: the array variable this one is an element of ("q" for q[1]..q[46]; empty for a
  // scalar), and on the array's first element its length (FMI 3.0's value reference of the
  // array is its first element's; the others are no FMI 3.0 variable and have 0). 1 for scalars.
  std::string array;
  int array_length = 1;
  std::string array_description;  // on the first element
  // Exactly one accessor, by causality and type.
  double& (*real)(FmuValues&, int) = nullptr;          // Real parameters and inputs
  int& (*integer)(FmuValues&) = nullptr;               // Integer parameters
  bool& (*boolean)(FmuValues&, int) = nullptr;         // Boolean inputs
  std::string& (*string)(FmuValues&) = nullptr;        // String parameters
  double (*output)(const OutputView&, int) = nullptr;  // outputs and calculated parameters

  bool settable() const {
    return causality == Causality::kParameter || causality == Causality::kInput;
  }
};

// The table; a variable's value reference is its position in it (and its ModelVariables index
// is the position + 1).
const std::vector<Variable>& variables();
// FMI 3.0 requires the independent variable, time; it takes the first value reference after the
// table's (FMI 2.0 does not declare it, so its model description and GUID do not change).
const Variable& timeVariable();
inline std::size_t timeReference() {
  return variables().size();
}
// The variable of that name; throws std::logic_error if there is none (a name in our code).
const Variable& variableNamed(const std::string& name);

// The variable's name in FMI 3.0: the array's for an array element ("q" for "q[1]").
inline const std::string& fmi3Name(const Variable& v) {
  return v.array.empty() ? v.name : v.array;
}

// The allowed range as text: "[0, 2e+04]", "(0, inf)".
std::string rangeText(const Variable& v);
// Finite and inside the variable's range: what setting a Real or Integer accepts.
bool acceptable(const Variable& v, double x);

// The values an instance starts with: the defaults of the parameters, the URDF in resources,
// and the targets at the standing pose of that body (simulation built with those settings).
FmuValues defaultValues(const std::string& resource_urdf, const CoSimulation& simulation);

// modelDescription.xml for these start values.
std::string modelDescriptionXml(const FmuValues& start);
// FMI 3.0's modelDescription.xml (model_description_fmi3.cpp): the same variables, q, v, tau
// and contact.fn as arrays.
std::string modelDescriptionXml3(const FmuValues& start);
// A GUID from the interface (names, types, causality, variability of every variable): it
// changes when the interface does, and not with the start values.
std::string interfaceGuid();

}  // namespace vh::fmu
