// The scenario fuzzer's seeds (fuzz/corpus/mrknee_fuzz_scenario, written by
// fuzz/scenario_seeds.py): together they set every key of the table, each is a
// valid scenario, and each stays small, because libFuzzer mutates inputs of its
// seeds' length and a whole scenario parses 30 times slower under the sanitizers
// (fuzz/README.md, "Speed"; issue 25, item 19). A key added to the table without
// new seeds fails here.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "biomech/scenario.h"
#include "biomech/scenario_keys.h"
#include "io/scenario_yaml.h"

namespace fs = std::filesystem;

namespace {

void collectKeys(const YAML::Node& node, const std::string& prefix, std::set<std::string>& keys) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) collectKeys(kv.second, key, keys);
    else keys.insert(key);
  }
}

TEST(FuzzSeeds, TheScenarioSeedsAreSmallValidAndSetEveryKey) {
  const fs::path dir = fs::path(MRKNEE_SOURCE_DIR) / "fuzz" / "corpus" / "mrknee_fuzz_scenario";
  std::set<std::string> keys;
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string name = entry.path().filename().string();
    // 1.2 KB: the largest group of keys with its comments (commented.yaml); a whole scenario is 6 to 20 KB.
    EXPECT_LE(text.str().size(), 1200u) << name;
    mrknee::biomech::Scenario s;
    EXPECT_NO_THROW(mrknee::io::applyYaml(s, text.str(), name)) << name;
    collectKeys(YAML::Load(text.str()), "", keys);
    ++seeds;
  }
  EXPECT_GE(seeds, 20);
  for (const auto& d : mrknee::biomech::scenarioKeys())
    EXPECT_TRUE(keys.count(d.key)) << d.key << " is in no seed: build/mrknee scenario show | fuzz/scenario_seeds.py " << dir;
}

}  // namespace
