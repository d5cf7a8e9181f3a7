// FMI 3.0's modelDescription.xml from the same variable table as FMI 2.0's: the same names and
// value references (an array takes its first element's), q, v, tau and contact.fn as arrays
// with <Dimension>, the units once in <UnitDefinitions> (with display units), and declared types
// for the quantities that repeat.
#include <limits>
#include <sstream>

#include "fmu/model_description_parts.hpp"
#include "fmu/variable_table.hpp"

namespace vh::fmu {
namespace {

// FMI 3.0's type names.
const char* typeName3(VariableType t) {
  switch (t) {
    case VariableType::kReal:
      return "Float64";
    case VariableType::kInteger:
      return "Int32";
    case VariableType::kBoolean:
      return "Boolean";
    case VariableType::kString:
      return "String";
  }
  return "";
}

// The declared types: the quantities many variables share. A variable of that unit refers to
// its type instead of giving the unit itself.
struct DeclaredType {
  const char* name;
  const char* quantity;
  const char* unit;
};
constexpr DeclaredType kDeclaredTypes[] = {
    {"Position", "Length", "m"},
    {"Force", "Force", "N"},
    {"Energy", "Energy", "J"},
    {"Torque", "Torque", "N.m"},
};

const DeclaredType* declaredTypeOf(const std::string& unit) {
  for (const DeclaredType& t : kDeclaredTypes)
    if (unit == t.unit) return &t;
  return nullptr;
}

// Display units, declared with their unit: factor from the unit to the display unit.
struct DisplayRow {
  const char* unit;
  const char* display;
  const char* factor;
};
constexpr DisplayRow kDisplayUnits[] = {
    {"rad", "deg", "57.295779513082323"},
    {"rad/s", "deg/s", "57.295779513082323"},
    {"m", "mm", "1000"},
};

// An array's unit: its elements' if they share one, else none (q mixes m, 1 and rad).
std::string unitOf(const std::vector<Variable>& table, std::size_t first) {
  const Variable& v = table[first];
  for (int k = 1; k < v.array_length; ++k)
    if (std::string(table[first + k].unit) != v.unit) return "";
  return v.unit;
}

}  // namespace

std::string modelDescriptionXml3(const FmuValues& start) {
  FmuValues values = start;  // the accessors take a mutable reference
  const std::vector<Variable>& table = variables();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- Generated from fmu/variable_table.cpp by modelDescription/write_model_description;"
       " do not edit. -->\n"
    << "<fmiModelDescription\n"
    << "  fmiVersion=\"3.0\"\n"
    << "  modelName=\"VirtualHuman\"\n"
    << "  instantiationToken=\"" << interfaceGuid() << "\"\n"
    << "  description=\"A 70 kg virtual human (6 root + 39 joint DoF) on flat ground that keeps its"
       " balance while it reaches with its hands: energy-based two-level prioritized control"
       " (Liu et al., ROBIO 2011), CVODE integration\"\n"
    << "  version=\"" << VH_VERSION << "\"\n"
    << "  generationTool=\"VirtualHuman " << VH_VERSION << " (fmu/variable_table.cpp)\"\n"
    << "  variableNamingConvention=\"structured\">\n"
    << "  <CoSimulation\n"
    << "    modelIdentifier=\"VirtualHuman\"\n"
    << "    needsExecutionTool=\"false\"\n"
    << "    canBeInstantiatedOnlyOncePerProcess=\"false\"\n"
    << "    canGetAndSetFMUState=\"true\"\n"
    << "    canSerializeFMUState=\"true\"\n"
    << "    providesDirectionalDerivatives=\"false\"\n"
    << "    providesAdjointDerivatives=\"false\"\n"
    << "    providesPerElementDependencies=\"false\"\n"
    << "    canHandleVariableCommunicationStepSize=\"true\"\n"
    << "    maxOutputDerivativeOrder=\"0\"\n"
    << "    providesIntermediateUpdate=\"false\"\n"
    << "    mightReturnEarlyFromDoStep=\"false\"\n"
    << "    canReturnEarlyAfterIntermediateUpdate=\"false\"\n"
    << "    hasEventMode=\"false\"\n"
    << "    providesEvaluateDiscreteStates=\"false\"/>\n";
  x << "  <UnitDefinitions>\n";
  for (const UnitRow& u : unitRows()) {
    x << "    <Unit name=\"" << u.name << "\"";
    const DisplayRow* display = nullptr;
    for (const DisplayRow& d : kDisplayUnits)
      if (std::string(d.unit) == u.name) display = &d;
    if (u.base[0] == '\0' && display == nullptr) {
      x << "/>\n";
      continue;
    }
    x << ">";
    if (u.base[0] != '\0') x << "<BaseUnit " << u.base << "/>";
    if (display)
      x << "<DisplayUnit name=\"" << display->display << "\" factor=\"" << display->factor
        << "\"/>";
    x << "</Unit>\n";
  }
  x << "  </UnitDefinitions>\n";
  x << "  <TypeDefinitions>\n";
  for (const DeclaredType& t : kDeclaredTypes)
    x << "    <Float64Type name=\"" << t.name << "\" quantity=\"" << t.quantity << "\" unit=\""
      << t.unit << "\"/>\n";
  x << "  </TypeDefinitions>\n";
  x << "  <LogCategories>\n"
    << "    <Category name=\"logStatusError\" description=\"Errors: refused calls and values,"
       " failed initialization\"/>\n"
    << "    <Category name=\"logStatusWarning\" description=\"Warnings: a step discarded"
       " (integration failed), a QP fallback\"/>\n"
    << "    <Category name=\"logEvents\" description=\"Lifecycle: instantiation, initialization,"
       " reset, FMU states\"/>\n"
    << "    <Category name=\"logAll\" description=\"Every call\"/>\n"
    << "  </LogCategories>\n";
  x << "  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"0.01\"/>\n";
  x << "  <ModelVariables>\n";
  x << "    <Float64 name=\"time\" valueReference=\"" << timeReference() << "\" description=\""
    << timeVariable().description
    << "\" causality=\"independent\" variability=\"continuous\" unit=\"s\"/>\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (v.array_length == 0) continue;  // inside an array: the array is its first element
    const bool array = !v.array.empty();
    const std::string unit = array ? unitOf(table, i) : v.unit;
    x << "    <" << typeName3(v.type) << " name=\"" << xmlEscaped(fmi3Name(v))
      << "\" valueReference=\"" << i << "\" description=\""
      << xmlEscaped(array ? v.array_description : v.description) << "\" causality=\""
      << causalityName(v.causality) << "\" variability=\"" << variabilityName(v.variability)
      << "\"";
    if (v.causality == Causality::kParameter) x << " initial=\"exact\"";
    if (v.causality == Causality::kCalculatedParameter || v.causality == Causality::kOutput)
      x << " initial=\"calculated\"";
    if (v.type == VariableType::kReal && !unit.empty()) {
      const DeclaredType* declared = declaredTypeOf(unit);
      if (declared)
        x << " declaredType=\"" << declared->name << "\"";
      else
        x << " unit=\"" << unit << "\"";
    }
    if (v.settable() && (v.type == VariableType::kReal || v.type == VariableType::kInteger)) {
      const auto bound = [&](double b) {
        return v.type == VariableType::kInteger ? std::to_string(static_cast<long long>(b))
                                                : formatNumber(b);
      };
      if (v.min > -1e300) x << " min=\"" << bound(v.min) << "\"";
      if (v.max < std::numeric_limits<double>::infinity()) x << " max=\"" << bound(v.max) << "\"";
    }
    if (v.settable() && !v.string) {
      x << " start=\"";
      if (v.real) x << formatNumber(v.real(values, v.index));
      if (v.integer) x << v.integer(values);
      if (v.boolean) x << (v.boolean(values, v.index) ? "true" : "false");
      x << "\"";
    }
    if (array)
      x << ">\n      <Dimension start=\"" << v.array_length << "\"/>\n    </" << typeName3(v.type)
        << ">\n";
    else if (v.string)
      x << ">\n      <Start value=\"" << xmlEscaped(v.string(values)) << "\"/>\n    </String>\n";
    else
      x << "/>\n";
  }
  x << "  </ModelVariables>\n";
  x << "  <ModelStructure>\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (v.causality != Causality::kOutput || v.array_length == 0) continue;
    x << "    <Output valueReference=\"" << i << "\" dependencies=\"";
    bool first = true;
    for (std::size_t k = 0; k < table.size(); ++k) {
      if (!isInputOf(table[k], v.feedthrough)) continue;
      x << (first ? "" : " ") << k;
      first = false;
    }
    x << "\"/>\n";
  }
  // Every output and calculated parameter; each may depend on every input and parameter (the
  // standing equilibrium depends on the body and the contact law), so no dependency list.
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (v.array_length == 0) continue;
    if (v.causality == Causality::kOutput || v.causality == Causality::kCalculatedParameter)
      x << "    <InitialUnknown valueReference=\"" << i << "\"/>\n";
  }
  x << "  </ModelStructure>\n</fmiModelDescription>\n";
  return x.str();
}

}  // namespace vh::fmu
