#include "model_description.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace vh::fuzz {
namespace {

struct Tag {
  std::string name;  // "/name" for an end tag
  std::map<std::string, std::string> attributes;
  int line = 0;
};

std::string decodeEntities(const std::string& text) {
  static const std::pair<const char*, char> kEntities[] = {
      {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    bool matched = false;
    if (text[i] == '&') {
      for (const auto& [entity, ch] : kEntities) {
        const std::string e = entity;
        if (text.compare(i, e.size(), e) == 0) {
          out += ch;
          i += e.size();
          matched = true;
          break;
        }
      }
    }
    if (!matched) out += text[i++];
  }
  return out;
}

// The tags of the document in order (comments, the declaration and text skipped).
std::vector<Tag> scanTags(const std::string& text, const std::string& path) {
  std::vector<Tag> tags;
  int line = 1;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + why);
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '<') continue;
    if (text.compare(i, 4, "<!--") == 0 || text.compare(i, 2, "<?") == 0) {
      const std::string close = text[i + 1] == '!' ? "-->" : "?>";
      const std::size_t end = text.find(close, i);
      if (end == std::string::npos) fail("unterminated comment or declaration");
      for (std::size_t k = i; k < end; ++k) line += text[k] == '\n';
      i = end + close.size() - 1;
      continue;
    }
    Tag tag;
    tag.line = line;
    std::size_t k = i + 1;
    while (k < text.size() && !std::isspace(static_cast<unsigned char>(text[k])) &&
           text[k] != '>' && text[k] != '/')
      tag.name += text[k++];
    if (tag.name.empty() && k < text.size() && text[k] == '/') {
      ++k;
      while (k < text.size() && text[k] != '>') tag.name += text[k++];
      tags.push_back(Tag{"/" + tag.name, {}, line});
      i = k;
      continue;
    }
    bool self_closing = false;
    while (true) {
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) {
        line += text[k] == '\n';
        ++k;
      }
      if (k >= text.size()) fail("unterminated tag <" + tag.name);
      if (text[k] == '>') break;
      if (text.compare(k, 2, "/>") == 0) {
        self_closing = true;
        ++k;
        break;
      }
      std::string key;
      while (k < text.size() && text[k] != '=' &&
             !std::isspace(static_cast<unsigned char>(text[k])))
        key += text[k++];
      if (text.compare(k, 2, "=\"") != 0) fail("attribute '" + key + "' without a quoted value");
      const std::size_t end = text.find('"', k + 2);
      if (end == std::string::npos) fail("unterminated value of '" + key + "'");
      tag.attributes[key] = decodeEntities(text.substr(k + 2, end - k - 2));
      k = end + 1;
    }
    const std::string name = tag.name;
    tags.push_back(std::move(tag));
    if (self_closing) tags.push_back(Tag{"/" + name, {}, line});
    i = k;
  }
  return tags;
}

double number(const std::string& text, const std::string& where) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') throw std::runtime_error(where + ": not a number: " + text);
  return x;
}

Causality causalityOf(const std::string& s, const std::string& where) {
  if (s == "parameter") return Causality::kParameter;
  if (s == "calculatedParameter") return Causality::kCalculatedParameter;
  if (s == "input") return Causality::kInput;
  if (s == "output") return Causality::kOutput;
  if (s == "local" || s.empty()) return Causality::kLocal;
  if (s == "independent") return Causality::kIndependent;
  throw std::runtime_error(where + ": unknown causality " + s);
}

Variability variabilityOf(const std::string& s, const std::string& where) {
  if (s == "constant") return Variability::kConstant;
  if (s == "fixed") return Variability::kFixed;
  if (s == "tunable") return Variability::kTunable;
  if (s == "discrete") return Variability::kDiscrete;
  if (s == "continuous" || s.empty()) return Variability::kContinuous;
  throw std::runtime_error(where + ": unknown variability " + s);
}

// The type an element names: FMI 2.0's Real, Integer, Boolean, String; FMI 3.0's Float64,
// Int32, Boolean, String (the only ones these FMUs have).
const Type* typeOf(const std::string& element) {
  static const std::pair<const char*, Type> kTypes[] = {
      {"Real", Type::kReal},     {"Float64", Type::kReal},    {"Integer", Type::kInteger},
      {"Int32", Type::kInteger}, {"Boolean", Type::kBoolean}, {"String", Type::kString}};
  for (const auto& [name, type] : kTypes)
    if (element == name) return &type;
  return nullptr;
}

std::string attribute(const Tag& tag, const std::string& key) {
  const auto it = tag.attributes.find(key);
  return it == tag.attributes.end() ? std::string() : it->second;
}

}  // namespace

bool DeclaredVariable::inRange(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above_min = min_exclusive ? x > min : x >= min;
  return above_min && x <= max;
}

const DeclaredVariable* ModelDescription::find(std::uint32_t vr) const {
  for (const DeclaredVariable& v : variables)
    if (v.vr == vr) return &v;
  return nullptr;
}

const DeclaredVariable* ModelDescription::find(const std::string& name) const {
  for (const DeclaredVariable& v : variables)
    if (v.name == name) return &v;
  return nullptr;
}

ModelDescription readModelDescription(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error(path + ": cannot be read");
  std::stringstream buffer;
  buffer << file.rdbuf();
  ModelDescription md;
  DeclaredVariable current;
  bool in_variable = false, typed = false;
  for (const Tag& tag : scanTags(buffer.str(), path)) {
    const std::string where = path + ":" + std::to_string(tag.line);
    if (tag.name == "fmiModelDescription") {
      md.fmi3 = attribute(tag, "fmiVersion") == "3.0";
      md.guid = attribute(tag, md.fmi3 ? "instantiationToken" : "guid");
    } else if (tag.name == "CoSimulation") {
      md.model_identifier = attribute(tag, "modelIdentifier");
    } else if (tag.name == "Category") {
      md.log_categories.push_back(attribute(tag, "name"));
    } else if (tag.name == "ScalarVariable" || (md.fmi3 && !in_variable && typeOf(tag.name))) {
      // FMI 2.0: <ScalarVariable ...><Real .../></ScalarVariable>; FMI 3.0: <Float64 .../>,
      // one element with both the variable's and the type's attributes.
      current = DeclaredVariable{};
      current.name = attribute(tag, "name");
      current.vr = static_cast<std::uint32_t>(number(attribute(tag, "valueReference"), where));
      current.description = attribute(tag, "description");
      current.causality = causalityOf(attribute(tag, "causality"), where);
      current.variability = variabilityOf(attribute(tag, "variability"), where);
      in_variable = true;
      typed = false;
    }
    if (in_variable && !typed && typeOf(tag.name)) {
      current.type = *typeOf(tag.name);
      typed = true;
      const std::string min = attribute(tag, "min"), max = attribute(tag, "max");
      if (!min.empty()) current.min = number(min, where);
      if (!max.empty()) current.max = number(max, where);
      const std::string start = attribute(tag, "start");
      if (tag.attributes.count("start")) {
        current.has_start = true;
        if (current.type == Type::kString)
          current.start_string = start;
        else if (current.type == Type::kBoolean)
          current.start = start == "true" || start == "1" ? 1.0 : 0.0;
        else
          current.start = number(start, where);
      }
      // "(must be > X)": the generator's way of saying that the bound X is exclusive.
      const std::string marker = "(must be > ";
      const std::size_t at = current.description.rfind(marker);
      if (at != std::string::npos) {
        const std::size_t close = current.description.find(')', at);
        current.min = number(
            current.description.substr(at + marker.size(), close - at - marker.size()), where);
        current.min_exclusive = true;
      }
    } else if (in_variable && tag.name == "Start" && current.type == Type::kString) {
      current.has_start = true;  // FMI 3.0: <String ...><Start value="..."/></String>
      current.start_string = attribute(tag, "value");
    } else if (in_variable && tag.name == "Dimension") {
      current.length = static_cast<std::size_t>(number(attribute(tag, "start"), where));
    } else if (tag.name == "/ScalarVariable" ||
               (md.fmi3 && in_variable && tag.name.size() > 1 && typeOf(tag.name.substr(1)))) {
      if (!in_variable || !typed) throw std::runtime_error(where + ": variable without a type");
      md.variables.push_back(current);
      in_variable = false;
    }
  }
  if (md.guid.empty() || md.variables.empty())
    throw std::runtime_error(path + ": no guid or no variables");
  return md;
}

}  // namespace vh::fuzz
