#include "fmu/core/model_description_text.hpp"

#include <cstdio>
#include <cstdlib>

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

std::string formatNumber(double value) {
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace vh::fmu
