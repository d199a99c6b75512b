#include "base/random.h"

#include <cmath>

namespace mrknee {

namespace {
// SplitMix64 spreads nearby (seed, index) pairs over the whole 64-bit state, so
// condition 1's stream is unrelated to condition 0's.
std::uint64_t mix(std::uint64_t x) { return splitmix64(x); }
}  // namespace

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::mt19937_64 conditionRng(std::uint64_t seed, std::uint64_t index) {
  return std::mt19937_64(mix(mix(seed) ^ index));
}

double uniform01(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

double drawUniform(std::mt19937_64& g, double a, double b) { return a + (b - a) * uniform01(g); }

double drawNormal(std::mt19937_64& g, double mean, double sd) {
  const double u1 = 1.0 - uniform01(g);  // in (0, 1]: log is finite
  const double u2 = uniform01(g);
  return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

std::size_t drawChoice(std::mt19937_64& g, std::size_t n) {
  const auto i = static_cast<std::size_t>(uniform01(g) * static_cast<double>(n));
  return i < n ? i : n - 1;
}

}  // namespace mrknee
