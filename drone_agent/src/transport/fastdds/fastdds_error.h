// The one seam where Fast DDS failures become hexswarm::TransportError.
#ifndef HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_ERROR_H_
#define HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_ERROR_H_

#include <string>

#include <fastrtps/types/TypesBase.h>

namespace hexswarm::fastdds {

// Throws TransportError("fastdds: <what>: <detail>").
[[noreturn]] void ThrowFastDdsError(const std::string& what, const std::string& detail);

// A return code other than RETCODE_OK throws, naming the code.
void Check(eprosima::fastrtps::types::ReturnCode_t rc, const std::string& what);

// A factory that returned null (entity not created) throws.
template <typename T>
T* CheckCreated(T* entity, const std::string& what) {
  if (entity == nullptr) ThrowFastDdsError(what, "the entity could not be created");
  return entity;
}

}  // namespace hexswarm::fastdds

#endif  // HEXSWARM_TRANSPORT_FASTDDS_FASTDDS_ERROR_H_
