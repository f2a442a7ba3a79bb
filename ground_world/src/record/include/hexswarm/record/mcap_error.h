// The one error an MCAP file raises: what was wrong and where. Every refusal
// of the reader (a truncated, corrupt or foreign file: bad input, exit code 2)
// and every failure of the writer (a full disk, a compression error, an
// unknown id: exit code 1) is a McapError.
#ifndef HEXSWARM_RECORD_MCAP_ERROR_H_
#define HEXSWARM_RECORD_MCAP_ERROR_H_

#include <cstdint>
#include <string>

#include "hexswarm/core/errors.h"

namespace hexswarm::mcap {

class McapError : public Error {
 public:
  // `offset`: the byte offset in the file of what was wrong; `record`: the
  // name of the record being read ("" when none, e.g. the leading magic).
  McapError(std::uint64_t offset, std::string record, const std::string& what,
            int exit_code = ExitCode::kBadInput)
      : Error(Describe(offset, record, what), exit_code),
        offset_(offset),
        record_(std::move(record)),
        detail_(what) {}

  std::uint64_t offset() const { return offset_; }
  const std::string& record() const { return record_; }
  // What was wrong, without the place.
  const std::string& detail() const { return detail_; }

 private:
  static std::string Describe(std::uint64_t offset, const std::string& record,
                              const std::string& what) {
    std::string s = "MCAP: " + what + " at byte " + std::to_string(offset);
    if (!record.empty()) s += " (in " + record + " record)";
    return s;
  }

  std::uint64_t offset_;
  std::string record_;
  std::string detail_;
};

}  // namespace hexswarm::mcap

#endif  // HEXSWARM_RECORD_MCAP_ERROR_H_
