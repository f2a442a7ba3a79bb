// Little-endian serialization of the MCAP primitives (integers, strings,
// byte strings, maps), bounded on the reading side: every length is checked
// against the bytes that are left before anything is allocated.
#ifndef HEXSWARM_RECORD_BYTE_IO_H_
#define HEXSWARM_RECORD_BYTE_IO_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "hexswarm/record/mcap_error.h"
#include "hexswarm/record/mcap_types.h"

namespace hexswarm::mcap {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>* out) : out_(out) {}
  void U8(std::uint8_t v) { out_->push_back(v); }
  void U16(std::uint16_t v) { Le(v, 2); }
  void U32(std::uint32_t v) { Le(v, 4); }
  void U64(std::uint64_t v) { Le(v, 8); }
  void Raw(ByteView bytes) { out_->insert(out_->end(), bytes.data, bytes.data + bytes.size); }
  void String(const std::string& s);  // uint32 length + bytes
  void Bytes32(ByteView bytes);       // uint32 length + bytes
  void StringMap(const KeyValues& map);
  void U16U64Map(const std::map<std::uint16_t, std::uint64_t>& map);
  // Overwrites 8 bytes at `at` (a length written before its content).
  void PatchU64(std::size_t at, std::uint64_t v);
  std::size_t size() const { return out_->size(); }

 private:
  void Le(std::uint64_t v, int bytes) {
    std::uint8_t b[8];
    for (int i = 0; i < bytes; ++i) b[i] = static_cast<std::uint8_t>(v >> (8 * i));
    out_->insert(out_->end(), b, b + bytes);
  }
  std::vector<std::uint8_t>* out_;
};

// Reads one record's content. `base` is the file offset of bytes.data[0] and
// `record` the record's name, both for the errors it raises.
class ByteReader {
 public:
  ByteReader(ByteView bytes, std::uint64_t base, std::string record)
      : bytes_(bytes), base_(base), record_(std::move(record)) {}

  std::uint8_t U8() { return static_cast<std::uint8_t>(Le(1, "uint8")); }
  std::uint16_t U16() { return static_cast<std::uint16_t>(Le(2, "uint16")); }
  std::uint32_t U32() { return static_cast<std::uint32_t>(Le(4, "uint32")); }
  std::uint64_t U64() { return Le(8, "uint64"); }
  std::string String(const char* field);
  ByteView Bytes32(const char* field);
  ByteView Bytes64(const char* field);
  ByteView Take(std::size_t n, const char* field);
  ByteView Rest() { return Take(left(), "data"); }
  KeyValues StringMap(const char* field);
  std::map<std::uint16_t, std::uint64_t> U16U64Map(const char* field);

  std::size_t left() const { return bytes_.size - pos_; }
  std::size_t pos() const { return pos_; }
  std::uint64_t offset() const { return base_ + pos_; }
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  std::uint64_t Le(std::size_t n, const char* what);
  ByteView bytes_;
  std::size_t pos_ = 0;
  std::uint64_t base_;
  std::string record_;
};

// Reads a little-endian integer of `n` bytes at `p` (no bounds check).
std::uint64_t LoadLe(const std::uint8_t* p, std::size_t n);

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_BYTE_IO_H_
