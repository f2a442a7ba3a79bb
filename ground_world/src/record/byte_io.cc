#include "byte_io.h"

#include <limits>

namespace hexswarm::mcap {

void ByteWriter::String(const std::string& s) {
  U32(static_cast<std::uint32_t>(s.size()));
  out_->insert(out_->end(), s.begin(), s.end());
}

void ByteWriter::Bytes32(ByteView bytes) {
  U32(static_cast<std::uint32_t>(bytes.size));
  Raw(bytes);
}

void ByteWriter::StringMap(const KeyValues& map) {
  const std::size_t at = size();
  U32(0);
  for (const auto& [key, value] : map) {
    String(key);
    String(value);
  }
  const auto length = static_cast<std::uint32_t>(size() - at - 4);
  for (int i = 0; i < 4; ++i) (*out_)[at + i] = static_cast<std::uint8_t>(length >> (8 * i));
}

void ByteWriter::U16U64Map(const std::map<std::uint16_t, std::uint64_t>& map) {
  U32(static_cast<std::uint32_t>(map.size() * 10));
  for (const auto& [key, value] : map) {
    U16(key);
    U64(value);
  }
}

void ByteWriter::PatchU64(std::size_t at, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) (*out_)[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::uint64_t LoadLe(const std::uint8_t* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

void ByteReader::Fail(const std::string& what) const { throw McapError(offset(), record_, what); }

std::uint64_t ByteReader::Le(std::size_t n, const char* what) {
  if (left() < n) {
    Fail(std::string("record ends inside a ") + what + " (" + std::to_string(left()) +
         " bytes left)");
  }
  const std::uint64_t v = LoadLe(bytes_.data + pos_, n);
  pos_ += n;
  return v;
}

ByteView ByteReader::Take(std::size_t n, const char* field) {
  if (left() < n) {
    Fail(std::string("field '") + field + "' claims " + std::to_string(n) + " bytes but only " +
         std::to_string(left()) + " are left in the record");
  }
  ByteView v(bytes_.data + pos_, n);
  pos_ += n;
  return v;
}

std::string ByteReader::String(const char* field) {
  const std::uint32_t n = U32();
  const ByteView v = Take(n, field);
  return std::string(reinterpret_cast<const char*>(v.data), v.size);
}

ByteView ByteReader::Bytes32(const char* field) { return Take(U32(), field); }

ByteView ByteReader::Bytes64(const char* field) {
  const std::uint64_t n = U64();
  if (n > left()) Take(std::numeric_limits<std::size_t>::max(), field);  // throws
  return Take(static_cast<std::size_t>(n), field);
}

KeyValues ByteReader::StringMap(const char* field) {
  const ByteView bytes = Bytes32(field);
  ByteReader entries(bytes, offset() - bytes.size, record_);
  KeyValues map;
  while (entries.left() > 0) {
    std::string key = entries.String(field);
    std::string value = entries.String(field);
    if (!map.emplace(std::move(key), std::move(value)).second) {
      entries.Fail(std::string("duplicate key in map '") + field + "'");
    }
  }
  return map;
}

std::map<std::uint16_t, std::uint64_t> ByteReader::U16U64Map(const char* field) {
  const ByteView bytes = Bytes32(field);
  ByteReader entries(bytes, offset() - bytes.size, record_);
  if (bytes.size % 10 != 0) {
    entries.Fail(std::string("map '") + field + "' of " + std::to_string(bytes.size) +
                 " bytes is not a whole number of uint16/uint64 entries");
  }
  std::map<std::uint16_t, std::uint64_t> map;
  while (entries.left() > 0) {
    const std::uint16_t key = entries.U16();
    if (!map.emplace(key, entries.U64()).second) {
      entries.Fail(std::string("duplicate key ") + std::to_string(key) + " in map '" + field + "'");
    }
  }
  return map;
}

}  // namespace hexswarm::mcap
