// Our wire messages in the CDR form DDS sends them (XCDR1, little endian,
// the RTPS encapsulation header 0x00 0x01 0x00 0x00 first), written in plain
// C++ against the core's own structs, so that a recording of an in-process
// run holds exactly the bytes a DDS run carries. The layout follows
// idl/hexswarm.idl (all types @final); the tests compare it byte for byte
// with Fast DDS's and Cyclone DDS's serialization.
//
// MCAP channels of these messages use message encoding "cdr" and schema
// encoding "omgidl" with the IDL text (IdlText()) under the type names
// TypeName<T>() ("hexswarm::msg::MapDelta", ...).
#ifndef HEXSWARM_RECORD_CDR_H_
#define HEXSWARM_RECORD_CDR_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hexswarm/core/errors.h"
#include "hexswarm/core/messages.h"
#include "hexswarm/transport/world_link.h"

namespace hexswarm::cdr {

// The IDL bounds (MAX_CELLS_PER_DELTA, MAX_DRONES, MAX_TEXT_LENGTH).
inline constexpr std::size_t kMaxCellsPerDelta = 16384;
inline constexpr std::size_t kMaxDrones = 1024;
inline constexpr std::size_t kMaxTextLength = hexswarm::kMaxTextLength;

inline constexpr char kMessageEncoding[] = "cdr";
inline constexpr char kSchemaEncoding[] = "omgidl";

// Bytes that do not decode (bad input, exit code 2) or a message that cannot
// be encoded (over an IDL bound, exit code 1): says what and at which byte.
class CdrError : public Error {
 public:
  CdrError(std::size_t offset, const std::string& what, int exit_code = ExitCode::kBadInput)
      : Error("CDR: " + what + " at byte " + std::to_string(offset), exit_code), offset_(offset) {}
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

// Replaces *out with the serialized payload. A MoveReport travels as the IDL
// type Move.
void Encode(const MapDelta& m, std::vector<std::uint8_t>* out);
void Encode(const Intent& m, std::vector<std::uint8_t>* out);
void Encode(const Tick& m, std::vector<std::uint8_t>* out);
void Encode(const Observation& m, std::vector<std::uint8_t>* out);
void Encode(const MoveReport& m, std::vector<std::uint8_t>* out);
void Encode(const Heartbeat& m, std::vector<std::uint8_t>* out);

template <typename T>
std::vector<std::uint8_t> Encode(const T& m) {
  std::vector<std::uint8_t> out;
  Encode(m, &out);
  return out;
}

// Decodes a serialized payload (little or big endian encapsulation; up to 3
// bytes of trailing padding). Values are copied as they are, as the vendor
// adapters do; structure is checked (bounds, lengths, booleans 0 or 1,
// texts ended by their NUL).
template <typename T>
T Decode(const std::uint8_t* data, std::size_t size);
template <>
MapDelta Decode<MapDelta>(const std::uint8_t* data, std::size_t size);
template <>
Intent Decode<Intent>(const std::uint8_t* data, std::size_t size);
template <>
Tick Decode<Tick>(const std::uint8_t* data, std::size_t size);
template <>
Observation Decode<Observation>(const std::uint8_t* data, std::size_t size);
template <>
MoveReport Decode<MoveReport>(const std::uint8_t* data, std::size_t size);
template <>
Heartbeat Decode<Heartbeat>(const std::uint8_t* data, std::size_t size);

template <typename T>
T Decode(const std::vector<std::uint8_t>& bytes) {
  return Decode<T>(bytes.data(), bytes.size());
}

// The IDL type name of each message, e.g. "hexswarm::msg::MapDelta".
template <typename T>
const char* TypeName();
template <>
inline const char* TypeName<MapDelta>() {
  return "hexswarm::msg::MapDelta";
}
template <>
inline const char* TypeName<Intent>() {
  return "hexswarm::msg::Intent";
}
template <>
inline const char* TypeName<Tick>() {
  return "hexswarm::msg::Tick";
}
template <>
inline const char* TypeName<Observation>() {
  return "hexswarm::msg::Observation";
}
template <>
inline const char* TypeName<MoveReport>() {
  return "hexswarm::msg::Move";
}
template <>
inline const char* TypeName<Heartbeat>() {
  return "hexswarm::msg::Heartbeat";
}

// The text of idl/hexswarm.idl, compiled in: the `omgidl` schema data.
std::string_view IdlText();

}  // namespace hexswarm::cdr

#endif  // HEXSWARM_RECORD_CDR_H_
