// The vendor factory: names, the environment variable, no silent fallback.
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/transport/transport_factory.h"

namespace hexswarm {
namespace {

std::string MessageOf(const std::string& vendor) {
  const DdsEndpointConfig config;  // a named default (GCC 12 -O2 warns on the temporary)
  try {
    CreateSwarmTransport(vendor, config);
  } catch (const TransportError& e) {
    return e.what();
  }
  return "";
}

TEST(TransportFactory, AvailableVendorsAreKnownNames) {
  for (const auto& v : AvailableVendors()) {
    EXPECT_TRUE(v == "fastdds" || v == "cyclonedds") << v;
    EXPECT_EQ(ResolveVendor(v), v);
  }
}

TEST(TransportFactory, UnknownVendorThrowsListingWhatIsBuilt) {
  const std::string msg = MessageOf("opensplice");
  EXPECT_NE(msg.find("'opensplice'"), std::string::npos) << msg;
  for (const auto& v : AvailableVendors()) EXPECT_NE(msg.find(v), std::string::npos) << msg;
  const DdsEndpointConfig config;
  EXPECT_THROW(CreateAgentWorldLink("opensplice", config), TransportError);
  EXPECT_THROW(CreateWorldAgentLink("", config), TransportError);
  EXPECT_THROW(ResolveVendor("inprocess"), TransportError);
}

TEST(TransportFactory, EnvironmentVariableNamesTheVendorWhenNoFlagDoes) {
  ASSERT_EQ(setenv(kDdsVendorEnvVar, "no_such_vendor", 1), 0);
  EXPECT_THROW(ResolveVendor(""), TransportError);
  for (const auto& v : AvailableVendors()) {
    ASSERT_EQ(setenv(kDdsVendorEnvVar, v.c_str(), 1), 0);
    EXPECT_EQ(ResolveVendor(""), v);
    EXPECT_THROW(ResolveVendor("no_such_vendor"), TransportError) << "the flag wins";
  }
  ASSERT_EQ(unsetenv(kDdsVendorEnvVar), 0);
}

bool Built(const std::string& vendor) {
  for (const auto& v : AvailableVendors()) {
    if (v == vendor) return true;
  }
  return false;
}

TEST(TransportFactory, NothingNamedMeansTheDocumentedDefault) {
  ASSERT_EQ(unsetenv(kDdsVendorEnvVar), 0);
  ASSERT_EQ(unsetenv(kRmwImplementationEnvVar), 0);
  if (Built(kDefaultVendor)) {
    EXPECT_EQ(ResolveVendor(""), kDefaultVendor);
  } else {
    EXPECT_THROW(ResolveVendor(""), TransportError) << "never another vendor instead";
  }
}

TEST(TransportFactory, RmwImplementationNamesTheVendorWhenNothingOfOursDoes) {
  ASSERT_EQ(unsetenv(kDdsVendorEnvVar), 0);
  const std::pair<const char*, const char*> rmws[] = {{"rmw_cyclonedds_cpp", "cyclonedds"},
                                                      {"rmw_fastrtps_cpp", "fastdds"},
                                                      {"rmw_fastrtps_dynamic_cpp", "fastdds"}};
  for (const auto& [rmw, vendor] : rmws) {
    if (!Built(vendor)) continue;
    ASSERT_EQ(setenv(kRmwImplementationEnvVar, rmw, 1), 0);
    EXPECT_EQ(ResolveVendor(""), vendor) << rmw;
    for (const auto& v : AvailableVendors()) {
      EXPECT_EQ(ResolveVendor(v), v) << "--dds wins over " << rmw;
      ASSERT_EQ(setenv(kDdsVendorEnvVar, v.c_str(), 1), 0);
      EXPECT_EQ(ResolveVendor(""), v) << "HEXSWARM_DDS wins over " << rmw;
      ASSERT_EQ(unsetenv(kDdsVendorEnvVar), 0);
    }
  }
  ASSERT_EQ(setenv(kRmwImplementationEnvVar, "rmw_connextdds", 1), 0);
  try {
    ResolveVendor("");
    ADD_FAILURE() << "an RMW of no vendor here is refused";
  } catch (const TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("RMW_IMPLEMENTATION='rmw_connextdds' names no DDS vendor"),
              std::string::npos)
        << e.what();
  }
  ASSERT_EQ(unsetenv(kRmwImplementationEnvVar), 0);
}

TEST(TransportFactory, EveryVendorOfTheRegistryHasALoadableModule) {
  for (const VendorInfo& v : Vendors()) {
    const std::string path = LoadVendorModule(v.name);
    EXPECT_NE(path.find(v.Module()), std::string::npos) << path;
  }
  EXPECT_THROW(LoadVendorModule("opensplice"), TransportError);
}

TEST(TransportFactory, MissingVendorFileThrows) {
  for (const auto& v : AvailableVendors()) {
    DdsEndpointConfig config;  // no vendor XML named
    config.qos.partitions.global = "factory_test_" + v;
    EXPECT_THROW(CreateWorldAgentLink(v, config), TransportError) << v;
  }
}

}  // namespace
}  // namespace hexswarm
