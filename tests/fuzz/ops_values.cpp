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

// What a call of fmi2Get<type>/fmi2Set<type> with these references is, before the values: the
// expected statuses, the rule, and whether a build of the simulation may refuse it.
struct Admission {
  unsigned expected = 0;
  std::string rule;
  bool may_need_build = false;
};

namespace {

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

std::string valueText(double x) {
  return formatReal(x);
}
std::string valueText(int x) {
  return std::to_string(x);
}

}  // namespace

template <class T, class Call>
bool Session::getValues(Instance& i, Fn fn, Type type, Call call,
                        std::vector<fmi2ValueReference>& refs, std::vector<T>& values) {
  refs = drawReferences(type, false);
  const bool null_arrays = !refs.empty() && prng_.chance(0.05);
  Admission a = admit(ctx_.md, i.m, fn, type, refs, null_arrays, false);
  const bool valid = a.expected == bit(fmi2OK);
  if (a.may_need_build && valid) a.expected |= bit(fmi2Error);
  values.assign(refs.size(), T{});  // NULL strings, zeros: what was written shows
  const bool null_refs = null_arrays && prng_.chance(0.5);
  const long before = i.sink->messages;
  calling(fn);
  const fmi2Status s =
      call(null_refs ? nullptr : refs.data(), refs.size(), null_arrays ? nullptr : values.data());
  const std::string text = std::string(fnName(fn)) + "(" + refsText(refs, null_refs) +
                           (null_arrays ? ", NULL" : "") + ")";
  check(&i, fn, text, s, a.expected, a.rule, before);
  if (s == fmi2Error && valid && a.may_need_build && i.m.phase == Phase::kInitialization)
    buildRefused(i, text);
  return s == fmi2OK && !null_arrays && i.m.known;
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
  auto call = [&](const fmi2ValueReference* r, size_t n, double* v) {
    return ctx_.fmi.GetReal(i.c, r, n, v);
  };
  if (!getValues(i, Fn::kGetReal, Type::kReal, call, refs, values)) return;
  const bool running = i.m.phase == Phase::kStepComplete || i.m.phase == Phase::kStepFailed ||
                       i.m.phase == Phase::kTerminated;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    readBack(i, Fn::kGetReal, refs[k], values[k]);
    const DeclaredVariable* v = variable(refs[k]);
    if (v != nullptr && !v->settable() && running && !std::isfinite(values[k]) &&
        !i.m.body_uncertain)
      suspicious(i, "non-finite-output", "'" + v->name + "' = " + formatReal(values[k]));
  }
}

void Session::opGetInteger(Instance& i) {
  std::vector<fmi2ValueReference> refs;
  std::vector<fmi2Integer> values;
  auto call = [&](const fmi2ValueReference* r, size_t n, fmi2Integer* v) {
    return ctx_.fmi.GetInteger(i.c, r, n, v);
  };
  if (!getValues(i, Fn::kGetInteger, Type::kInteger, call, refs, values)) return;
  for (std::size_t k = 0; k < refs.size(); ++k) readBack(i, Fn::kGetInteger, refs[k], values[k]);
}

void Session::opGetBoolean(Instance& i) {
  std::vector<fmi2ValueReference> refs;
  std::vector<fmi2Boolean> values;
  auto call = [&](const fmi2ValueReference* r, size_t n, fmi2Boolean* v) {
    return ctx_.fmi.GetBoolean(i.c, r, n, v);
  };
  if (!getValues(i, Fn::kGetBoolean, Type::kBoolean, call, refs, values)) return;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    if (v != nullptr && values[k] != fmi2True && values[k] != fmi2False)
      mismatch(&i, Fn::kGetBoolean, "a Boolean that is neither fmi2True nor fmi2False",
               "'" + v->name + "' = " + std::to_string(values[k]));
    readBack(i, Fn::kGetBoolean, refs[k], values[k]);
  }
}

void Session::opGetString(Instance& i) {
  std::vector<fmi2ValueReference> refs;
  std::vector<fmi2String> values;
  auto call = [&](const fmi2ValueReference* r, size_t n, fmi2String* v) {
    return ctx_.fmi.GetString(i.c, r, n, v);
  };
  if (!getValues(i, Fn::kGetString, Type::kString, call, refs, values)) return;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    if (v == nullptr) continue;
    if (values[k] == nullptr) {
      mismatch(&i, Fn::kGetString, "a NULL string", "'" + v->name + "'");
      continue;
    }
    const std::string got(values[k], strnlen(values[k], 1 << 20));
    if (i.m.urdf_known && got != i.m.urdf)
      mismatch(&i, Fn::kGetString, "reads back another value than was set",
               "'" + v->name + "' = \"" + got + "\", set \"" + i.m.urdf + "\"");
  }
}

template <class T, class Draw, class Call>
void Session::setValues(Instance& i, Fn fn, Type type, Draw draw, Call call) {
  const std::vector<fmi2ValueReference> refs = drawReferences(type, prng_.chance(0.9));
  const bool null_arrays = !refs.empty() && prng_.chance(0.03);
  Admission a = admit(ctx_.md, i.m, fn, type, refs, null_arrays, true);
  std::vector<T> values(refs.size());
  std::string text;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    std::string refused;  // why the value itself is refused, if it is
    values[k] = draw(v, refused);
    if (a.expected == bit(fmi2OK) && !refused.empty())
      a.expected = bit(fmi2Error), a.rule = refused;
    text += (k ? ", " : "") + std::to_string(refs[k]) + (v ? " " + v->name : "") + "=" +
            valueText(values[k]);
  }
  const bool null_refs = null_arrays && prng_.chance(0.5);
  const std::string described = std::string(fnName(fn)) + "(" + (null_refs ? "NULL, " : "") + "{" +
                                text + "}" + (null_arrays ? ", NULL" : "") + ")";
  const long before = i.sink->messages;
  calling(fn);
  const fmi2Status s =
      call(null_refs ? nullptr : refs.data(), refs.size(), null_arrays ? nullptr : values.data());
  check(&i, fn, described, s, a.expected, a.rule, before);
  if (s != fmi2OK || null_arrays) return;
  for (std::size_t k = 0; k < refs.size(); ++k) {
    const DeclaredVariable* v = variable(refs[k]);
    if (v == nullptr) continue;
    const std::size_t idx = indexOf(refs[k]);
    i.m.value[idx] = static_cast<double>(values[k]);
    i.m.value_known[idx] = 1;
    i.m.assigned[idx] = 1;
    const double x = static_cast<double>(values[k]);
    if (v->causality == Causality::kParameter || std::fabs(x) > 1e3 || !std::isfinite(x))
      noteSetting(i.m, *v, valueText(values[k]));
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
  auto call = [&](const fmi2ValueReference* r, size_t n, const double* v) {
    return ctx_.fmi.SetReal(i.c, r, n, v);
  };
  setValues<double>(i, Fn::kSetReal, Type::kReal, draw, call);
}

void Session::opSetInteger(Instance& i) {
  auto draw = [&](const DeclaredVariable* v, std::string& refused) {
    const fmi2Integer x = v ? drawInteger(prng_, *v) : static_cast<fmi2Integer>(prng_.next());
    if (v && !v->inRange(x)) refused = "outside the declared range";
    return x;
  };
  auto call = [&](const fmi2ValueReference* r, size_t n, const fmi2Integer* v) {
    return ctx_.fmi.SetInteger(i.c, r, n, v);
  };
  setValues<fmi2Integer>(i, Fn::kSetInteger, Type::kInteger, draw, call);
}

void Session::opSetBoolean(Instance& i) {
  auto draw = [&](const DeclaredVariable*, std::string& refused) {
    const fmi2Boolean x = drawBoolean(prng_);
    if (x != fmi2True && x != fmi2False) refused = "neither fmi2True nor fmi2False";
    return x;
  };
  auto call = [&](const fmi2ValueReference* r, size_t n, const fmi2Boolean* v) {
    return ctx_.fmi.SetBoolean(i.c, r, n, v);
  };
  setValues<fmi2Boolean>(i, Fn::kSetBoolean, Type::kBoolean, draw, call);
}

void Session::opSetString(Instance& i) {
  const std::vector<fmi2ValueReference> refs = drawReferences(Type::kString, prng_.chance(0.9));
  Admission a = admit(ctx_.md, i.m, Fn::kSetString, Type::kString, refs, false, true);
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
  calling(Fn::kSetString, "fmi2SetString({" + text + "})");
  const fmi2Status s =
      ctx_.fmi.SetString(i.c, refs.data(), refs.size(), null_arrays ? nullptr : values.data());
  const std::string call = "fmi2SetString({" + text + "}" + (null_arrays ? ", NULL" : "") + ")";
  check(&i, Fn::kSetString, call, s, a.expected, a.rule, before);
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
