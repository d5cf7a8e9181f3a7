#include "sequence.hpp"

namespace vh::fuzz {

namespace {

// An operation, its weight in every state and what it adds in each (in the order of Phase:
// instantiated, initializationMode, stepComplete, stepFailed, terminated, error). Every
// operation can come in every state (most are refused outside a few); those that move the
// state machine on weigh more where they are allowed.
struct Operation {
  double weight;
  double more[6];
  void (*run)(Session&, Instance&);
  enum Needs { kNothing, kStates, kBytes } needs = kNothing;  // else it weighs 0.3 times as much
};

const Operation kOperations[] = {
    {0.5, {}, [](Session& s, Instance& i) { s.opSetDebugLogging(i); }},
    {0.3, {4, 0, 0, 0, 0, 0}, [](Session& s, Instance& i) { s.opSetupExperiment(i); }},
    {0.3, {6, 0, 0, 0, 0, 0}, [](Session& s, Instance& i) { s.opEnterInitializationMode(i); }},
    {0.3, {0, 8, 0, 0, 0, 0}, [](Session& s, Instance& i) { s.opExitInitializationMode(i); }},
    {0.5, {0, 0, 16, 0, 0, 0}, [](Session& s, Instance& i) { s.opDoStep(i); }},
    {0.3, {0, 0, 0.5, 3, 0, 0}, [](Session& s, Instance& i) { s.opTerminate(i); }},
    {0.4, {0, 0, 0, 3, 4, 5}, [](Session& s, Instance& i) { s.opReset(i); }},
    {1.0, {0, 0, 0, 2, 1, 0}, [](Session& s, Instance& i) { s.opStatus(i); }},
    {0.7, {}, [](Session& s, Instance& i) { s.opUnsupported(i); }},
    {1.5, {0, 2, 2, 0, 0, 0}, [](Session& s, Instance& i) { s.opGetReal(i); }},
    {0.5, {}, [](Session& s, Instance& i) { s.opGetInteger(i); }},
    {0.5, {}, [](Session& s, Instance& i) { s.opGetBoolean(i); }},
    {0.4, {}, [](Session& s, Instance& i) { s.opGetString(i); }},
    {1.0, {6, 4, 3, 0, 0, 0}, [](Session& s, Instance& i) { s.opSetReal(i); }},
    {0.3, {1, 0, 0, 0, 0, 0}, [](Session& s, Instance& i) { s.opSetInteger(i); }},
    {0.4, {1, 0, 0, 0, 0, 0}, [](Session& s, Instance& i) { s.opSetBoolean(i); }},
    {0.4, {1.5, 0.5, 0, 0, 0, 0}, [](Session& s, Instance& i) { s.opSetString(i); }},
    {1.0, {0, 0, 1.5, 0, 0, 0}, [](Session& s, Instance& i) { s.opGetFMUstate(i); }},
    {0.8,
     {0, 0, 1.5, 3, 2, 2},
     [](Session& s, Instance& i) { s.opSetFMUstate(i); },
     Operation::kStates},
    {0.5, {}, [](Session& s, Instance& i) { s.opFreeFMUstate(i); }},
    {0.3, {}, [](Session& s, Instance& i) { s.opSerializedSize(i); }, Operation::kStates},
    {0.6,
     {0, 0, 1, 0, 0, 0},
     [](Session& s, Instance& i) { s.opSerialize(i); },
     Operation::kStates},
    {0.6,
     {0, 0, 1, 0, 0, 0},
     [](Session& s, Instance& i) { s.opDeSerialize(i); },
     Operation::kBytes},
    {0.3, {0, 0, 1.5, 1, 0, 0}, [](Session& s, Instance& i) { s.opStateRoundTrip(i); }},
    {0.3, {}, [](Session& s, Instance&) { s.opInstantiateOdd(); }},
    {0.3, {}, [](Session& s, Instance& i) { s.opSecondInstanceOrFree(i); }},
    {0.3, {}, [](Session& s, Instance&) { s.opNullComponent(); }},
    {0.1, {}, [](Session& s, Instance&) { s.opPlatformAndVersion(); }},
};

std::vector<double> weights(const Instance& i, std::size_t bytes_available) {
  std::vector<double> w;
  for (const Operation& op : kOperations) {
    double x = op.weight + op.more[static_cast<int>(i.m.phase)];
    if ((op.needs == Operation::kStates && i.states.empty()) ||
        (op.needs == Operation::kBytes && bytes_available == 0))
      x *= 0.3;
    w.push_back(x);
  }
  return w;
}

}  // namespace

bool runSequence(const Context& context, std::uint64_t seed, Report& report) {
  Session s(context, report, seed);
  Prng& prng = s.prng();
  if (prng.chance(0.03)) s.opPlatformAndVersion();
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
    kOperations[prng.weighted(weights(i, s.bytes().size()))].run(s, i);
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
