#include "serialization/snapshot_archive.hpp"

#include <cstring>
#include <limits>

namespace vh {
namespace {

constexpr char kMagic[8] = {'V', 'H', 'S', 'N', 'A', 'P', 'S', 'H'};
enum Kind : std::uint8_t { kFloat64 = 1, kInt64 = 2, kBytes = 3 };

const char* kindName(std::uint8_t kind) {
  switch (kind) {
    case kFloat64:
      return "float64";
    case kInt64:
      return "int64";
    case kBytes:
      return "bytes";
  }
  return "unknown";
}

void putUnsigned(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

}  // namespace

// Bytes go in one at a time: GCC 12 reports a false -Wstringop-overflow on vector::insert here.
SnapshotWriter::SnapshotWriter() {
  for (char c : kMagic) bytes_.push_back(static_cast<std::uint8_t>(c));
  putUnsigned(bytes_, kSnapshotFormatVersion, 4);
}

void SnapshotWriter::writeHeader(const char* name, std::uint8_t kind, std::size_t count) {
  const std::size_t length = std::strlen(name);
  if (length > std::numeric_limits<std::uint16_t>::max() ||
      count > std::numeric_limits<std::uint32_t>::max())
    throw SnapshotError(std::string("snapshot field '") + name + "' is too large");
  putUnsigned(bytes_, length, 2);
  for (std::size_t i = 0; i < length; ++i) bytes_.push_back(static_cast<std::uint8_t>(name[i]));
  bytes_.push_back(kind);
  putUnsigned(bytes_, count, 4);
}

void SnapshotWriter::writeDoubles(const char* name, const double* values, std::size_t count) {
  writeHeader(name, kFloat64, count);
  for (std::size_t i = 0; i < count; ++i) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &values[i], sizeof(bits));  // the IEEE 754 bits, exact
    putUnsigned(bytes_, bits, 8);
  }
}

void SnapshotWriter::writeIntegers(const char* name, const std::int64_t* values,
                                   std::size_t count) {
  writeHeader(name, kInt64, count);
  for (std::size_t i = 0; i < count; ++i)
    putUnsigned(bytes_, static_cast<std::uint64_t>(values[i]), 8);
}

void SnapshotWriter::operator()(const char* name, const std::string& value) {
  writeHeader(name, kBytes, value.size());
  for (char c : value) bytes_.push_back(static_cast<std::uint8_t>(c));
}

SnapshotReader::SnapshotReader(const std::uint8_t* data, std::size_t size)
    : data_(data), size_(size) {
  need(sizeof(kMagic) + 4, "the header");
  if (std::memcmp(data_, kMagic, sizeof(kMagic)) != 0)
    throw SnapshotError("not a VirtualHuman state: the first 8 bytes are not \"VHSNAPSH\"");
  at_ = sizeof(kMagic);
  const std::uint64_t version = readUnsigned(4);
  if (version != kSnapshotFormatVersion)
    throw SnapshotError("state format version " + std::to_string(version) +
                        ", this FMU reads version " + std::to_string(kSnapshotFormatVersion));
}

void SnapshotReader::need(std::size_t bytes, const char* what) const {
  if (size_ - at_ < bytes)
    throw SnapshotError(std::string("the state is truncated: ") + what + " needs " +
                        std::to_string(bytes) + " bytes at offset " + std::to_string(at_) + " of " +
                        std::to_string(size_));
}

std::uint64_t SnapshotReader::readUnsigned(int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i) value |= std::uint64_t{data_[at_ + i]} << (8 * i);
  at_ += bytes;
  return value;
}

std::size_t SnapshotReader::readHeader(const char* name, std::uint8_t kind) {
  need(2, name);
  const std::size_t length = readUnsigned(2);
  need(length + 5, name);
  const std::string found(reinterpret_cast<const char*>(data_ + at_), length);
  at_ += length;
  if (found != name)
    throw SnapshotError("the state has field '" + found + "' where '" + name + "' was expected");
  const std::uint8_t found_kind = data_[at_++];
  if (found_kind != kind)
    throw SnapshotError(std::string("field '") + name + "' holds " + kindName(found_kind) +
                        ", expected " + kindName(kind));
  return readUnsigned(4);
}

void SnapshotReader::readDoubles(const char* name, double* values, std::size_t count) {
  const std::size_t found = readHeader(name, kFloat64);
  if (found != count)
    throw SnapshotError(std::string("field '") + name + "' has " + std::to_string(found) +
                        " values, this instance has " + std::to_string(count));
  need(8 * count, name);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint64_t bits = readUnsigned(8);
    std::memcpy(&values[i], &bits, sizeof(bits));
  }
}

void SnapshotReader::readIntegers(const char* name, std::int64_t* values, std::size_t count) {
  const std::size_t found = readHeader(name, kInt64);
  if (found != count)
    throw SnapshotError(std::string("field '") + name + "' has " + std::to_string(found) +
                        " values, this instance has " + std::to_string(count));
  need(8 * count, name);
  for (std::size_t i = 0; i < count; ++i) values[i] = static_cast<std::int64_t>(readUnsigned(8));
}

void SnapshotReader::operator()(const char* name, long long& value) {
  std::int64_t v = 0;
  readIntegers(name, &v, 1);
  value = v;
}

void SnapshotReader::operator()(const char* name, long& value) {
  long long v = 0;
  operator()(name, v);
  value = static_cast<long>(v);
}

void SnapshotReader::operator()(const char* name, int& value) {
  long long v = 0;
  operator()(name, v);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw SnapshotError(std::string("field '") + name + "' is out of range: " + std::to_string(v));
  value = static_cast<int>(v);
}

void SnapshotReader::operator()(const char* name, bool& value) {
  long long v = 0;
  operator()(name, v);
  if (v != 0 && v != 1)
    throw SnapshotError(std::string("field '") + name + "' is not a Boolean: " + std::to_string(v));
  value = v == 1;
}

void SnapshotReader::operator()(const char* name, std::string& value) {
  const std::size_t count = readHeader(name, kBytes);
  need(count, name);
  value.assign(reinterpret_cast<const char*>(data_ + at_), count);
  at_ += count;
}

void SnapshotReader::expectEnd() const {
  if (at_ != size_)
    throw SnapshotError("the state has " + std::to_string(size_ - at_) +
                        " bytes after its last expected field");
}

}  // namespace vh
