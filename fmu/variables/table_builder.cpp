#include "fmu/variables/table_builder.hpp"

namespace vh::fmu::table {

Variable& Builder::add(const std::string& name, VariableType type, Causality causality,
                       Variability variability, const std::string& description) {
  Variable v;
  v.name = name;
  v.type = type;
  v.causality = causality;
  v.variability = variability;
  v.description = description;
  table.push_back(v);
  return table.back();
}

void Builder::parameter(const std::string& name, Variability variability, const char* unit,
                        double min, bool min_exclusive, double max, RealRef ref,
                        const std::string& description) {
  Variable v;
  v.name = name;
  v.causality = Causality::kParameter;
  v.variability = variability;
  v.unit = unit;
  v.min = min;
  v.min_exclusive = min_exclusive;
  v.max = max;
  v.real = ref;
  // FMI 2.0's min is inclusive; an open bound is said in the description (and enforced).
  v.description =
      min_exclusive ? description + " (must be > " + formatNumber(min) + ")" : description;
  table.push_back(v);
}

void Builder::gain(const std::string& name, const char* unit, double max, RealRef ref,
                   const std::string& what) {
  parameter(name, Variability::kTunable, unit, 0.0, false, max, ref, what);
}

void Builder::weight(const std::string& name, double min, double max, RealRef ref,
                     const std::string& what) {
  parameter(name, Variability::kTunable, "1", min, false, max, ref, what);
}

void Builder::calculated(const std::string& name, const char* unit, Getter get, int index,
                         const std::string& description) {
  Variable v;
  v.name = name;
  v.causality = Causality::kCalculatedParameter;
  v.variability = Variability::kFixed;
  v.unit = unit;
  v.output = get;
  v.index = index;
  v.description = description;
  table.push_back(v);
}

void Builder::input(const std::string& name, double min, double max, RealRef ref, int index,
                    const std::string& description, const char* unit) {
  Variable v;
  v.name = name;
  v.causality = Causality::kInput;
  v.variability = Variability::kContinuous;
  v.unit = unit;
  v.min = min;
  v.max = max;
  v.real = ref;
  v.index = index;
  v.description = description;
  table.push_back(v);
}

void Builder::output(const std::string& name, VariableType type, const char* unit,
                     Feedthrough feedthrough, Getter get, int index,
                     const std::string& description) {
  Variable v;
  v.name = name;
  v.type = type;
  v.causality = Causality::kOutput;
  v.variability = type == VariableType::kReal ? Variability::kContinuous : Variability::kDiscrete;
  v.unit = type == VariableType::kReal ? unit : "";
  v.feedthrough = feedthrough;
  v.output = get;
  v.index = index;
  v.description = description;
  table.push_back(v);
}

void Builder::real(const std::string& name, const char* unit, Feedthrough feedthrough, Getter get,
                   const std::string& description, int index) {
  output(name, VariableType::kReal, unit, feedthrough, get, index, description);
}

void Builder::vector3(const std::string& name, const char* unit, Feedthrough feedthrough,
                      Getter get, const std::string& description, const char* const* suffixes) {
  for (int i = 0; i < 3; ++i)
    real(name + "." + suffixes[i], unit, feedthrough, get, description + " (" + suffixes[i] + ")",
         i);
}

}  // namespace vh::fmu::table
