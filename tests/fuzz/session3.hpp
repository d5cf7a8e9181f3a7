// The FMI 3.0 session: the FMI 2.0 session's operations and checks (session.hpp) through FMI
// 3.0's functions, and the operations only FMI 3.0 has: fmi3InstantiateCoSimulation's
// arguments, fmi3EnterInitializationMode with the experiment, fmi3DoStep's out arguments, the
// types without variables and the functions of the interfaces this FMU does not provide.
#pragma once

#include <string>

#include "session.hpp"

namespace vh::fuzz {

class Session3 : public Session {
 public:
  Session3(const Context& context, Report& report, std::uint64_t seed);
  ~Session3() override;  // finish(), through FMI 3.0's functions

  void opInstantiateValid(const std::string& label);
  void opInstantiateOdd();  // arguments that are refused, or odd ones that may be accepted
  void opNullInstance();    // a function with instance = NULL
  void opVersion();
  // ops3_lifecycle.cpp
  void opEnterInitializationMode(Instance& i);  // with the experiment's arguments
  void opDoStep(Instance& i);                   // and its out arguments
  void opNoVariablesOfType(Instance& i);        // fmi3GetFloat32, fmi3SetBinary, ...
  void opUnsupported(Instance& i);              // events, clocks, model exchange, derivatives

 private:
  Fn as(Fn fmi2) const override;
  void instantiateValid(const std::string& label) override { opInstantiateValid(label); }
  fmi2Status callSetDebugLogging(Instance& i, bool on, size_t n,
                                 const fmi2String categories[]) override;
  fmi2Status callExitInitializationMode(Instance& i) override;
  fmi2Status callTerminate(Instance& i) override;
  fmi2Status callReset(Instance& i) override;
  fmi2Status callGetState(Instance& i, fmi2FMUstate* state) override;
  fmi2Status callSetState(Instance& i, fmi2FMUstate state) override;
  fmi2Status callFreeState(Instance& i, fmi2FMUstate* state) override;
  fmi2Status callStateSize(Instance& i, fmi2FMUstate state, size_t* size) override;
  fmi2Status callSerialize(Instance& i, fmi2FMUstate state, fmi2Byte bytes[], size_t size) override;
  fmi2Status callDeserialize(Instance& i, const fmi2Byte bytes[], size_t size,
                             fmi2FMUstate* state) override;
  void callFreeInstance(void* c) override;
  fmi2Status callGetReal(Instance& i, const fmi2ValueReference vr[], size_t n, double values[],
                         size_t n_values) override;
  fmi2Status callGetInteger(Instance& i, const fmi2ValueReference vr[], size_t n, int values[],
                            size_t n_values) override;
  fmi2Status callGetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n, int values[],
                            size_t n_values) override;
  fmi2Status callGetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                           fmi2String values[], size_t n_values) override;
  fmi2Status callSetReal(Instance& i, const fmi2ValueReference vr[], size_t n,
                         const double values[], size_t n_values) override;
  fmi2Status callSetInteger(Instance& i, const fmi2ValueReference vr[], size_t n,
                            const int values[], size_t n_values) override;
  fmi2Status callSetBoolean(Instance& i, const fmi2ValueReference vr[], size_t n,
                            const int values[], size_t n_values) override;
  fmi2Status callSetString(Instance& i, const fmi2ValueReference vr[], size_t n,
                           const fmi2String values[], size_t n_values) override;
  // Every Float64 output (arrays whole) and the time: FMI 3.0 has no status queries.
  Fingerprint fingerprint(Instance& i) override;
  bool timeAfterDamagedState(Instance& i, double& t) override;
  // The FMU's time, read as the independent variable; false if it cannot be read.
  bool readTime(Instance& i, double& t, const std::string& why);

  std::size_t output_values_ = 0;   // the values the Float64 outputs hold
  fmi3ValueReference time_vr_ = 0;  // the independent variable
  bool has_time_ = false;
};

// Runs the FMI 3.0 sequence of `seed` (sequence3.cpp); as runSequence.
bool runSequence3(const Context& context, std::uint64_t seed, Report& report);

}  // namespace vh::fuzz
