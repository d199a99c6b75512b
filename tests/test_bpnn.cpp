// The BP-network inverse of the damper law (Zuo et al. 2021, section 3.4):
// accuracy on held-out samples, the passivity decision, determinism, the cache.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "actuators/bpnn.h"

using namespace mrknee::actuators;
namespace fs = std::filesystem;

namespace {
constexpr double kIMax = 2.0;

// The default config, trained once for the tests that need the real accuracy.
const BpnnInverse& defaultNet() {
  static const BpnnInverse net = [] {
    const auto t0 = std::chrono::steady_clock::now();
    auto n = BpnnInverse::trainOrLoad(seedSigmoidParams(), kIMax, BpnnConfig{}, "");
    const auto& r = n.report();
    std::printf("[bpnn] default config trained in %.2f s: train max %.4f A (%.4f of Imax) rms %.4f A; "
                "validation max %.4f A rms %.4f A\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), r.train_max_error_a,
                r.train_max_error_normalized, r.train_rms_error_a, r.validation_max_error_a, r.validation_rms_error_a);
    return n;
  }();
  return net;
}

// A quick config for the tests of determinism and caching, where accuracy does not matter.
BpnnConfig quickConfig() {
  BpnnConfig c;
  c.hidden = 5;
  c.train_samples = 300;
  c.validation_samples = 300;
  c.iterations = 30;
  return c;
}

// Outputs on a fixed grid, for bit-for-bit comparisons.
std::vector<double> gridOutputs(const BpnnInverse& net) {
  std::vector<double> out;
  for (double x = -20; x <= 20; x += 10)
    for (double v = -200; v <= 200; v += 25)
      for (double f = -150; f <= 150; f += 30) out.push_back(net.rawCurrent(f, x, v));
  return out;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("mrknee_bpnn_test_" + std::to_string(getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};

int filesIn(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  return n;
}
}  // namespace

TEST(BpnnAccuracy, HeldOutErrorsMatchTheValidationReport) {
  const auto p = seedSigmoidParams();
  const BpnnConfig cfg;
  const auto& net = defaultNet();
  const auto& r = net.report();
  EXPECT_LT(r.validation_max_error_a, 0.05);  // the brief's target for Imax = 2 A
  EXPECT_DOUBLE_EQ(r.train_max_error_normalized, r.train_max_error_a / kIMax);
  // Stream 4: neither training (1), validation (2) nor the initial weights (3).
  const auto held = bpnnSamples(p, kIMax, cfg, 2000, 4);
  double max_e = 0, sq = 0;
  for (const auto& s : held) {
    const double u = s.v_mm_s + p.k_per_s * s.x_mm;
    const double gain = p.b1_n_per_a * std::tanh(0.5 * p.a_s_per_mm * u) + p.b2_n_per_a;
    ASSERT_GE(std::abs(gain), cfg.min_gain_n_per_a);
    const double e = std::abs(net.rawCurrent(s.force_n, s.x_mm, s.v_mm_s) - s.current_a);
    max_e = std::max(max_e, e);
    sq += e * e;
    // Every sample is a force of some current in [0, Imax]: reachable, and the
    // force of the net's current misses it by the gain times the current error.
    const auto inv = bpnnInverse(net, p, s.force_n, s.x_mm, s.v_mm_s, kIMax);
    ASSERT_TRUE(inv.reachable);
    EXPECT_NEAR(sigmoidForce(p, inv.current_a, s.x_mm, s.v_mm_s), s.force_n,
                std::abs(gain) * 1.5 * r.validation_max_error_a + 1e-9);
  }
  const double rms = std::sqrt(sq / held.size());
  EXPECT_LE(max_e, 1.5 * r.validation_max_error_a);
  EXPECT_GT(rms, 0.67 * r.validation_rms_error_a);
  EXPECT_LT(rms, 1.5 * r.validation_rms_error_a);
}

TEST(BpnnPassivity, UnreachableForcesGetWhatTheExactInverseGives) {
  const auto p = seedSigmoidParams();
  const auto& net = defaultNet();
  int unreachable = 0;
  for (double x = -20; x <= 20; x += 5)
    for (double v = -150; v <= 150; v += 7.5)
      for (double f = -200; f <= 200; f += 5) {
        const auto exact = sigmoidInverse(p, f, x, v, kIMax);
        const auto nn = bpnnInverse(net, p, f, x, v, kIMax);
        ASSERT_EQ(nn.reachable, exact.reachable) << x << " " << v << " " << f;
        if (!exact.reachable) {
          ++unreachable;
          ASSERT_EQ(nn.current_a, exact.current_a) << x << " " << v << " " << f;  // 0 or Imax, exactly
        } else {
          ASSERT_GE(nn.current_a, 0.0);
          ASSERT_LE(nn.current_a, kIMax);
        }
      }
  EXPECT_GT(unreachable, 1000);
}

TEST(BpnnDeterminism, SameSeedSameBitsOtherSeedOtherNet) {
  const auto p = seedSigmoidParams();
  BpnnConfig cfg = quickConfig();
  const auto a = BpnnInverse::trainOrLoad(p, kIMax, cfg, "");
  const auto b = BpnnInverse::trainOrLoad(p, kIMax, cfg, "");
  EXPECT_EQ(gridOutputs(a), gridOutputs(b));
  EXPECT_EQ(a.report().validation_max_error_a, b.report().validation_max_error_a);
  cfg.seed = 2;
  const auto c = BpnnInverse::trainOrLoad(p, kIMax, cfg, "");
  EXPECT_NE(gridOutputs(a), gridOutputs(c));
}

TEST(BpnnCache, WritesOneFileLoadsItAndIgnoresACorruptOne) {
  const auto p = seedSigmoidParams();
  const BpnnConfig cfg = quickConfig();
  TempDir tmp;
  const std::string dir = (tmp.path / "cache").string();  // missing: trainOrLoad creates it
  const auto trained = BpnnInverse::trainOrLoad(p, kIMax, cfg, dir);
  EXPECT_FALSE(trained.report().from_cache);
  ASSERT_FALSE(trained.report().cache_file.empty());
  EXPECT_EQ(filesIn(dir), 1);  // no temporary left behind

  const auto loaded = BpnnInverse::trainOrLoad(p, kIMax, cfg, dir);
  EXPECT_TRUE(loaded.report().from_cache);
  EXPECT_EQ(loaded.report().cache_file, trained.report().cache_file);
  EXPECT_EQ(gridOutputs(loaded), gridOutputs(trained));
  EXPECT_EQ(loaded.report().validation_max_error_a, trained.report().validation_max_error_a);
  EXPECT_EQ(loaded.report().train_rms_error_a, trained.report().train_rms_error_a);

  {  // Truncate the weights mid-file and add garbage.
    std::ifstream is(trained.report().cache_file);
    std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
    std::ofstream(trained.report().cache_file) << text.substr(0, text.size() / 2) << "garbage\n";
  }
  const auto retrained = BpnnInverse::trainOrLoad(p, kIMax, cfg, dir);
  EXPECT_FALSE(retrained.report().from_cache);
  EXPECT_EQ(gridOutputs(retrained), gridOutputs(trained));
  EXPECT_TRUE(BpnnInverse::trainOrLoad(p, kIMax, cfg, dir).report().from_cache);  // rewritten whole
  EXPECT_EQ(filesIn(dir), 1);

  BpnnConfig other = cfg;
  other.iterations += 1;  // any change of config is another file
  EXPECT_NE(BpnnInverse::trainOrLoad(p, kIMax, other, dir).report().cache_file, trained.report().cache_file);
}

TEST(BpnnCache, DefaultFolderFollowsTheEnvironment) {
  const char* keep[] = {std::getenv("MRKNEE_CACHE_DIR"), std::getenv("XDG_CACHE_HOME"), std::getenv("HOME")};
  const std::string saved[] = {keep[0] ? keep[0] : "", keep[1] ? keep[1] : "", keep[2] ? keep[2] : ""};
  setenv("MRKNEE_CACHE_DIR", "/a", 1);
  setenv("XDG_CACHE_HOME", "/b", 1);
  setenv("HOME", "/c", 1);
  EXPECT_EQ(defaultBpnnCacheDir(), "/a");
  unsetenv("MRKNEE_CACHE_DIR");
  EXPECT_EQ(defaultBpnnCacheDir(), "/b/mrknee");
  unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(defaultBpnnCacheDir(), "/c/.cache/mrknee");
  unsetenv("HOME");
  EXPECT_EQ(defaultBpnnCacheDir(), "");
  const char* names[] = {"MRKNEE_CACHE_DIR", "XDG_CACHE_HOME", "HOME"};
  for (int i = 0; i < 3; ++i)
    if (keep[i]) setenv(names[i], saved[i].c_str(), 1);
}
