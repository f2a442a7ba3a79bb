// The vendors' own environment variables are honoured, never silently
// ignored: CYCLONEDDS_URI is laid over our Cyclone configuration, and a
// FASTRTPS_DEFAULT_PROFILES_FILE that defines our participant profile
// replaces ours; what cannot apply is refused naming the variable.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "launch_support.h"

namespace hexswarm::testing {
namespace {

namespace fs = std::filesystem;

Finished LaunchWith(const std::string& env, const std::string& vendor, const std::string& name,
                    int timeout_s) {
  const Naming n = NamingFor(name);
  return Collect(Spawn({"env", env, HEXSWARM_GROUND_WORLD, "launch", "--dds", vendor,
                        "--agent-bin", HEXSWARM_DRONE_AGENT, "--domain-base",
                        std::to_string(n.domain_base), "--run-name", n.run_name, "--timeout",
                        std::to_string(timeout_s), "--width", "8", "--height", "8", "--agents",
                        "2"}),
                 std::chrono::seconds(timeout_s + 60));
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path Temp(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("hexswarm_env_" + std::to_string(getpid()) + name);
}

TEST(VendorEnv, CycloneUriIsLaidOverOurConfiguration) {
  const fs::path trace = Temp("_trace.log");
  const Finished f = LaunchWith(
      "CYCLONEDDS_URI=<CycloneDDS><Domain id=\"any\"><Tracing><Verbosity>config</Verbosity>"
      "<OutputFile>" + trace.string() + "</OutputFile></Tracing></Domain></CycloneDDS>",
      "cyclonedds", "cyc_overlay", 60);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const std::string log = Read(trace);
  // Cyclone numbers the sources of each setting: ours is {1}, the overlay {2}.
  EXPECT_NE(log.find("Domain/Internal/NackDelay/#text: 1 ms {1}"), std::string::npos) << log;
  EXPECT_NE(log.find("Domain/Tracing/OutputFile/#text: " + trace.string() + " {2}"),
            std::string::npos)
      << log;
  fs::remove(trace);
}

TEST(VendorEnv, ACycloneUriThatCannotApplyIsRefusedNamingTheVariable) {
  const Finished f = LaunchWith("CYCLONEDDS_URI=file:///nonexistent/hexswarm.xml", "cyclonedds",
                                "cyc_bad", 20);
  EXPECT_EQ(f.exit_code, 1) << f.err;
  EXPECT_NE(f.err.find("with CYCLONEDDS_URI='file:///nonexistent/hexswarm.xml' laid over it"),
            std::string::npos)
      << f.err;
}

// Our profile with the transport bound to an address this host does not
// have: if the user's profile replaces ours, no participant hears another.
TEST(VendorEnv, AFastDdsProfileOfOurNameReplacesOurs) {
  std::string ours = Read(HEXSWARM_TEST_QOS_DIR "/fastdds_profiles.xml");
  const std::string from = "<address>127.0.0.1</address>\n        </interfaceWhiteList>";
  ASSERT_NE(ours.find(from), std::string::npos);
  const fs::path copy = Temp("_same.xml");
  std::ofstream(copy) << ours;
  const Finished same = LaunchWith("FASTRTPS_DEFAULT_PROFILES_FILE=" + copy.string(), "fastdds",
                                   "fast_same", 60);
  EXPECT_EQ(same.exit_code, 0) << same.err;
  ours.replace(ours.find(from), from.size(),
               "<address>192.0.2.1</address>\n        </interfaceWhiteList>");
  const fs::path deaf = Temp("_deaf.xml");
  std::ofstream(deaf) << ours;
  const Finished f = LaunchWith("FASTRTPS_DEFAULT_PROFILES_FILE=" + deaf.string(), "fastdds",
                                "fast_deaf", 8);
  EXPECT_EQ(f.exit_code, 1) << f.err;
  EXPECT_NE(f.err.find("never heard drones 0-1"), std::string::npos) << f.err;
  fs::remove(copy);
  fs::remove(deaf);
}

TEST(VendorEnv, AFastDdsProfilesFileWithoutOurProfileIsRefusedNamingTheVariable) {
  const fs::path other = Temp("_other.xml");
  std::ofstream(other) << "<?xml version=\"1.0\"?><dds xmlns=\"http://www.eprosima.com/XMLSchemas/"
                          "fastRTPS_Profiles\"><profiles><participant profile_name=\"theirs\">"
                          "<rtps/></participant></profiles></dds>\n";
  const Finished f = LaunchWith("FASTRTPS_DEFAULT_PROFILES_FILE=" + other.string(), "fastdds",
                                "fast_other", 20);
  EXPECT_EQ(f.exit_code, 1) << f.err;
  EXPECT_NE(f.err.find("FASTRTPS_DEFAULT_PROFILES_FILE='" + other.string() +
                       "': it defines no participant profile 'hexswarm_participant'"),
            std::string::npos)
      << f.err;
  fs::remove(other);
}

}  // namespace
}  // namespace hexswarm::testing
