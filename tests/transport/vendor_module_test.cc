// The vendors' adapters are modules loaded when named: a process that uses
// Cyclone DDS maps Cyclone and not Fast DDS (and the reverse), and a
// directory in HEXSWARM_ADAPTER_DIR that holds no usable module does not hide
// the real one. Each test runs in its own process (one ctest entry per
// test), since what a process has mapped cannot be unmapped.
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "hexswarm/core/errors.h"
#include "hexswarm/transport/transport_factory.h"

namespace hexswarm {
namespace {

std::string Maps() {
  std::ifstream in("/proc/self/maps");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

bool Mapped(const std::string& library) { return Maps().find(library) != std::string::npos; }

// The adapter is loaded, then refuses the empty config (no vendor XML).
void Load(const std::string& vendor) {
  const DdsEndpointConfig config;  // named (GCC 12 -O2 warns on the temporary)
  EXPECT_THROW(CreateSwarmTransport(vendor, config), TransportError);
}

TEST(VendorModule, NothingIsMappedBeforeAVendorIsUsed) {
  EXPECT_FALSE(Mapped("libddsc"));
  EXPECT_FALSE(Mapped("libfastrtps"));
  EXPECT_EQ(AvailableVendors().size(), 2u);
}

TEST(VendorModule, CycloneDdsMapsOnlyCyclone) {
  Load("cyclonedds");
  EXPECT_TRUE(Mapped("libhexswarm_cyclonedds.so"));
  EXPECT_TRUE(Mapped("libddsc"));
  EXPECT_FALSE(Mapped("libfastrtps"));
  EXPECT_FALSE(Mapped("libhexswarm_fastdds.so"));
}

TEST(VendorModule, FastDdsMapsOnlyFastDds) {
  Load("fastdds");
  EXPECT_TRUE(Mapped("libhexswarm_fastdds.so"));
  EXPECT_TRUE(Mapped("libfastrtps"));
  EXPECT_FALSE(Mapped("libddsc"));
}

TEST(VendorModule, AnUnusableModuleInTheAdapterDirIsSkipped) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hexswarm_adapter_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "libhexswarm_cyclonedds.so") << "not an ELF file";
  setenv(kAdapterDirEnvVar, dir.c_str(), 1);
  const DdsEndpointConfig config;
  try {
    CreateSwarmTransport("cyclonedds", config);
    ADD_FAILURE() << "the empty config was accepted";
  } catch (const TransportError& e) {
    // The real module was found after the bad one: the error is the
    // adapter's (no config file), not the loader's.
    EXPECT_EQ(std::string(e.what()).find("could not be loaded"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("config"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(Mapped("libhexswarm_cyclonedds.so"));
  unsetenv(kAdapterDirEnvVar);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexswarm
