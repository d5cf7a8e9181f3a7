// What every unit's variable table and modelDescription.xml writers share (the body's
// fmu/variable_table.*, model_description_*.cpp; the box's fmu/box/box_variables.*): the kinds of
// variables and their FMI names, XML escaping, the units with their SI base-unit exponents, and
// the shortest decimal text of a number.
#pragma once

#include <string>
#include <vector>

namespace vh::fmu {

enum class VariableType { kReal, kInteger, kBoolean, kString };
// kIndependent: FMI 3.0's time only (each unit's timeVariable()), not in a table.
enum class Causality { kParameter, kCalculatedParameter, kInput, kOutput, kIndependent };
enum class Variability { kFixed, kTunable, kDiscrete, kContinuous };

const char* causalityName(Causality c);
const char* variabilityName(Variability v);
const char* typeName(VariableType t);  // FMI 2.0's: Real, Integer, Boolean, String
std::string xmlEscaped(const std::string& text);

// A unit of the variables and its SI base-unit exponents as XML attributes (empty: none given).
struct UnitRow {
  const char* name;
  const char* base;
};
// Every unit the project's FMUs use (a model description may declare some it does not use).
const std::vector<UnitRow>& unitRows();

// The shortest decimal that reads back to the same double ("0.1", not "0.10000000000000001"),
// for the XML and for messages.
std::string formatNumber(double value);

}  // namespace vh::fmu
