// What the body's FMI 2.0 and FMI 3.0 modelDescription.xml writers share
// (model_description_fmi2.cpp, model_description_fmi3.cpp; defined in model_description_parts.cpp):
// which inputs an output depends on; the names of causality and variability, XML escaping and the
// units are every unit's (fmu/core/model_description_text.hpp).
#pragma once

#include <string>
#include <vector>

#include "fmu/core/model_description_text.hpp"
#include "fmu/variable_table.hpp"

namespace vh::fmu {

// Whether v is one of the inputs an output with this feedthrough depends on.
bool isInputOf(const Variable& v, Feedthrough feedthrough);

}  // namespace vh::fmu
