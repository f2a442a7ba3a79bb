// XCDR1 primitives: alignment to the primitive's size (8 for 64-bit values),
// counted from the end of the 4-byte encapsulation header.
#ifndef HEXSWARM_RECORD_CDR_STREAM_H_
#define HEXSWARM_RECORD_CDR_STREAM_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hexswarm/record/cdr.h"

namespace hexswarm::cdr {

inline constexpr std::size_t kEncapsulation = 4;

class CdrWriter {
 public:
  // Writes the CDR_LE encapsulation header.
  explicit CdrWriter(std::vector<std::uint8_t>* out);
  void U8(std::uint8_t v) { out_->push_back(v); }
  void U32(std::uint32_t v) { Put(v, 4); }
  void I32(std::int32_t v) { Put(static_cast<std::uint32_t>(v), 4); }
  void U64(std::uint64_t v) { Put(v, 8); }

 private:
  void Put(std::uint64_t v, std::size_t n);
  std::vector<std::uint8_t>* out_;
};

class CdrReader {
 public:
  // Reads the encapsulation header; throws CdrError.
  CdrReader(const std::uint8_t* data, std::size_t size);
  std::uint8_t U8() { return static_cast<std::uint8_t>(Get(1)); }
  bool Bool();
  std::uint32_t U32() { return static_cast<std::uint32_t>(Get(4)); }
  std::int32_t I32() { return static_cast<std::int32_t>(U32()); }
  std::uint64_t U64() { return Get(8); }
  // A sequence length: at most `bound`, and `element_size` bytes each must fit
  // in what is left (checked before anything is allocated).
  std::uint32_t SequenceLength(std::size_t bound, std::size_t element_size, const char* what);
  // Only alignment padding may follow the last field.
  void Finish() const;

 private:
  std::uint64_t Get(std::size_t n);
  void Align(std::size_t n);
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = kEncapsulation;
  bool big_endian_ = false;
};

}  // namespace hexswarm::cdr

#endif  // HEXSWARM_RECORD_CDR_STREAM_H_
