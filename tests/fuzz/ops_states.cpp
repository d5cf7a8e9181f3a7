// FMU states: get (new or overwriting one this instance returned), set (and then the outputs
// must be those of the saved instant, bit for bit), free (also a NULL state), the serialized
// size, serialize (buffers too small, too large, NULL) and deserialize intact bytes, or bytes
// truncated, bit-flipped, overwritten, extended, or random.
#include <cstdint>
#include <cstring>

#include "session.hpp"
#include "values.hpp"

namespace vh::fuzz {

namespace {

constexpr std::size_t kMostStates = 4, kMostBytes = 4;
constexpr std::size_t kTrailer = 8;

std::uint64_t fnv1a(const fmi2Byte* bytes, std::size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i)
    h = (h ^ static_cast<std::uint8_t>(bytes[i])) * 1099511628211ull;
  return h;
}

// Whether the last 8 bytes are the FNV-1a hash of the others, little-endian.
bool hasFnvTrailer(const std::vector<fmi2Byte>& bytes) {
  if (bytes.size() <= kTrailer) return false;
  const std::size_t body = bytes.size() - kTrailer;
  const std::uint64_t h = fnv1a(bytes.data(), body);
  for (std::size_t k = 0; k < kTrailer; ++k)
    if (static_cast<std::uint8_t>(bytes[body + k]) != ((h >> (8 * k)) & 0xff)) return false;
  return true;
}

void appendFnvTrailer(std::vector<fmi2Byte>& bytes) {
  const std::uint64_t h = fnv1a(bytes.data(), bytes.size());
  for (std::size_t k = 0; k < kTrailer; ++k)
    bytes.push_back(static_cast<fmi2Byte>((h >> (8 * k)) & 0xff));
}

}  // namespace

void Session::opGetFMUstate(Instance& i) {
  const double r = prng_.unit();
  const bool null_pointer = r < 0.06;
  const bool overwrite =
      !null_pointer && !i.states.empty() && (r < 0.2 || i.states.size() >= kMostStates);
  const std::size_t which = overwrite ? prng_.below(i.states.size()) : 0;
  fmi2FMUstate state = overwrite ? i.states[which].state : nullptr;
  const long before = i.sink->messages;
  calling(as(Fn::kGetFMUstate));
  const fmi2Status s = callGetState(i, null_pointer ? nullptr : &state);
  const std::string call = named(Fn::kGetFMUstate) + std::string("(") +
                           (null_pointer ? "NULL"
                            : overwrite  ? "&saved"
                                         : "&(NULL)") +
                           ")";
  check(&i, as(Fn::kGetFMUstate), call, s, null_pointer ? bit(fmi2Error) : bit(fmi2OK),
        null_pointer ? "NULL argument" : "allowed in every state", before);
  if (s != fmi2OK || null_pointer) return;
  if (state == nullptr) {
    mismatch(&i, as(Fn::kGetFMUstate), "fmi2OK and a NULL state", call);
    return;
  }
  StateRecord record;
  record.state = state;
  record.known = i.m.known;
  record.snapshot = i.m;
  record.error_log_on = i.error_log_on;
  record.warning_log_on = i.warning_log_on;
  record.fingerprint = fingerprint(i);
  if (overwrite)
    i.states[which] = std::move(record);
  else
    i.states.push_back(std::move(record));
}

void Session::opSetFMUstate(Instance& i, bool latest) {
  if (i.states.empty() || (!latest && prng_.chance(0.04))) {
    const long before = i.sink->messages;
    calling(as(Fn::kSetFMUstate));
    const fmi2Status s = callSetState(i, nullptr);
    check(&i, as(Fn::kSetFMUstate), named(Fn::kSetFMUstate) + "(NULL)", s, bit(fmi2Error),
          "NULL state", before);
    return;
  }
  const StateRecord& record = latest ? i.states.back() : i.states[prng_.below(i.states.size())];
  const InstanceModel& saved = record.snapshot;
  // A state saved before initialization builds its simulation when restored: it may be refused
  // if the body may not build.
  const bool may_refuse =
      !record.known || (saved.body_uncertain && (saved.phase == Phase::kInstantiated ||
                                                 saved.phase == Phase::kInitialization));
  const std::string call = named(Fn::kSetFMUstate) + std::string("(") +
                           (record.known ? "a saved state" : "a damaged state") + ", saved in " +
                           phaseName(saved.phase) + " at t = " + formatReal(saved.time) + ")";
  const long before = i.sink->messages;
  calling(as(Fn::kSetFMUstate), call);
  const fmi2Status s = callSetState(i, record.state);
  check(&i, as(Fn::kSetFMUstate), call, s, may_refuse ? bit(fmi2OK) | bit(fmi2Error) : bit(fmi2OK),
        record.known ? "a state of this instance" : "damaged bytes", before);
  // Refused as it may be: if the FMU moved nonetheless, the next mismatch says after what.
  if (s == fmi2Error && may_refuse) i.suspect = "a refused fmi2SetFMUstate";
  if (s != fmi2OK) return;
  if (!record.known) {
    i.m.known = false;
    i.logging_known = false;
    double t = 0.0;  // carry on from wherever the damaged state put the instance
    if (timeAfterDamagedState(i, t)) i.m.time = t;
    return;
  }
  i.m = saved;
  if (record.error_log_on != i.error_log_on || record.warning_log_on != i.warning_log_on)
    i.logging_known = false;  // a state may or may not hold the logging switches
  const Fingerprint expected = record.fingerprint;
  compareFingerprint(i, expected, call);
}

void Session::opFreeFMUstate(Instance& i) {
  const double r = prng_.unit();
  if (r < 0.6 && !i.states.empty()) {
    const std::size_t which = prng_.below(i.states.size());
    fmi2FMUstate state = i.states[which].state;
    const long before = i.sink->messages;
    calling(as(Fn::kFreeFMUstate));
    const fmi2Status s = callFreeState(i, &state);
    check(&i, as(Fn::kFreeFMUstate), named(Fn::kFreeFMUstate) + "(&saved)", s, bit(fmi2OK),
          "a state of this instance", before);
    if (s != fmi2OK) return;  // still allocated: kept, freed at the end
    if (state != nullptr)
      mismatch(&i, as(Fn::kFreeFMUstate), "the state pointer is not set to NULL",
               named(Fn::kFreeFMUstate) + "(&saved)");
    i.states.erase(i.states.begin() + static_cast<long>(which));
    return;
  }
  // The standard: "If a null pointer is provided, the call is ignored." A NULL state is
  // ignored (a second free of a freed state is this: the first set it to NULL); a NULL pointer
  // to a state is refused or ignored.
  const bool null_pointer = r > 0.85;
  fmi2FMUstate state = nullptr;
  const long before = i.sink->messages;
  calling(as(Fn::kFreeFMUstate));
  const fmi2Status s = callFreeState(i, null_pointer ? nullptr : &state);
  check(&i, as(Fn::kFreeFMUstate),
        null_pointer ? named(Fn::kFreeFMUstate) + "(NULL)"
                     : named(Fn::kFreeFMUstate) + "(&(NULL state))",
        s, null_pointer ? bit(fmi2OK) | bit(fmi2Error) : bit(fmi2OK), "a null pointer is ignored",
        before);
}

void Session::opSerializedSize(Instance& i) {
  const bool null_state = i.states.empty() || prng_.chance(0.05);
  const bool null_size = prng_.chance(0.05);
  size_t size = 0;
  fmi2FMUstate state = null_state ? nullptr : i.states[prng_.below(i.states.size())].state;
  const long before = i.sink->messages;
  calling(as(Fn::kSerializedFMUstateSize));
  const fmi2Status s = callStateSize(i, state, null_size ? nullptr : &size);
  const std::string call = named(Fn::kSerializedFMUstateSize) + std::string("(") +
                           (null_state ? "NULL" : "saved") + (null_size ? ", NULL)" : ", &size)");
  check(&i, as(Fn::kSerializedFMUstateSize), call, s,
        null_state || null_size ? bit(fmi2Error) : bit(fmi2OK),
        null_state || null_size ? "NULL argument" : "a state of this instance", before);
  if (s == fmi2OK && !null_size && (size == 0 || size > (1u << 30)))
    mismatch(&i, as(Fn::kSerializedFMUstateSize), "an implausible size",
             call + " = " + std::to_string(size));
}

void Session::opSerialize(Instance& i) {
  if (i.states.empty()) {
    std::vector<fmi2Byte> buffer(16);
    const long before = i.sink->messages;
    calling(as(Fn::kSerializeFMUstate));
    const fmi2Status s = callSerialize(i, nullptr, buffer.data(), buffer.size());
    check(&i, as(Fn::kSerializeFMUstate), named(Fn::kSerializeFMUstate) + "(NULL, buffer, 16)", s,
          bit(fmi2Error), "NULL state", before);
    return;
  }
  const StateRecord& record = i.states[prng_.below(i.states.size())];
  size_t size = 0;
  long before = i.sink->messages;
  calling(as(Fn::kSerializedFMUstateSize));
  fmi2Status s = callStateSize(i, record.state, &size);
  check(&i, as(Fn::kSerializedFMUstateSize), named(Fn::kSerializedFMUstateSize) + "(saved, &size)",
        s, bit(fmi2OK), "a state of this instance", before);
  if (s != fmi2OK || size == 0 || size > (1u << 30)) return;
  const double r = prng_.unit();
  std::size_t given = size;
  bool null_buffer = false;
  if (r < 0.08)
    given = size + 1 + prng_.below(100);
  else if (r < 0.18)
    given = prng_.pick(std::vector<std::size_t>{size - 1, size / 2, 0});
  else if (r < 0.22)
    null_buffer = true;
  std::vector<fmi2Byte> buffer(std::max<std::size_t>(given, 1), 0x55);
  const bool valid = !null_buffer && given >= size;
  before = i.sink->messages;
  calling(as(Fn::kSerializeFMUstate));
  s = callSerialize(i, record.state, null_buffer ? nullptr : buffer.data(), given);
  const std::string call = named(Fn::kSerializeFMUstate) + "(saved, " +
                           std::string(null_buffer ? "NULL" : "buffer") + ", " +
                           std::to_string(given) + " of " + std::to_string(size) + " bytes)";
  check(&i, as(Fn::kSerializeFMUstate), call, s, valid ? bit(fmi2OK) : bit(fmi2Error),
        valid         ? "buffer large enough"
        : null_buffer ? "NULL buffer"
                      : "buffer too small",
        before);
  if (s != fmi2OK || !valid) return;
  BytesRecord bytes;
  bytes.bytes.assign(buffer.begin(), buffer.begin() + static_cast<long>(size));
  bytes.known = record.known;
  bytes.snapshot = record.snapshot;
  bytes.fingerprint = record.fingerprint;
  bytes.error_log_on = record.error_log_on;
  bytes.warning_log_on = record.warning_log_on;
  if (bytes_.size() >= kMostBytes) bytes_.erase(bytes_.begin());
  bytes_.push_back(std::move(bytes));
}

void Session::opDeSerialize(Instance& i, bool latest) {
  const BytesRecord* source = latest && !bytes_.empty()             ? &bytes_.back()
                              : bytes_.empty() || prng_.chance(0.1) ? nullptr
                                                                    : &prng_.pick(bytes_);
  std::vector<fmi2Byte> data;
  std::string damage = "intact";
  if (source != nullptr) data = source->bytes;
  // The latest bytes go on to fmi2SetFMUstate: never NULL, and damaged half the time.
  const double r = latest ? prng_.uniform(0.05, 0.95) : prng_.unit();
  if (source == nullptr || r < 0.04) {
    data.resize(prng_.below(2048));
    for (fmi2Byte& b : data) b = static_cast<fmi2Byte>(prng_.below(256));
    damage = "random";
  } else if (r < 0.50) {
    // intact
  } else if (r < 0.62) {
    data.resize(prng_.below(data.size()));
    damage = "truncated";
  } else if (r < 0.80) {
    const int flips = static_cast<int>(prng_.between(1, 8));
    for (int k = 0; k < flips; ++k)
      data[prng_.below(data.size())] ^= static_cast<fmi2Byte>(1 << prng_.below(8));
    damage = "bit-flipped";
  } else if (r < 0.86) {
    const std::size_t at = prng_.below(data.size());
    for (std::size_t k = at; k < data.size() && k < at + 1 + prng_.below(64); ++k)
      data[k] = static_cast<fmi2Byte>(prng_.below(256));
    damage = "overwritten";
  } else if (r < 0.92) {
    for (long k = prng_.between(1, 64); k > 0; --k)
      data.push_back(static_cast<fmi2Byte>(prng_.below(256)));
    damage = "extended";
  } else if (r < 0.96) {
    data.clear();
    damage = "empty";
  } else {
    damage = "NULL";
  }
  // States sealed with a checksum (the FMU's are: a trailing 64-bit FNV-1a of the rest) are
  // damaged inside the seal too: then the checks behind it, not the checksum, must refuse.
  if (source != nullptr && damage != "intact" && damage != "NULL" && damage != "empty" &&
      hasFnvTrailer(source->bytes) && data.size() > kTrailer && prng_.chance(0.5)) {
    data.resize(data.size() - kTrailer);
    appendFnvTrailer(data);
    damage += " and resealed";
  }
  const bool null_bytes = damage == "NULL";
  const bool intact = damage == "intact";
  const double t = prng_.unit();
  const bool null_pointer = !latest && t < 0.04;
  const bool overwrite = !null_pointer && !i.states.empty() &&
                         ((!latest && t < 0.18) || i.states.size() >= kMostStates);
  const std::size_t which = !overwrite ? 0
                            : latest   ? i.states.size() - 1
                                       : prng_.below(i.states.size());
  fmi2FMUstate state = overwrite ? i.states[which].state : nullptr;
  const fmi2FMUstate before_state = state;
  fmi2Byte one = 0;
  const long before = i.sink->messages;
  calling(as(Fn::kDeSerializeFMUstate));
  const fmi2Status s =
      callDeserialize(i,
                      null_bytes     ? nullptr
                      : data.empty() ? &one
                                     : data.data(),
                      null_bytes ? 16 : data.size(), null_pointer ? nullptr : &state);
  const std::string call = named(Fn::kDeSerializeFMUstate) + "(" + damage + " bytes, " +
                           std::to_string(null_bytes ? 16 : data.size()) + ", " +
                           (null_pointer ? "NULL"
                            : overwrite  ? "&saved"
                                         : "&(NULL)") +
                           ")";
  unsigned expected = intact && source->known ? bit(fmi2OK) : bit(fmi2OK) | bit(fmi2Error);
  std::string rule = intact ? "intact bytes" : "damaged bytes";
  if (null_bytes || null_pointer) expected = bit(fmi2Error), rule = "NULL argument";
  check(&i, as(Fn::kDeSerializeFMUstate), call, s, expected, rule, before);
  if (null_pointer) return;
  if (s != fmi2OK) {
    if (state != before_state) {
      mismatch(&i, as(Fn::kDeSerializeFMUstate), "refused, but the state pointer changed", call);
      if (state != nullptr && !overwrite) {  // keep it, so that it is freed
        StateRecord record;
        record.state = state;
        record.known = false;
        i.states.push_back(std::move(record));
      }
    }
    return;
  }
  if (state == nullptr) {
    mismatch(&i, as(Fn::kDeSerializeFMUstate), "fmi2OK and a NULL state", call);
    return;
  }
  StateRecord record;
  record.state = state;
  record.known = intact && source != nullptr && source->known;
  if (source != nullptr) {
    record.snapshot = source->snapshot;
    record.fingerprint = source->fingerprint;
    record.error_log_on = source->error_log_on;
    record.warning_log_on = source->warning_log_on;
  }
  if (overwrite)
    i.states[which] = std::move(record);
  else
    i.states.push_back(std::move(record));
}

void Session::opStateRoundTrip(Instance& i) {
  if (i.states.empty()) opGetFMUstate(i);
  if (i.states.empty()) return;
  const std::size_t bytes_before = bytes_.size();
  const fmi2Byte* last_before = bytes_.empty() ? nullptr : bytes_.back().bytes.data();
  opSerialize(i);
  const bool serialized = bytes_.size() != bytes_before ||
                          (!bytes_.empty() && bytes_.back().bytes.data() != last_before);
  if (!serialized) return;
  // Into the other instance sometimes: a state travels as bytes.
  Instance& into = instances_.size() > 1 && prng_.chance(0.3)
                       ? *instances_[instances_[0].get() == &i ? 1 : 0]
                       : i;
  const std::size_t states_before = into.states.size();
  const fmi2FMUstate last_state = into.states.empty() ? nullptr : into.states.back().state;
  opDeSerialize(into, true);
  const bool deserialized = into.states.size() != states_before ||
                            (!into.states.empty() && into.states.back().state != last_state);
  if (deserialized) opSetFMUstate(into, true);
}

}  // namespace vh::fuzz
