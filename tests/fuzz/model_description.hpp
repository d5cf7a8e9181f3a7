// What the FMU declares, read from the modelDescription.xml that the build generates (FMI 2.0's
// or FMI 3.0's): the oracle checks the binary against this file, not against the code's
// variable table. The reader handles the generators' regular format only (one element per line,
// attributes in double quotes, the five predefined entities); anything else is reported as
// malformed.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace vh::fuzz {

enum class Type { kReal, kInteger, kBoolean, kString };
enum class Causality { kParameter, kCalculatedParameter, kInput, kOutput, kLocal, kIndependent };
enum class Variability { kConstant, kFixed, kTunable, kDiscrete, kContinuous };

struct DeclaredVariable {
  std::string name;
  std::uint32_t vr = 0;
  std::string description;
  Type type = Type::kReal;
  Causality causality = Causality::kLocal;
  Variability variability = Variability::kContinuous;
  // The declared range (Real, Integer): XML bounds are inclusive; a description ending in
  // "(must be > X)" makes X an exclusive lower bound.
  double min = -HUGE_VAL, max = HUGE_VAL;
  bool min_exclusive = false;
  bool has_start = false;
  double start = 0.0;        // Real, Integer, Boolean (0/1)
  std::string start_string;  // String
  // FMI 3.0: an array is one value reference holding this many values (its Dimension); a
  // scalar holds one. FMI 2.0's variables are all scalars.
  std::size_t length = 1;

  bool settable() const {
    return causality == Causality::kParameter || causality == Causality::kInput;
  }
  bool fixed() const {
    return causality == Causality::kParameter && variability == Variability::kFixed;
  }
  // A finite value inside the declared range (what fmi2SetReal/Integer must accept).
  bool inRange(double x) const;
};

struct ModelDescription {
  bool fmi3 = false;  // fmiVersion 3.0
  std::string guid;   // FMI 3.0's instantiationToken
  std::string model_identifier;
  std::vector<std::string> log_categories;
  std::vector<DeclaredVariable> variables;

  // The variable with this value reference, or nullptr.
  const DeclaredVariable* find(std::uint32_t vr) const;
  const DeclaredVariable* find(const std::string& name) const;
};

// Throws std::runtime_error naming the file and the line when it cannot read it.
ModelDescription readModelDescription(const std::string& path);

}  // namespace vh::fuzz
