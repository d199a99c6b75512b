// Reproducible randomness: SplitMix64 (the sensors' counter-based noise) and
// the Monte Carlo draws of a sweep. The distributions are written here rather
// than taken from <random>: std::uniform_real_distribution and
// std::normal_distribution are implementation-defined, while std::mt19937_64's
// output is fixed by the standard, so these numbers repeat on any library.
#pragma once

#include <cstdint>
#include <random>

namespace mrknee {

// SplitMix64's finaliser (Steele, Lea, Flood 2014): turns a counter or a (seed,
// index) pair into well-spread 64 bits; the project's counter-based randomness.
std::uint64_t splitmix64(std::uint64_t x);

// A generator for condition `index` of a sweep seeded with `seed`: a function
// of the two alone, so condition i's draws do not depend on how many conditions
// there are or which shard runs them.
std::mt19937_64 conditionRng(std::uint64_t seed, std::uint64_t index);
// Uniform in [0, 1), from the top 53 bits of one draw.
double uniform01(std::mt19937_64& g);
double drawUniform(std::mt19937_64& g, double a, double b);
// Box-Muller; always consumes two draws, so the stream stays aligned per key.
double drawNormal(std::mt19937_64& g, double mean, double sd);
// An index in [0, n), n > 0.
std::size_t drawChoice(std::mt19937_64& g, std::size_t n);

}  // namespace mrknee
