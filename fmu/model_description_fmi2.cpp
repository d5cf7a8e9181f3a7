// FMI 2.0's modelDescription.xml from the variable table: every variable a ScalarVariable, its
// value reference its position in the table.
#include <limits>
#include <sstream>

#include "fmu/model_description_parts.hpp"
#include "fmu/variable_table.hpp"

namespace vh::fmu {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

std::string modelDescriptionXml(const FmuValues& start) {
  FmuValues values = start;  // the accessors take a mutable reference
  const std::vector<Variable>& table = variables();
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<!-- Generated from fmu/variable_table.cpp by modelDescription/write_model_description;"
       " do not edit. -->\n"
    << "<fmiModelDescription\n"
    << "  fmiVersion=\"2.0\"\n"
    << "  modelName=\"VirtualHuman\"\n"
    << "  guid=\"" << interfaceGuid() << "\"\n"
    << "  description=\"A 70 kg virtual human (6 root + 39 joint DoF) on flat ground that keeps its"
       " balance while it reaches with its hands: energy-based two-level prioritized control"
       " (Liu et al., ROBIO 2011), CVODE integration\"\n"
    << "  version=\"" << VH_VERSION << "\"\n"
    << "  generationTool=\"VirtualHuman " << VH_VERSION << " (fmu/variable_table.cpp)\"\n"
    << "  variableNamingConvention=\"structured\"\n"
    << "  numberOfEventIndicators=\"0\">\n"
    << "  <CoSimulation\n"
    << "    modelIdentifier=\"VirtualHuman\"\n"
    << "    needsExecutionTool=\"false\"\n"
    << "    canHandleVariableCommunicationStepSize=\"true\"\n"
    << "    canInterpolateInputs=\"false\"\n"
    << "    maxOutputDerivativeOrder=\"0\"\n"
    << "    canRunAsynchronuously=\"false\"\n"
    << "    canBeInstantiatedOnlyOncePerProcess=\"false\"\n"
    << "    canNotUseMemoryManagementFunctions=\"true\"\n"
    << "    canGetAndSetFMUstate=\"true\"\n"
    << "    canSerializeFMUstate=\"true\"\n"
    << "    providesDirectionalDerivative=\"false\"/>\n";
  x << "  <UnitDefinitions>\n";
  for (const UnitRow& u : unitRows()) {
    if (u.base[0] == '\0')
      x << "    <Unit name=\"" << u.name << "\"/>\n";
    else
      x << "    <Unit name=\"" << u.name << "\"><BaseUnit " << u.base << "/></Unit>\n";
  }
  x << "  </UnitDefinitions>\n";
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
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    x << "    <!-- " << i + 1 << " -->\n";
    x << "    <ScalarVariable name=\"" << xmlEscaped(v.name) << "\" valueReference=\"" << i
      << "\" description=\"" << xmlEscaped(v.description) << "\" causality=\""
      << causalityName(v.causality) << "\" variability=\"" << variabilityName(v.variability)
      << "\"";
    if (v.causality == Causality::kParameter) x << " initial=\"exact\"";
    if (v.causality == Causality::kCalculatedParameter || v.causality == Causality::kOutput)
      x << " initial=\"calculated\"";
    x << ">\n      <" << typeName(v.type);
    if (v.type == VariableType::kReal && v.unit[0] != '\0') x << " unit=\"" << v.unit << "\"";
    if (v.settable() && (v.type == VariableType::kReal || v.type == VariableType::kInteger)) {
      // xs:int for Integer attributes ("200", not "2e+02").
      const auto bound = [&](double b) {
        return v.type == VariableType::kInteger ? std::to_string(static_cast<long long>(b))
                                                : formatNumber(b);
      };
      if (v.min > -1e300) x << " min=\"" << bound(v.min) << "\"";
      if (v.max < kInf) x << " max=\"" << bound(v.max) << "\"";
    }
    if (v.settable()) {
      x << " start=\"";
      if (v.real) x << formatNumber(v.real(values, v.index));
      if (v.integer) x << v.integer(values);
      if (v.boolean) x << (v.boolean(values, v.index) ? "true" : "false");
      if (v.string) x << xmlEscaped(v.string(values));
      x << "\"";
    }
    x << "/>\n    </ScalarVariable>\n";
  }
  x << "  </ModelVariables>\n";
  x << "  <ModelStructure>\n    <Outputs>\n";
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (v.causality != Causality::kOutput) continue;
    x << "      <Unknown index=\"" << i + 1 << "\" dependencies=\"";
    bool first = true;
    for (std::size_t k = 0; k < table.size(); ++k) {
      if (!isInputOf(table[k], v.feedthrough)) continue;
      x << (first ? "" : " ") << k + 1;
      first = false;
    }
    x << "\"/>\n";
  }
  x << "    </Outputs>\n    <InitialUnknowns>\n";
  // Every output and calculated parameter; each may depend on every input and parameter (the
  // standing equilibrium depends on the body and the contact law), so no dependency list.
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Variable& v = table[i];
    if (v.causality == Causality::kOutput || v.causality == Causality::kCalculatedParameter)
      x << "      <Unknown index=\"" << i + 1 << "\"/>\n";
  }
  x << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
  return x.str();
}

}  // namespace vh::fmu
