// One sequence from its seed: instantiation (odd arguments first, sometimes), 5 to 60 calls
// drawn with weights that follow the oracle's state (so that sequences reach stepping and FMU
// states), then every state and instance freed.
#pragma once

#include <cstdint>

#include "session.hpp"

namespace vh::fuzz {

// Runs the sequence of `seed`; findings go to the report. Returns false after an fmi2Fatal
// (the instances are then left as they are: no call may be made).
bool runSequence(const Context& context, std::uint64_t seed, Report& report);

}  // namespace vh::fuzz
