// FMI 3.0's table of operations: the FMI 2.0 ones it shares (session.hpp, through FMI 3.0's
// functions) and its own (session3.hpp), weighted as FMI 2.0's.
#include "sequence.hpp"
#include "session3.hpp"

namespace vh::fuzz {

namespace {

const Operation<Session3> kOperations3[] = {
    {0.5, {}, [](Session3& s, Instance& i) { s.opSetDebugLogging(i); }},
    {0.3, {10, 0, 0, 0, 0, 0}, [](Session3& s, Instance& i) { s.opEnterInitializationMode(i); }},
    {0.3, {0, 8, 0, 0, 0, 0}, [](Session3& s, Instance& i) { s.opExitInitializationMode(i); }},
    {0.5, {0, 0, 16, 0, 0, 0}, [](Session3& s, Instance& i) { s.opDoStep(i); }},
    {0.3, {0, 0, 0.5, 3, 0, 0}, [](Session3& s, Instance& i) { s.opTerminate(i); }},
    {0.4, {0, 0, 0, 3, 4, 5}, [](Session3& s, Instance& i) { s.opReset(i); }},
    {0.5, {}, [](Session3& s, Instance& i) { s.opNoVariablesOfType(i); }},
    {0.7, {}, [](Session3& s, Instance& i) { s.opUnsupported(i); }},
    {1.5, {0, 2, 2, 0, 0, 0}, [](Session3& s, Instance& i) { s.opGetReal(i); }},
    {0.5, {}, [](Session3& s, Instance& i) { s.opGetInteger(i); }},
    {0.5, {}, [](Session3& s, Instance& i) { s.opGetBoolean(i); }},
    {0.4, {}, [](Session3& s, Instance& i) { s.opGetString(i); }},
    {1.0, {6, 4, 3, 0, 0, 0}, [](Session3& s, Instance& i) { s.opSetReal(i); }},
    {0.3, {1, 0, 0, 0, 0, 0}, [](Session3& s, Instance& i) { s.opSetInteger(i); }},
    {0.4, {1, 0, 0, 0, 0, 0}, [](Session3& s, Instance& i) { s.opSetBoolean(i); }},
    {0.4, {1.5, 0.5, 0, 0, 0, 0}, [](Session3& s, Instance& i) { s.opSetString(i); }},
    {1.0, {0, 0, 1.5, 0, 0, 0}, [](Session3& s, Instance& i) { s.opGetFMUstate(i); }},
    {0.8,
     {0, 0, 1.5, 3, 2, 2},
     [](Session3& s, Instance& i) { s.opSetFMUstate(i); },
     Needs::kStates},
    {0.5, {}, [](Session3& s, Instance& i) { s.opFreeFMUstate(i); }},
    {0.3, {}, [](Session3& s, Instance& i) { s.opSerializedSize(i); }, Needs::kStates},
    {0.6, {0, 0, 1, 0, 0, 0}, [](Session3& s, Instance& i) { s.opSerialize(i); }, Needs::kStates},
    {0.6, {0, 0, 1, 0, 0, 0}, [](Session3& s, Instance& i) { s.opDeSerialize(i); }, Needs::kBytes},
    {0.3, {0, 0, 1.5, 1, 0, 0}, [](Session3& s, Instance& i) { s.opStateRoundTrip(i); }},
    {0.3, {}, [](Session3& s, Instance&) { s.opInstantiateOdd(); }},
    {0.3, {}, [](Session3& s, Instance& i) { s.opSecondInstanceOrFree(i); }},
    {0.3, {}, [](Session3& s, Instance&) { s.opNullInstance(); }},
    {0.1, {}, [](Session3& s, Instance&) { s.opVersion(); }},
};

}  // namespace

bool runSequence3(const Context& context, std::uint64_t seed, Report& report) {
  Session3 s(context, report, seed);
  return runOperations(
      s, kOperations3, [](Session3& x) { x.opVersion(); }, report);
}

}  // namespace vh::fuzz
