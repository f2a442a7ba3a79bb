// How a DDS run is named: ROS_DOMAIN_ID places the swarm's three domains when
// no --domain-base does, and a bad value is refused naming the variable.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/node/run_config.h"

namespace hexswarm {
namespace {

TEST(RunConfig, RosDomainIdPlacesTheDomainsWhenNoDomainBaseIsGiven) {
  ASSERT_EQ(unsetenv(kRosDomainIdEnvVar), 0);
  EXPECT_EQ(ResolveDomainBase(-1), -1) << "nothing given: the caller's default";
  EXPECT_EQ(ResolveDomainBase(30), 30);
  ASSERT_EQ(setenv(kRosDomainIdEnvVar, "5", 1), 0);
  EXPECT_EQ(ResolveDomainBase(-1), 15);
  EXPECT_EQ(ResolveDomainBase(30), 30) << "--domain-base wins";
  ASSERT_EQ(setenv(kRosDomainIdEnvVar, "0", 1), 0);
  EXPECT_EQ(ResolveDomainBase(-1), 0);
  ASSERT_EQ(setenv(kRosDomainIdEnvVar, "75", 1), 0);
  EXPECT_EQ(ResolveDomainBase(-1), 225);
  EXPECT_LE(ResolveDomainBase(-1), kMaxDomainBase);
  ASSERT_EQ(unsetenv(kRosDomainIdEnvVar), 0);
}

TEST(RunConfig, ABadRosDomainIdIsRefusedNamingIt) {
  for (const char* bad : {"76", "-1", "five", "5x", "99999999999999999999"}) {
    ASSERT_EQ(setenv(kRosDomainIdEnvVar, bad, 1), 0);
    try {
      ResolveDomainBase(-1);
      ADD_FAILURE() << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.key(), "ROS_DOMAIN_ID");
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos);
    }
  }
  ASSERT_EQ(unsetenv(kRosDomainIdEnvVar), 0);
}

}  // namespace
}  // namespace hexswarm
