// fmi2Get/Set{Real,Integer,Boolean,String}: value references of the right type and others,
// NULL arrays, values in and out of the declared ranges; a refused call changes nothing (all or
// nothing), which the values read back show.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "session.hpp"
#include "values.hpp"

namespace vh::fuzz {

namespace {

std::string refsText(const std::vector<fmi2ValueReference>& refs, bool null_refs) {
  if (null_refs) return "NULL";
  std::string text = "{";
  for (std::size_t k = 0; k < refs.size(); ++k) text += (k ? "," : "") + std::to_string(refs[k]);
  return text + "}";
}

}  // namespace

Admission admit(const ModelDescription& md, const InstanceModel& m, Fn fn, Type type,
                const std::vector<fmi2ValueReference>& refs, bool null_arrays, bool setting) {
  Admission a;
  a.expected = bit(fmi2OK);
  a.rule = "valid";
  auto refuse = [&](const std::string& rule) {
    if (a.expected == bit(fmi2Error)) return;
    a.expected = bit(fmi2Error);
    a.rule = rule;
  };
  if (!allowedIn(fn, m.phase)) refuse("state");
  if (null_arrays && !refs.empty()) refuse("NULL array");
  for (fmi2ValueReference vr : refs) {
    const DeclaredVariable* v = md.find(static_cast<std::uint32_t>(vr));
    if (v == nullptr) {
      refuse("unknown value reference");
    } else if (v->type != type) {
      refuse("value reference of another type");
    } else if (setting && !v->settable()) {
      refuse("an output or calculated parameter");
    } else if (setting && !settableIn(*v, m.phase)) {
      refuse(v->fixed() ? "a fixed parameter after initialization" : "not settable in this state");
    } else if (!setting && !v->settable() &&
               (m.phase == Phase::kInitialization || m.phase == Phase::kError)) {
      a.may_need_build = true;  // outputs need a simulation
    }
  }
  return a;
}

namespace {

std::string valueText(double x) {
  return formatReal(x);
}
std::string valueText(int x) {
  return std::to_string(x);
}

// Bytes past nValues that a getter must leave alone (FMI 3.0: nValues is the buffer's length).
constexpr std::size_t kCanary = 4;
constexpr unsigned char kCanaryByte = 0xa5;

template <class T>
void fillCanary(std::vector<T>& values, std::size_t given) {
  std::memset(reinterpret_cast<unsigned char*>(values.data() + given), kCanaryByte,
              sizeof(T) * kCanary);
}

template <class T>
bool canaryIntact(const std::vector<T>& values, std::size_t given) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(values.data() + given);
  for (std::size_t k = 0; k < sizeof(T) * kCanary; ++k)
    if (bytes[k] != kCanaryByte) return false;
  return true;
}

}  // namespace

Counts Session::drawCounts(const std::vector<fmi2ValueReference>& refs, Admission& a) {
  Counts c;
  for (fmi2ValueReference vr : refs) {
    const DeclaredVariable* v = variable(vr);
    c.first.push_back(c.right);
    c.right += v != nullptr ? v->length : 1;
  }
  c.given = c.right;
  if (!fmi3_ || !prng_.chance(0.12)) return c;
  // FMI 3.0: nValues must be the values the references hold, an array's elements each.
  c.given = prng_.pick(std::vector<std::size_t>{c.right + 1, c.right * 2, 0, 1, c.right + 45,
                                                c.right > 0 ? c.right - 1 : 3});
  if (c.given != c.right && a.expected != bit(fmi2Error))
    a.expected = bit(fmi2Error), a.rule = "nValues is not the values the references hold";
  return c;
}

std::string Session::valuesCall(Fn fn, const std::vector<fmi2ValueReference>& refs, bool null_refs,
                                const std::string& values, bool null_values,
                                const Counts& counts) const {
  return std::string(fnName(fn)) + "(" + refsText(refs, null_refs) +
         (null_values      ? ", NULL"
          : values.empty() ? ""
                           : ", " + values) +
         (fmi3_
              ? ", nValues=" + std::to_string(counts.given) + " of " + std::to_string(counts.right)
              : "") +
         ")";
}

template <class T, class Call>
bool Session::getValues(Instance& i, Fn fn, Type type, Call call,
                        std::vector<fmi2ValueReference>& refs, std::vector<T>& values,
                        Counts& counts) {
  refs = drawReferences(type, false);
  const bool null_arrays = !refs.empty() && prng_.chance(0.05);
  Admission a = admit(ctx_.md, i.m, fn, type, refs, null_arrays, false);
  counts = drawCounts(refs, a);
  const bool valid = a.expected == bit(fmi2OK);
  if (a.may_need_build && valid) a.expected |= bit(fmi2Error);
  values.assign(counts.given + kCanary, T{});  // NULL strings, zeros: what was written shows
  fillCanary(values, counts.given);
  const bool null_refs = null_arrays && prng_.chance(0.5);
  const long before = i.sink->messages;
  calling(fn);
  const fmi2Status s = call(null_refs ? nullptr : refs.data(), refs.size(),
                            null_arrays ? nullptr : values.data(), counts.given);
  const std::string text = valuesCall(fn, refs, null_refs, "", null_arrays, counts);
  check(&i, fn, text, s, a.expected, a.rule, before);
  if (!canaryIntact(values, counts.given))
    mismatch(&i, fn, "wrote past the values it was given", text);
  values.resize(counts.given);
  if (s == fmi2Error && valid && a.may_need_build && i.m.phase == Phase::kInitialization)
    buildRefused(i, text);
  return s == fmi2OK && !null_arrays && i.m.known && counts.given == counts.right;
}

void Session::readBack(Instance& i, Fn fn, fmi2ValueReference vr, double got) {
  const DeclaredVariable* v = variable(vr);
  if (v == nullptr || !v->settable()) return;
  const std::size_t idx = indexOf(vr);
  // Whatever the FMU chose for it (a start value, one that follows the body), a parameter or
  // input holds a value it would accept from the master.
  if (v->type != Type::kBoolean && !v->inRange(got))
    mismatch(&i, fn, "holds a value outside the declared range",
             "'" + v->name + "' = " + formatReal(got));
  if (i.m.value_known[idx] && std::memcmp(&got, &i.m.value[idx], sizeof(double)) != 0)
    mismatch(&i, fn, "reads back another value than was set",
             "'" + v->name + "' = " + formatReal(got) + ", set " + formatReal(i.m.value[idx]));
  // An input the master did not set follows the body, which a build may still change.
  if (!i.m.pending_build || i.m.assigned[idx] || v->causality != Causality::kInput) {
    i.m.value[idx] = got;
    i.m.value_known[idx] = 1;
  }
}

void Session::opGetReal(Instance& i) {
  std::vector<fmi2ValueReference> refs;
  std::vector<double> values;
  Counts counts;
  auto call = [&](const fmi2ValueReference* r, size_t n, double* v, size_t n_values) {
    return callGetReal(i, r, n, v, n_values);
  };
  if (!getValues(i, as(Fn::kGetReal), Type::kReal, call, refs, values, counts)) return;
  const bool running = i.m.phase == Phase::kStepComplete || i.m.phase == Phase::kStepFailed ||
                       i.m.phase == Phase::kTerminated;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const double x = values[counts.first[k]];
    readBack(i, as(Fn::kGetReal), refs[k], x);
    const DeclaredVariable* v = variable(refs[k]);
    if (v != nullptr && !v->settable() && running && !std::isfinite(x) && !i.m.body_uncertain)
      suspicious(i, "non-finite-output", "'" + v->name + "' = " + formatReal(x));
  }
}

void Session::opGetInteger(Instance& i) {
  std::vector<fmi2ValueReference> refs;
  std::vector<fmi2Integer> values;
  Counts counts;
  auto call = [&](const fmi2ValueReference* r, size_t n, fmi2Integer* v, size_t n_values) {
    return callGetInteger(i, r, n, v, n_values);
  };
  if (!getValues(i, as(Fn::kGetInteger), Type::kInteger, call, refs, values, counts)) return;
  for (std::size_t k = 0; k < refs.size(); ++k)
    readBack(i, as(Fn::kGetInteger), refs[k], values[counts.first[k]]);
}

void Session::opGetBoolean(Instance& i) {
  std::vector<fmi2ValueReference> refs;
  std::vector<fmi2Boolean> values;
  Counts counts;
  auto call = [&](const fmi2ValueReference* r, size_t n, fmi2Boolean* v, size_t n_values) {
    return callGetBoolean(i, r, n, v, n_values);
  };
  if (!getValues(i, as(Fn::kGetBoolean), Type::kBoolean, call, refs, values, counts)) return;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    const fmi2Boolean x = values[counts.first[k]];
    if (v != nullptr && x != fmi2True && x != fmi2False)
      mismatch(&i, as(Fn::kGetBoolean), "a Boolean that is neither true nor false",
               "'" + v->name + "' = " + std::to_string(x));
    readBack(i, as(Fn::kGetBoolean), refs[k], x);
  }
}

void Session::opGetString(Instance& i) {
  std::vector<fmi2ValueReference> refs;
  std::vector<fmi2String> values;
  Counts counts;
  auto call = [&](const fmi2ValueReference* r, size_t n, fmi2String* v, size_t n_values) {
    return callGetString(i, r, n, v, n_values);
  };
  if (!getValues(i, as(Fn::kGetString), Type::kString, call, refs, values, counts)) return;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    if (v == nullptr) continue;
    const fmi2String got = values[counts.first[k]];
    if (got == nullptr) {
      mismatch(&i, as(Fn::kGetString), "a NULL string", "'" + v->name + "'");
      continue;
    }
    const std::string text(got, strnlen(got, 1 << 20));
    if (i.m.urdf_known && text != i.m.urdf)
      mismatch(&i, as(Fn::kGetString), "reads back another value than was set",
               "'" + v->name + "' = \"" + text + "\", set \"" + i.m.urdf + "\"");
  }
}

template <class T, class Draw, class Call>
void Session::setValues(Instance& i, Fn fn, Type type, Draw draw, Call call) {
  const std::vector<fmi2ValueReference> refs = drawReferences(type, prng_.chance(0.9));
  const bool null_arrays = !refs.empty() && prng_.chance(0.03);
  Admission a = admit(ctx_.md, i.m, fn, type, refs, null_arrays, true);
  std::vector<T> values;
  std::string text;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    for (std::size_t e = 0; e < (v != nullptr ? v->length : 1); ++e) {
      std::string refused;  // why the value itself is refused, if it is
      values.push_back(draw(v, refused));
      if (a.expected == bit(fmi2OK) && !refused.empty())
        a.expected = bit(fmi2Error), a.rule = refused;
      text += (text.empty() ? "" : ", ") + std::to_string(refs[k]) + (v ? " " + v->name : "") +
              (e > 0 ? "[" + std::to_string(e + 1) + "]" : "") + "=" + valueText(values.back());
    }
  }
  const Counts counts = drawCounts(refs, a);
  values.resize(std::max<std::size_t>(counts.given, 1));  // nValues is what the FMU may read
  const bool null_refs = null_arrays && prng_.chance(0.5);
  const std::string described =
      valuesCall(fn, refs, null_refs, "{" + text + "}", null_arrays, counts);
  const long before = i.sink->messages;
  calling(fn);
  const fmi2Status s = call(null_refs ? nullptr : refs.data(), refs.size(),
                            null_arrays ? nullptr : values.data(), counts.given);
  check(&i, fn, described, s, a.expected, a.rule, before);
  if (s != fmi2OK || null_arrays || counts.given != counts.right) return;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    if (v == nullptr) continue;
    const std::size_t idx = indexOf(refs[k]);
    const double x = static_cast<double>(values[counts.first[k]]);
    i.m.value[idx] = x;
    i.m.value_known[idx] = 1;
    i.m.assigned[idx] = 1;
    if (v->causality == Causality::kParameter || std::fabs(x) > 1e3 || !std::isfinite(x))
      noteSetting(i.m, *v, valueText(values[counts.first[k]]));
    if (v->fixed()) fixedSettingChanged(i.m);
  }
}

void Session::opSetReal(Instance& i) {
  auto draw = [&](const DeclaredVariable* v, std::string& refused) {
    const double x = v && v->type == Type::kReal ? drawReal(prng_, *v).value : drawWildReal(prng_);
    if (v && !v->inRange(x))
      refused = std::isfinite(x) ? "outside the declared range" : "not a finite number";
    return x;
  };
  auto call = [&](const fmi2ValueReference* r, size_t n, const double* v, size_t n_values) {
    return callSetReal(i, r, n, v, n_values);
  };
  setValues<double>(i, as(Fn::kSetReal), Type::kReal, draw, call);
}

void Session::opSetInteger(Instance& i) {
  auto draw = [&](const DeclaredVariable* v, std::string& refused) {
    const fmi2Integer x = v ? drawInteger(prng_, *v) : static_cast<fmi2Integer>(prng_.next());
    if (v && !v->inRange(x)) refused = "outside the declared range";
    return x;
  };
  auto call = [&](const fmi2ValueReference* r, size_t n, const fmi2Integer* v, size_t n_values) {
    return callSetInteger(i, r, n, v, n_values);
  };
  setValues<fmi2Integer>(i, as(Fn::kSetInteger), Type::kInteger, draw, call);
}

void Session::opSetBoolean(Instance& i) {
  auto draw = [&](const DeclaredVariable*, std::string& refused) {
    // FMI 3.0's Boolean is C's bool: a master cannot pass anything but true and false.
    const fmi2Boolean x = fmi3_ ? static_cast<fmi2Boolean>(prng_.below(2)) : drawBoolean(prng_);
    if (x != fmi2True && x != fmi2False) refused = "neither fmi2True nor fmi2False";
    return x;
  };
  auto call = [&](const fmi2ValueReference* r, size_t n, const fmi2Boolean* v, size_t n_values) {
    return callSetBoolean(i, r, n, v, n_values);
  };
  setValues<fmi2Boolean>(i, as(Fn::kSetBoolean), Type::kBoolean, draw, call);
}

void Session::opSetString(Instance& i) {
  const Fn fn = as(Fn::kSetString);
  const std::vector<fmi2ValueReference> refs = drawReferences(Type::kString, prng_.chance(0.9));
  Admission a = admit(ctx_.md, i.m, fn, Type::kString, refs, false, true);
  const UrdfFiles& files = ctx_.urdf_files;
  std::vector<std::string> strings(refs.size());
  std::vector<fmi2String> values(refs.size());
  std::string text;
  bool uncertain = false;  // a file that may not build a body
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const double r = prng_.unit();
    bool null_value = false;
    if (r < 0.22) {
      strings[k] = "";
    } else if (r < 0.42) {
      strings[k] = prng_.pick(files.same_body);
    } else if (r < 0.72) {
      strings[k] = prng_.pick(files.refused);
      if (a.expected == bit(fmi2OK)) a.expected = bit(fmi2Error), a.rule = "not a readable URDF";
    } else if (r < 0.8) {
      strings[k] = prng_.pick(files.not_urdf);
      if (a.expected == bit(fmi2OK)) a.expected |= bit(fmi2Error);
      uncertain = true;
    } else if (r < 0.97) {
      strings[k] = writeDamagedUrdf(
          files, prng_,
          "damaged-" + std::to_string(seed_) + "-" + std::to_string(damaged_files_++) + ".urdf");
      damaged_paths_.push_back(strings[k]);
      uncertain = true;
    } else {
      null_value = true;
      if (a.expected == bit(fmi2OK)) a.expected = bit(fmi2Error), a.rule = "NULL string";
    }
    values[k] = null_value ? nullptr : strings[k].c_str();
    text += (k ? ", " : "") + std::to_string(refs[k]) + "=" +
            (null_value ? "NULL" : "\"" + strings[k] + "\"");
  }
  const bool null_arrays = !refs.empty() && prng_.chance(0.03);
  if (null_arrays) a.expected = bit(fmi2Error), a.rule = "NULL array";
  const long before = i.sink->messages;
  const Counts counts{{}, refs.size(), refs.size()};  // no String array
  const std::string call = valuesCall(fn, refs, false, "{" + text + "}", null_arrays, counts);
  calling(fn, call);
  const fmi2Status s = callSetString(i, refs.data(), refs.size(),
                                     null_arrays ? nullptr : values.data(), refs.size());
  check(&i, fn, call, s, a.expected, a.rule, before);
  if (s != fmi2OK || null_arrays) return;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    if (v == nullptr || values[k] == nullptr) continue;
    i.m.urdf = strings[k];
    i.m.assigned[indexOf(refs[k])] = 1;
    noteSetting(i.m, *v, "\"" + strings[k] + "\"");
  }
  // A file accepted that is not the FMU's own body (or one it should have refused): building
  // may fail, and the targets the master did not set follow that body's standing pose.
  bool same_body = true;
  for (const std::string& path : strings)
    if (!path.empty() &&
        std::find(files.same_body.begin(), files.same_body.end(), path) == files.same_body.end())
      same_body = false;
  if (uncertain || !same_body) {
    i.m.body_uncertain = true;
    fixedSettingChanged(i.m);
  }
}

}  // namespace vh::fuzz
