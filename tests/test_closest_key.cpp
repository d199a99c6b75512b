// The did-you-mean of an unknown key or value (biomech/scenario_keys.cpp): its
// bounded, banded edit distance (issue 25, item 19, for the fuzzer's speed)
// picks exactly what a plain Levenshtein distance over every key picks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "biomech/scenario_keys.h"

namespace b = mrknee::biomech;

namespace {

size_t levenshtein(const std::string& a, const std::string& c) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(c.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= c.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i)
    for (size_t j = 1; j <= c.size(); ++j)
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != c[j - 1])});
  return d[a.size()][c.size()];
}

// closestKey's rule, unoptimised: the whole key or its last part (one more), below max(3, n / 3) + 1, first best.
std::string referenceClosestKey(const std::string& key) {
  std::string best;
  size_t best_d = std::max<size_t>(3, key.size() / 3) + 1;
  for (const auto& d : b::scenarioKeys()) {
    const std::string tail = d.key.substr(d.key.rfind('.') + 1);
    const size_t dist = std::min(levenshtein(key, d.key), levenshtein(key, tail) + 1);
    if (dist < best_d) best_d = dist, best = d.key;
  }
  return best;
}

std::string referenceClosestChoice(const std::string& word, const std::vector<std::string>& choices) {
  std::string best;
  size_t best_d = std::max<size_t>(2, word.size() / 3) + 1;
  for (const auto& c : choices)
    if (const size_t dist = levenshtein(word, c); dist < best_d) best_d = dist, best = c;
  return best;
}

// A key with a few random edits (insert, delete, replace), or random text of any length up to 200.
std::string mutated(const std::string& from, std::mt19937& g) {
  const std::string alphabet = "abcdefghijklmnopqrstuvwxyz._0123456789";
  std::uniform_int_distribution<size_t> letter(0, alphabet.size() - 1);
  std::string s = from;
  if (g() % 8 == 0) {
    s.clear();
    for (size_t n = g() % 200; n > 0; --n) s += alphabet[letter(g)];
    return s;
  }
  for (size_t edits = g() % 6; edits > 0; --edits) {
    const size_t at = s.empty() ? 0 : g() % (s.size() + 1);
    switch (g() % 3) {
      case 0: s.insert(s.begin() + at, alphabet[letter(g)]); break;
      case 1: if (at < s.size()) s.erase(at, 1); break;
      default: if (at < s.size()) s[at] = alphabet[letter(g)];
    }
  }
  return s;
}

TEST(ClosestKey, MatchesAPlainEditDistanceOverEveryKey) {
  std::mt19937 g(25);
  const auto& keys = b::scenarioKeys();
  int hinted = 0;
  for (int n = 0; n < 3000; ++n) {
    const std::string key = mutated(keys[g() % keys.size()].key, g);
    const std::string got = b::closestKey(key);
    ASSERT_EQ(got, referenceClosestKey(key)) << "key '" << key << "'";
    hinted += !got.empty();
  }
  // Most mutated keys get a hint, some (the random texts) none: both branches are exercised.
  EXPECT_GT(hinted, 1500);
  EXPECT_LT(hinted, 3000);
}

TEST(ClosestKey, ChoicesMatchAPlainEditDistance) {
  std::mt19937 g(26);
  for (const auto& d : b::scenarioKeys()) {
    if (d.choices.empty()) continue;
    for (int n = 0; n < 100; ++n) {
      const std::string word = mutated(d.choices[g() % d.choices.size()], g);
      ASSERT_EQ(b::closestChoice(word, d.choices), referenceClosestChoice(word, d.choices)) << d.key << " '" << word << "'";
    }
  }
}

}  // namespace
