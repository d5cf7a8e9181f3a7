#include "sequence.hpp"

#include "session3.hpp"

namespace vh::fuzz {

namespace {

const Operation<Session> kOperations[] = {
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
     Needs::kStates},
    {0.5, {}, [](Session& s, Instance& i) { s.opFreeFMUstate(i); }},
    {0.3, {}, [](Session& s, Instance& i) { s.opSerializedSize(i); }, Needs::kStates},
    {0.6, {0, 0, 1, 0, 0, 0}, [](Session& s, Instance& i) { s.opSerialize(i); }, Needs::kStates},
    {0.6, {0, 0, 1, 0, 0, 0}, [](Session& s, Instance& i) { s.opDeSerialize(i); }, Needs::kBytes},
    {0.3, {0, 0, 1.5, 1, 0, 0}, [](Session& s, Instance& i) { s.opStateRoundTrip(i); }},
    {0.3, {}, [](Session& s, Instance&) { s.opInstantiateOdd(); }},
    {0.3, {}, [](Session& s, Instance& i) { s.opSecondInstanceOrFree(i); }},
    {0.3, {}, [](Session& s, Instance&) { s.opNullComponent(); }},
    {0.1, {}, [](Session& s, Instance&) { s.opPlatformAndVersion(); }},
};

}  // namespace

bool runSequence(const Context& context, std::uint64_t seed, Report& report) {
  if (context.fmi3_interface) return runSequence3(context, seed, report);
  Session s(context, report, seed);
  return runOperations(
      s, kOperations, [](Session& x) { x.opPlatformAndVersion(); }, report);
}

}  // namespace vh::fuzz
