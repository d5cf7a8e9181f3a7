// What the FMI 2.0 and FMI 3.0 modelDescription.xml writers share (model_description_fmi2.cpp,
// model_description_fmi3.cpp; defined in model_description_parts.cpp): the names of causality
// and variability, XML escaping, the units, and which inputs an output depends on.
#pragma once

#include <string>
#include <vector>

#include "fmu/variable_table.hpp"

namespace vh::fmu {

const char* causalityName(Causality c);
const char* variabilityName(Variability v);
const char* typeName(VariableType t);  // FMI 2.0's: Real, Integer, Boolean, String
std::string xmlEscaped(const std::string& text);
// Whether v is one of the inputs an output with this feedthrough depends on.
bool isInputOf(const Variable& v, Feedthrough feedthrough);

// A unit of the variables and its SI base-unit exponents as XML attributes (empty: none given).
struct UnitRow {
  const char* name;
  const char* base;
};
const std::vector<UnitRow>& unitRows();

}  // namespace vh::fmu
