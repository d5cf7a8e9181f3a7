// One sequence from its seed: instantiation (odd arguments first, sometimes), 5 to 60 calls
// drawn with weights that follow the oracle's state (so that sequences reach stepping and FMU
// states), then every state and instance freed. The loop is one for both interfaces; each has
// its table of operations (sequence.cpp: FMI 2.0, sequence3.cpp: FMI 3.0).
#pragma once

#include <cstdint>
#include <iterator>
#include <string>
#include <vector>

#include "session.hpp"

namespace vh::fuzz {

// Runs the sequence of `seed` (FMI 2.0's or, with context.fmi3_interface, FMI 3.0's);
// findings go to the report. Returns false after a Fatal status (the instances are then left
// as they are: no call may be made).
bool runSequence(const Context& context, std::uint64_t seed, Report& report);

enum class Needs { kNothing, kStates, kBytes };  // else the operation weighs 0.3 times as much

// An operation, its weight in every state and what it adds in each (in the order of Phase:
// instantiated, initializationMode, stepComplete, stepFailed, terminated, error). Every
// operation can come in every state (most are refused outside a few); those that move the
// state machine on weigh more where they are allowed.
template <class S>
struct Operation {
  double weight;
  double more[6];
  void (*run)(S&, Instance&);
  Needs needs = Needs::kNothing;
};

template <class S, std::size_t N>
std::vector<double> operationWeights(const Operation<S> (&operations)[N], const Instance& i,
                                     std::size_t bytes_available) {
  std::vector<double> w;
  for (const Operation<S>& op : operations) {
    double x = op.weight + op.more[static_cast<int>(i.m.phase)];
    if ((op.needs == Needs::kStates && i.states.empty()) ||
        (op.needs == Needs::kBytes && bytes_available == 0))
      x *= 0.3;
    w.push_back(x);
  }
  return w;
}

// The sequence through session s: S has opInstantiateOdd(), opInstantiateValid(label),
// instances(), target(), finish(); `version` asks the version functions.
template <class S, std::size_t N, class Version>
bool runOperations(S& s, const Operation<S> (&operations)[N], Version version, Report& report) {
  Prng& prng = s.prng();
  if (prng.chance(0.03)) version(s);
  if (prng.chance(0.3))
    for (long k = prng.between(1, 3); k > 0; --k) s.opInstantiateOdd();
  s.opInstantiateValid("A");
  if (!s.instances().empty() && prng.chance(0.08)) s.opInstantiateValid("B");
  const long length = prng.between(5, 60);
  for (long n = 0; n < length && !s.fatal(); ++n) {
    if (s.instances().empty()) {  // freed, or not instantiated: a new one first
      s.opInstantiateValid(n % 2 ? "B" : "A");
      if (s.instances().empty()) break;
      continue;
    }
    Instance& i = s.target();
    operations[prng.weighted(operationWeights(operations, i, s.bytes().size()))].run(s, i);
  }
  if (s.fatal()) {
    report.finish(s.calls(), s.counts());
    return false;
  }
  s.finish();
  report.finish(s.calls(), s.counts());
  return true;
}

}  // namespace vh::fuzz
