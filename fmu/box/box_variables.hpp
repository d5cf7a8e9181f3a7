// The Box FMU's variables, once (all Real): names, value references, causality, variability,
// units, descriptions, allowed ranges, start values and which inputs each output depends on
// directly. Both model descriptions (modelDescription/box/) are generated from this table, and a
// test checks that the checked-in files are what it gives.
#pragma once

#include <string>
#include <vector>

#include "fmu/core/component.hpp"
#include "partners/box/box_model.hpp"

namespace vh::fmu::box {

// The inputs an output depends on directly at a communication point.
enum class Dependency {
  kNone,
  kHandMotion,  // its hand's position and velocity (the grip force)
  kHandTurn,    // its hand's rotation and angular velocity (the grip moment)
  kHandPoses,   // both hands' positions and rotations (the spring energy)
};

struct BoxVariable {
  std::string name;
  Causality causality = Causality::kOutput;
  Variability variability = Variability::kContinuous;
  const char* unit = "";
  std::string description;
  double min = -1e300, max = 1e300;  // parameters and inputs: the allowed range
  bool min_exclusive = false;
  double start = 0.0;  // parameters and inputs
  Dependency dependency = Dependency::kNone;
  int hand = -1;  // 0 left, 1 right: the hand of an input or of a grip output

  bool settable() const {
    return causality == Causality::kParameter || causality == Causality::kInput;
  }
};

// The value references, in table order.
inline constexpr ValueReference kMass = 0, kSize = 1, kStiffness = 4, kDamping = 5,
                                kStiffnessRot = 6, kDampingRot = 7, kMaxSubstep = 8;
inline constexpr ValueReference kFirstInput = 9, kInputsPerHand = 12;  // lhand, then rhand
inline constexpr ValueReference kFirstOutput = kFirstInput + 2 * kInputsPerHand;
inline constexpr ValueReference kOutputCount = 12 + 12 + 7 + 1;  // calculated parameter last

// The table; a variable's value reference is its position in it.
const std::vector<BoxVariable>& variables();
// FMI 3.0's independent variable, the first value reference after the table's.
const BoxVariable& timeVariable();
inline ValueReference timeReference() {
  return static_cast<ValueReference>(variables().size());
}

std::string rangeText(const BoxVariable& v);
// Finite and inside the variable's range: what setting it accepts.
bool acceptable(const BoxVariable& v, double x);

// The start values, one per value reference (outputs: 0).
std::vector<double> startValues();
vh::box::BoxParameters parametersOf(const std::vector<double>& values);
vh::box::Hands handsOf(const std::vector<double>& values);
// Every output and calculated parameter, by value reference - kFirstOutput.
std::vector<double> outputsOf(const vh::box::BoxSimulation& simulation,
                              const vh::box::Hands& hands);

// A GUID from the interface (names, causality, variability): it changes when the interface does.
std::string interfaceGuid();
// modelDescription.xml of FMI 2.0 (fmi_version 2) or 3.0 (3).
std::string modelDescriptionXml(int fmi_version);

}  // namespace vh::fmu::box
