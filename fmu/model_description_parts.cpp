// What both model description writers share (model_description_parts.hpp), and the GUID they
// both give (variable_table.hpp).
#include "fmu/model_description_parts.hpp"

#include <cstdint>
#include <cstdio>

namespace vh::fmu {

const char* causalityName(Causality c) {
  switch (c) {
    case Causality::kParameter:
      return "parameter";
    case Causality::kCalculatedParameter:
      return "calculatedParameter";
    case Causality::kInput:
      return "input";
    case Causality::kOutput:
      return "output";
    case Causality::kIndependent:
      return "independent";
  }
  return "";
}

const char* variabilityName(Variability v) {
  switch (v) {
    case Variability::kFixed:
      return "fixed";
    case Variability::kTunable:
      return "tunable";
    case Variability::kDiscrete:
      return "discrete";
    case Variability::kContinuous:
      return "continuous";
  }
  return "";
}

const char* typeName(VariableType t) {
  switch (t) {
    case VariableType::kReal:
      return "Real";
    case VariableType::kInteger:
      return "Integer";
    case VariableType::kBoolean:
      return "Boolean";
    case VariableType::kString:
      return "String";
  }
  return "";
}

std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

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

const std::vector<UnitRow>& unitRows() {
  static const std::vector<UnitRow> rows = {
      {"1", ""},
      {"J", "kg=\"1\" m=\"2\" s=\"-2\""},
      {"N", "kg=\"1\" m=\"1\" s=\"-2\""},
      {"N.m", "kg=\"1\" m=\"2\" s=\"-2\""},
      {"N.m.s/rad", "kg=\"1\" m=\"2\" s=\"-1\" rad=\"-1\""},
      {"N.m/rad", "kg=\"1\" m=\"2\" s=\"-2\" rad=\"-1\""},
      {"N.s/m", "kg=\"1\" s=\"-1\""},
      {"N/m", "kg=\"1\" s=\"-2\""},
      {"N/m1.5", ""},  // kg m^-0.5 s^-2: BaseUnit exponents are integers, so none is given
      {"kg", "kg=\"1\""},
      {"m", "m=\"1\""},
      {"m/s", "m=\"1\" s=\"-1\""},
      {"rad", "rad=\"1\""},
      {"rad/s", "s=\"-1\" rad=\"1\""},
      {"s", "s=\"1\""},
      {"s/m", "m=\"-1\" s=\"1\""},
  };
  return rows;
}

std::string interfaceGuid() {
  // FNV-1a, 64 bits, twice with different offsets: 128 bits shown as a GUID.
  std::uint64_t h1 = 14695981039346656037ull, h2 = 1099511628211ull * 31;
  const auto mix = [&](const std::string& text) {
    for (unsigned char c : text) {
      h1 = (h1 ^ c) * 1099511628211ull;
      h2 = (h2 ^ c) * 1099511628211ull + 0x9e3779b97f4a7c15ull;
    }
  };
  for (const Variable& v : variables()) {
    mix(v.name);
    mix(typeName(v.type));
    mix(causalityName(v.causality));
    mix(variabilityName(v.variability));
  }
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "{%08x-%04x-%04x-%04x-%012llx}",
                static_cast<unsigned>(h1 >> 32), static_cast<unsigned>((h1 >> 16) & 0xffff),
                static_cast<unsigned>(h1 & 0xffff), static_cast<unsigned>(h2 >> 48),
                static_cast<unsigned long long>(h2 & 0xffffffffffffull));
  return buffer;
}

}  // namespace vh::fmu
