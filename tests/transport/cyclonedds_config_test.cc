// cyclonedds.xml is accepted by Cyclone's own parser, which refuses unknown
// elements (Debian ships no Cyclone XSD). Creates domains: a `dds` test.
#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "test_support.h"
#include "transport/cyclonedds/cyclonedds_participant.h"

namespace hexswarm::cyclonedds {
namespace {

TEST(CycloneDdsConfig, RepositoryFileCreatesAParticipant) {
  const auto config = testing::FreshTestConfig();
  CycloneDdsParticipant p(config.qos.domains.control, VendorFile(config, "cyclonedds"));
  EXPECT_GT(p.get(), 0);
}

TEST(CycloneDdsConfig, UnknownElementAndMissingFileThrow) {
  const auto config = testing::FreshTestConfig();
  EXPECT_THROW(CycloneDdsParticipant(config.qos.domains.control, "/nonexistent.xml"),
               TransportError);
  EXPECT_THROW(CycloneDdsParticipant(config.qos.domains.long_range,
                                     testing::QosDir() + "/hexswarm_qos.yaml"),
               TransportError);
}

}  // namespace
}  // namespace hexswarm::cyclonedds
