// What both model description writers share (model_description_parts.hpp), and the GUID they
// both give (variable_table.hpp).
#include "fmu/model_description_parts.hpp"

#include "fmu/core/component.hpp"

namespace vh::fmu {

bool isInputOf(const Variable& v, Feedthrough feedthrough) {
  if (v.causality != Causality::kInput) return false;
  switch (feedthrough) {
    case Feedthrough::kNone:
      return false;
    case Feedthrough::kComTarget:
      return v.name.rfind("target.com.", 0) == 0;
    case Feedthrough::kHandTargets:
      return v.name.rfind("target.lhand.", 0) == 0 || v.name.rfind("target.rhand.", 0) == 0;
    case Feedthrough::kAllInputs:
      return true;
  }
  return false;
}

std::string interfaceGuid() {
  std::string text;
  for (const Variable& v : variables())
    text += v.name + typeName(v.type) + causalityName(v.causality) + variabilityName(v.variability);
  return guidOf(text);
}

}  // namespace vh::fmu
