// What every area of the variable table (fmu/variables/*.cpp) builds its variables with: the
// Builder that appends them to the table in order (a variable's position is its value
// reference, so an area's calls must keep their order), and the short names the areas' accessor
// lambdas share.
#pragma once

#include <string>
#include <vector>

#include "fmu/variable_table.hpp"

namespace vh::fmu::table {

inline constexpr const char* kAxes[3] = {"x", "y", "z"};

using RealRef = double& (*)(FmuValues&, int);
using Getter = double (*)(const OutputView&, int);
// The accessors' argument types, short so that each variable's lambda fits on its lines.
using F = FmuValues;
using O = const OutputView&;
using FT = Feedthrough;

struct Builder {
  std::vector<Variable> table;

  // A variable of this kind, appended: the caller sets its accessor (and range).
  Variable& add(const std::string& name, VariableType type, Causality causality,
                Variability variability, const std::string& description);

  // A Real parameter, with its allowed range [min, max] (or (min, max] if min_exclusive).
  void parameter(const std::string& name, Variability variability, const char* unit, double min,
                 bool min_exclusive, double max, RealRef ref, const std::string& description);
  // A task gain in [0, max]: 0 switches that part of the task off.
  void gain(const std::string& name, const char* unit, double max, RealRef ref,
            const std::string& what);
  // A QP weight: only ratios matter, and the range keeps the QP's conditioning workable.
  void weight(const std::string& name, double min, double max, RealRef ref,
              const std::string& what);
  void calculated(const std::string& name, const char* unit, Getter get, int index,
                  const std::string& description);
  void input(const std::string& name, double min, double max, RealRef ref, int index,
             const std::string& description, const char* unit = "m");
  void output(const std::string& name, VariableType type, const char* unit, Feedthrough feedthrough,
              Getter get, int index, const std::string& description);
  void real(const std::string& name, const char* unit, Feedthrough feedthrough, Getter get,
            const std::string& description, int index = 0);
  // name.x, name.y, name.z (or the given suffixes) of a 3-vector.
  void vector3(const std::string& name, const char* unit, Feedthrough feedthrough, Getter get,
               const std::string& description, const char* const* suffixes = kAxes);
};

}  // namespace vh::fmu::table
