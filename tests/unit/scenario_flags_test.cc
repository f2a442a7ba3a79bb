// The scenario flags: --help names what each takes, and the loader agrees.
#include "hexswarm/scenario/scenario_flags.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "hexswarm/core/errors.h"

namespace hexswarm {
namespace {

std::string KeyOf(const std::string& flag) {  // "--max-steps" -> "max_steps"
  std::string key = flag.substr(2);
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

TEST(ScenarioFlagsTest, HelpNamesEachFlagsTypeNotText) {
  CLI::App app;
  ScenarioFlags flags;
  AddScenarioFlags(&app, &flags);
  const std::string help = app.help();
  EXPECT_NE(help.find("--width INT"), std::string::npos) << help;
  EXPECT_NE(help.find("--obstacles FLOAT"), std::string::npos) << help;
  EXPECT_NE(help.find("--seed UINT"), std::string::npos) << help;
  EXPECT_EQ(help.find("TEXT"), std::string::npos) << help;
}

// What a flag's type name promises, the loader holds to: an INT flag
// refuses a fraction, a FLOAT flag a word, naming the key.
TEST(ScenarioFlagsTest, TheLoaderRefusesWhatTheTypeNameExcludes) {
  CLI::App app;
  ScenarioFlags unused;
  AddScenarioFlags(&app, &unused);
  int checked = 0;
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_name().rfind("--", 0) != 0) continue;  // --help
    const std::string type = option->get_type_name();
    std::string bad;
    if (type == "INT" || type == "UINT") bad = "2.5";
    if (type == "FLOAT") bad = "many";
    if (bad.empty()) continue;
    const std::string key = KeyOf(option->get_name());
    ScenarioFlags flags;
    flags.values[key] = bad;
    try {
      LoadFromFlags(flags);
      ADD_FAILURE() << key << "=" << bad << " accepted by the loader";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace hexswarm
