// Values to set: in range (typical, on a bound, just inside, extreme but allowed), out of range
// (just outside, far outside) and not numbers (NaN, +-inf), drawn for a declared variable.
#pragma once

#include <string>

#include "model_description.hpp"
#include "prng.hpp"

namespace vh::fuzz {

enum class DrawClass { kTypical, kBoundary, kExtreme, kOutOfRange, kNonFinite };

struct RealDraw {
  double value = 0.0;
  DrawClass kind = DrawClass::kTypical;
};

RealDraw drawReal(Prng& prng, const DeclaredVariable& v);
// An fmi2Integer for v: in [min, max] mostly, else just outside, INT_MIN, INT_MAX.
int drawInteger(Prng& prng, const DeclaredVariable& v);
// An fmi2Boolean: fmi2False or fmi2True mostly, else 2, -1, INT_MIN, INT_MAX.
int drawBoolean(Prng& prng);
// A Real that is not a finite number, or a finite one that is huge, tiny or a denormal.
double drawWildReal(Prng& prng);

// The shortest text that reads back to x ("0.1", "nan", "-inf", "-0").
std::string formatReal(double x);

}  // namespace vh::fuzz
