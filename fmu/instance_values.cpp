// The variables' values: get and set, the checks every set passes (reference, type, state,
// range, finiteness) and, with arrays (FMI 3.0), the count of values a call carries.
#include <cmath>
#include <type_traits>

#include "fmu/instance.hpp"
#include "multibody/urdf_file.hpp"

namespace vh::fmu {

std::string Instance::label(const Variable& v) const {
  return dialect_.arrays ? fmi3Name(v) : v.name;
}

const Variable& Instance::variableAt(ValueReference vr) const {
  return dialect_.arrays && vr == timeReference() ? timeVariable() : variables()[vr];
}

size_t Instance::width(ValueReference vr) const {
  return dialect_.arrays ? static_cast<size_t>(variableAt(vr).array_length) : 1;
}

const Variable* Instance::lookup(ValueReference vr, VariableType type, const char* function,
                                 const std::string& value) const {
  const std::vector<Variable>& table = variables();
  const std::string shown = value.empty() ? "" : " (value " + value + ")";
  if (dialect_.arrays && vr == timeReference()) {
    if (type == VariableType::kReal) return &timeVariable();
    refuse(std::string(function) + ": value reference " + std::to_string(vr) + shown +
           " is 'time', a " + dialect_.type_names[0] + " variable, not " +
           dialect_.type_names[static_cast<int>(type)]);
    return nullptr;
  }
  if (vr >= table.size()) {
    refuse(std::string(function) + ": value reference " + std::to_string(vr) + shown +
           " does not exist (0.." + std::to_string(table.size() - 1) + ")");
    return nullptr;
  }
  const Variable& v = table[vr];
  if (width(vr) == 0) {  // an array's element other than its first: no FMI 3.0 variable
    ValueReference first = vr;
    while (first > 0 && table[first - 1].array == v.array) --first;
    refuse(std::string(function) + ": value reference " + std::to_string(vr) + shown +
           " does not exist: it falls inside the array '" + v.array + "' (value reference " +
           std::to_string(first) + ", " + std::to_string(table[first].array_length) + " values)");
    return nullptr;
  }
  if (v.type != type) {
    const char* const* names = dialect_.type_names;
    refuse(std::string(function) + ": value reference " + std::to_string(vr) + shown + " is '" +
           label(v) + "', a " + names[static_cast<int>(v.type)] + " variable, not " +
           names[static_cast<int>(type)]);
    return nullptr;
  }
  return &v;
}

bool Instance::countMatches(const char* function, const ValueReference vr[], size_t n,
                            VariableType type, size_t n_values) const {
  if (!dialect_.arrays) return true;  // FMI 2.0: one value per reference, by signature
  size_t total = 0;
  for (size_t i = 0; i < n; ++i) {
    if (lookup(vr[i], type, function) == nullptr) return false;
    total += width(vr[i]);
  }
  if (total == n_values) return true;
  refuse(std::string(function) + ": nValues = " + std::to_string(n_values) + ", but the " +
         std::to_string(n) + " value reference(s) hold " + std::to_string(total) +
         " value(s) (an array counts its elements)");
  return false;
}

bool Instance::readable(const Variable& v, const char* function) {
  if (v.output == nullptr) return true;  // parameters, inputs, time
  try {
    if (phase_ == kInitialization) ensureSimulation();
  } catch (const std::exception& e) {
    refuse(std::string(function) + ": '" + label(v) + "' cannot be computed: " + e.what());
    return false;
  }
  if (!simulation_) {
    refuse(std::string(function) + ": '" + label(v) + "' is not available: no simulation");
    return false;
  }
  return true;
}

// The value of one variable as a double (outputs from the simulation, the rest from values_).
double Instance::numberNow(const Variable& v) {
  if (v.causality == Causality::kIndependent) return time();
  if (v.output) {
    const OutputView view{*simulation_, simulation_->outputs(), simulation_->control()};
    return v.output(view, v.index);
  }
  if (v.real) return v.real(values_, v.index);
  if (v.integer) return v.integer(values_);
  return v.boolean(values_, v.index) ? 1.0 : 0.0;
}

template <class T>
Status Instance::getNumbers(Call call, VariableType type, const ValueReference vr[], size_t n,
                            T value[], size_t n_values) {
  const char* function = name(call);
  if (!allowed(function, kReadable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, vr, n, type, n_values)) return Status::kError;
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    const Variable* v = lookup(vr[i], type, function);
    if (v == nullptr || !readable(*v, function)) return Status::kError;
    for (size_t e = 0; e < width(vr[i]); ++e, ++k) {
      const double x = numberNow(variableAt(vr[i] + e));
      if (type == VariableType::kBoolean)
        value[k] = static_cast<T>(x != 0.0);  // 1 or 0 (FMI 2.0's int), or a bool (FMI 3.0)
      else
        value[k] = static_cast<T>(x);
    }
  }
  return Status::kOK;
}

Status Instance::getReal(const ValueReference vr[], size_t n, double value[], size_t n_values) {
  return getNumbers(Call::kGetReal, VariableType::kReal, vr, n, value, n_values);
}

Status Instance::getInteger(const ValueReference vr[], size_t n, int value[], size_t n_values) {
  return getNumbers(Call::kGetInteger, VariableType::kInteger, vr, n, value, n_values);
}

template <class B>
Status Instance::getBooleans(const ValueReference vr[], size_t n, B value[], size_t n_values) {
  return getNumbers(Call::kGetBoolean, VariableType::kBoolean, vr, n, value, n_values);
}
template Status Instance::getBooleans<int>(const ValueReference[], size_t, int[], size_t);
template Status Instance::getBooleans<bool>(const ValueReference[], size_t, bool[], size_t);

Status Instance::getString(const ValueReference vr[], size_t n, const char* value[],
                           size_t n_values) {
  const char* function = name(Call::kGetString);
  if (!allowed(function, kReadable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, vr, n, VariableType::kString, n_values)) return Status::kError;
  for (size_t i = 0; i < n; ++i)
    if (lookup(vr[i], VariableType::kString, function) == nullptr) return Status::kError;
  // One copy per value asked for (the same variable may be asked twice); the pointers stay
  // valid until the next call, as FMI 2.0 and 3.0 allow.
  string_buffers_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    string_buffers_[i] = v.string(values_);
    value[i] = string_buffers_[i].c_str();
  }
  return Status::kOK;
}

Status Instance::checkSettable(const Variable& v, const char* function,
                               const std::string& value) const {
  const std::string what = std::string(function) + ": '" + label(v) + "' = " + value;
  if (!v.settable())
    return refuse(what + " refused: '" + label(v) + "' is " +
                  (v.causality == Causality::kOutput        ? "an output"
                   : v.causality == Causality::kIndependent ? "the independent variable"
                                                            : "a calculated parameter") +
                  " and cannot be set");
  const bool fixed = v.causality == Causality::kParameter && v.variability == Variability::kFixed;
  const unsigned phases =
      fixed ? (kInstantiated | kInitialization) : (kInstantiated | kInitialization | kStepComplete);
  if (!(phase_ & phases))
    return refuse(what + " refused: '" + label(v) + "' is " +
                  (fixed ? std::string("a fixed parameter: it can only be set before ") +
                               name(Call::kExitInitializationMode)
                         : std::string("not settable in this state (only before or between "
                                       "steps)")));
  return Status::kOK;
}

void Instance::applyToSimulation(const Variable& v) {
  if (phase_ != kStepComplete || !simulation_) return;  // before: ensureSimulation applies all
  if (v.causality == Causality::kInput)
    simulation_->setInputs(values_.inputs);
  else
    simulation_->setControllerParameters(values_.settings.control);
}

// No Real, Integer or Boolean array is settable (the arrays are outputs), but the checks go
// element by element all the same: a refused call changes nothing.
Status Instance::setReal(const ValueReference vr[], size_t n, const double value[],
                         size_t n_values) {
  const char* function = name(Call::kSetReal);
  if (!allowed(function, kSettable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, vr, n, VariableType::kReal, n_values)) return Status::kError;
  // All values are checked before any is applied: a refused call changes nothing.
  size_t k = 0;
  for (size_t i = 0; i < n; ++i) {
    if (lookup(vr[i], VariableType::kReal, function, formatNumber(value[k])) == nullptr)
      return Status::kError;
    for (size_t e = 0; e < width(vr[i]); ++e, ++k) {
      const Variable& v = variableAt(vr[i] + e);
      const double x = value[k];
      if (checkSettable(v, function, formatNumber(x)) != Status::kOK) return Status::kError;
      if (!std::isfinite(x))
        return refuse(std::string(function) + ": '" + label(v) + "' = " + formatNumber(x) +
                      " is not a finite number");
      if (!acceptable(v, x))
        return refuse(std::string(function) + ": '" + label(v) + "' = " + formatNumber(x) +
                      " is out of its range " + rangeText(v));
    }
  }
  k = 0;
  for (size_t i = 0; i < n; ++i) {
    for (size_t e = 0; e < width(vr[i]); ++e, ++k) {
      const Variable& v = variableAt(vr[i] + e);
      v.real(values_, v.index) = value[k];
      assigned_[vr[i] + e] = true;
      applyToSimulation(v);
    }
  }
  return Status::kOK;
}

Status Instance::setInteger(const ValueReference vr[], size_t n, const int value[],
                            size_t n_values) {
  const char* function = name(Call::kSetInteger);
  if (!allowed(function, kSettable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, vr, n, VariableType::kInteger, n_values)) return Status::kError;
  // All values are checked before any is applied: a refused call changes nothing. No Integer
  // array exists, so one value per reference.
  for (size_t i = 0; i < n; ++i) {
    const std::string shown = std::to_string(value[i]);
    const Variable* v = lookup(vr[i], VariableType::kInteger, function, shown);
    if (v == nullptr || checkSettable(*v, function, shown) != Status::kOK) return Status::kError;
    if (!acceptable(*v, value[i]))
      return refuse(std::string(function) + ": '" + label(*v) + "' = " + shown +
                    " is out of its range " + rangeText(*v));
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    v.integer(values_) = value[i];
    assigned_[vr[i]] = true;
  }
  return Status::kOK;
}

template <class B>
Status Instance::setBooleans(const ValueReference vr[], size_t n, const B value[],
                             size_t n_values) {
  const char* function = name(Call::kSetBoolean);
  if (!allowed(function, kSettable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, vr, n, VariableType::kBoolean, n_values)) return Status::kError;
  for (size_t i = 0; i < n; ++i) {
    const std::string shown = std::to_string(static_cast<int>(value[i]));
    const Variable* v = lookup(vr[i], VariableType::kBoolean, function, shown);
    if (v == nullptr || checkSettable(*v, function, shown) != Status::kOK) return Status::kError;
    // FMI 2.0's Boolean is an int: only 1 and 0 mean something.
    if constexpr (std::is_same_v<B, int>) {
      if (value[i] != 1 && value[i] != 0)
        return refuse(std::string(function) + ": '" + label(*v) + "' = " + shown +
                      " is neither fmi2True (1) nor fmi2False (0)");
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    v.boolean(values_, v.index) = value[i] == 1;
    assigned_[vr[i]] = true;
    applyToSimulation(v);
  }
  return Status::kOK;
}
template Status Instance::setBooleans<int>(const ValueReference[], size_t, const int[], size_t);
template Status Instance::setBooleans<bool>(const ValueReference[], size_t, const bool[], size_t);

Status Instance::setString(const ValueReference vr[], size_t n, const char* const value[],
                           size_t n_values) {
  const char* function = name(Call::kSetString);
  if (!allowed(function, kSettable)) return Status::kError;
  if (n > 0 && (vr == nullptr || value == nullptr))
    return refuse(std::string(function) + ": NULL argument");
  if (!countMatches(function, vr, n, VariableType::kString, n_values)) return Status::kError;
  for (size_t i = 0; i < n; ++i) {
    const std::string shown = value[i] ? std::string("'") + value[i] + "'" : "NULL";
    const Variable* v = lookup(vr[i], VariableType::kString, function, shown);
    if (v == nullptr || checkSettable(*v, function, shown) != Status::kOK) return Status::kError;
    if (value[i] == nullptr) return refuse(std::string(function) + ": '" + label(*v) + "' = NULL");
    const std::string path = value[i];
    const std::string problem = path.empty() ? std::string() : urdfFileProblem(path);
    if (!problem.empty())
      return refuse(std::string(function) + ": '" + label(*v) + "' = '" + path + "': " + problem);
  }
  for (size_t i = 0; i < n; ++i) {
    const Variable& v = variables()[vr[i]];
    v.string(values_) = value[i];
    assigned_[vr[i]] = true;
  }
  return Status::kOK;
}

}  // namespace vh::fmu
