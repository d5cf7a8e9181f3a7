#include "values.hpp"

#include <algorithm>
#include <cfloat>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

namespace vh::fuzz {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<double>& extremes() {
  static const std::vector<double> values = {
      1e308, 1e300, DBL_MAX, -DBL_MAX,    1e-300, -1e-300,  1e-12, 1e12,  DBL_TRUE_MIN,    4.9e-320,
      -0.0,  0.0,   -1e308,  DBL_MIN / 2, 1e-308, -DBL_MIN, 1e15,  -1e15, 0x1.fffffp-1022, 1.0};
  return values;
}

double typical(Prng& prng, const DeclaredVariable& v) {
  double x;
  if (v.causality == Causality::kInput) {
    x = (v.has_start ? v.start : 0.0) + prng.uniform(-0.4, 0.4);  // a target near the body
  } else if (v.has_start && v.start > 0.0) {
    x = v.start * prng.logUniform(0.5, 2.0);
  } else if (v.has_start && v.start < 0.0) {
    x = v.start * prng.logUniform(0.5, 2.0);
  } else {
    x = prng.uniform(0.0, 1.0);
  }
  if (!v.inRange(x)) {  // pulled back inside, between the start and the bound it crossed
    const double bound = x > v.max ? v.max : v.min;
    x = v.has_start ? v.start + prng.unit() * (bound - v.start) : bound;
    if (!v.inRange(x)) x = v.has_start ? v.start : bound;
  }
  return x;
}

}  // namespace

RealDraw drawReal(Prng& prng, const DeclaredVariable& v) {
  const double r = prng.unit();
  RealDraw d;
  std::vector<double> candidates;
  if (r < 0.60) {
    d.value = typical(prng, v);
    return d;
  }
  if (r < 0.70) {
    d.kind = DrawClass::kBoundary;
    if (std::isfinite(v.min)) {
      if (!v.min_exclusive) candidates.push_back(v.min);
      candidates.push_back(std::nextafter(v.min, kInf));
    }
    if (std::isfinite(v.max)) {
      candidates.push_back(v.max);
      candidates.push_back(std::nextafter(v.max, -kInf));
    }
  } else if (r < 0.76) {
    d.kind = DrawClass::kExtreme;
    for (double x : extremes())
      if (v.inRange(x)) candidates.push_back(x);
  } else if (r < 0.88) {
    d.kind = DrawClass::kOutOfRange;
    if (std::isfinite(v.min)) {
      candidates.push_back(v.min_exclusive ? v.min : std::nextafter(v.min, -kInf));
      candidates.push_back(v.min - 1.0);
      candidates.push_back(-1e308);
      if (v.min == 0.0 && v.min_exclusive) candidates.push_back(-0.0);
      if (v.min == 0.0) candidates.push_back(-DBL_TRUE_MIN);
    }
    if (std::isfinite(v.max)) {
      candidates.push_back(std::nextafter(v.max, kInf));
      candidates.push_back(v.max * 10.0 + 1.0);
      candidates.push_back(DBL_MAX);
    }
  }
  if (candidates.empty()) {
    d.kind = DrawClass::kNonFinite;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    candidates = {nan, -nan, std::numeric_limits<double>::signaling_NaN(), kInf, -kInf};
  }
  d.value = prng.pick(candidates);
  return d;
}

int drawInteger(Prng& prng, const DeclaredVariable& v) {
  const long long lo = std::isfinite(v.min) ? static_cast<long long>(v.min) : INT_MIN;
  const long long hi = std::isfinite(v.max) ? static_cast<long long>(v.max) : INT_MAX;
  const double r = prng.unit();
  if (r < 0.7 && hi - lo < 1000) return static_cast<int>(prng.between(lo, hi));
  if (r < 0.7) {  // a wide range: near the start value, inside the range
    const double x = (v.has_start && v.start != 0.0 ? v.start : 1.0) * prng.logUniform(0.5, 2.0);
    return static_cast<int>(
        std::clamp<double>(std::round(x), static_cast<double>(lo), static_cast<double>(hi)));
  }
  std::vector<long long> candidates = {lo, hi, lo - 1, hi + 1, INT_MIN, INT_MAX, 0, -1};
  long long x = prng.pick(candidates);
  if (x < INT_MIN || x > INT_MAX) x = INT_MIN;
  return static_cast<int>(x);
}

int drawBoolean(Prng& prng) {
  const double r = prng.unit();
  if (r < 0.42) return 0;
  if (r < 0.84) return 1;
  static const std::vector<int> others = {2, -1, INT_MIN, INT_MAX, 255};
  return prng.pick(others);
}

double drawWildReal(Prng& prng) {
  if (prng.chance(0.5)) return prng.pick(extremes());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  static const std::vector<double> others = {nan, kInf, -kInf, -1.0, 2.0, 0.5};
  return prng.pick(others);
}

std::string formatReal(double x) {
  if (std::isnan(x)) return std::signbit(x) ? "-nan" : "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char text[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

}  // namespace vh::fuzz
