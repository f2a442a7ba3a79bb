#include "transport/fastdds/fastdds_error.h"

#include "hexswarm/core/errors.h"

namespace hexswarm::fastdds {
namespace {

const char* ReturnCodeName(std::uint32_t code) {
  static constexpr const char* kNames[] = {
      "RETCODE_OK",          "RETCODE_ERROR",           "RETCODE_UNSUPPORTED",
      "RETCODE_BAD_PARAMETER", "RETCODE_PRECONDITION_NOT_MET", "RETCODE_OUT_OF_RESOURCES",
      "RETCODE_NOT_ENABLED", "RETCODE_IMMUTABLE_POLICY", "RETCODE_INCONSISTENT_POLICY",
      "RETCODE_ALREADY_DELETED", "RETCODE_TIMEOUT",      "RETCODE_NO_DATA",
      "RETCODE_ILLEGAL_OPERATION", "RETCODE_NOT_ALLOWED_BY_SECURITY"};
  return code < sizeof(kNames) / sizeof(kNames[0]) ? kNames[code] : "unknown return code";
}

}  // namespace

void ThrowFastDdsError(const std::string& what, const std::string& detail) {
  throw TransportError("fastdds: " + what + ": " + detail);
}

void Check(eprosima::fastrtps::types::ReturnCode_t rc, const std::string& what) {
  if (rc == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return;
  ThrowFastDdsError(what, std::string(ReturnCodeName(rc())) + " (" + std::to_string(rc()) + ")");
}

}  // namespace hexswarm::fastdds
