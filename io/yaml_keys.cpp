#include "io/yaml_keys.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "base/errors.h"

namespace mrknee::io {

using biomech::KeyDef;
using biomech::KeyKind;
using biomech::KeyValue;

std::string yamlPlace(const std::string& origin, const YAML::Mark& mark) {
  return origin + ":" + std::to_string(mark.line + 1);
}

void failAtKey(const std::string& origin, const YAML::Node& node, const std::string& key, const std::string& what) {
  // No origin (a value set in code, e.g. from Python): no file and line to name, the key alone.
  throw InputError((origin.empty() ? "" : yamlPlace(origin, node.Mark()) + ": ") + "key " + key + ": " + what);
}

void failUnknownKey(const std::string& origin, const YAML::Node& node, const std::string& key) {
  const std::string hint = biomech::closestKey(key);
  failAtKey(origin, node, key, "unknown key" + (hint.empty() ? std::string() : " (did you mean " + hint + "?)"));
}

void failWrongKind(const std::string& origin, const YAML::Exception& e) {
  throw InputError(yamlPlace(origin, e.mark) + ": a list or a section where a word belongs (a key, a name, a file name)");
}

namespace {

// A number written with a point (2.0, or a float from Python or JSON) is an
// integer key's value when it is a whole number that a double holds exactly.
std::optional<long long> wholeNumber(const YAML::Node& node) {
  double x = 0;
  if (!YAML::convert<double>::decode(node, x)) return std::nullopt;
  if (!std::isfinite(x) || x != std::floor(x) || std::abs(x) > 9007199254740992.0) return std::nullopt;  // 2^53
  return static_cast<long long>(x);
}

KeyValue converted(const KeyDef& def, const YAML::Node& node, const std::string& origin) {
  try {
    switch (def.kind) {
      case KeyKind::Real:
        if (node.IsScalar()) return node.as<double>();
        break;
      case KeyKind::Int:
        if (node.IsScalar()) {
          long long i = 0;
          if (YAML::convert<long long>::decode(node, i)) return i;
          if (const auto whole = wholeNumber(node)) return *whole;
        }
        break;
      case KeyKind::Bool:
        if (node.IsScalar()) return node.as<bool>();
        break;
      case KeyKind::Text:
        if (node.IsScalar()) return node.as<std::string>();
        break;
      case KeyKind::Vec2:
      case KeyKind::Vec3:
        if (node.IsSequence()) return node.as<std::vector<double>>();
        break;
    }
  } catch (const YAML::Exception&) {
  }
  // Described only on the way out: most values convert, and these strings were a tenth of a whole file's
  // allocations (issue 25, item 19).
  const std::string found = node.IsNull()       ? "an empty value"
                            : node.IsScalar()   ? "'" + node.Scalar() + "'"
                            : node.IsSequence() ? "a list"
                                                : "a section";
  static const std::map<KeyKind, std::string> expected{{KeyKind::Real, "a number"},
                                                       {KeyKind::Int, "an integer"},
                                                       {KeyKind::Bool, "true or false"},
                                                       {KeyKind::Text, "a word"},
                                                       {KeyKind::Vec2, "a list [x, y]"},
                                                       {KeyKind::Vec3, "a list [x, y, z]"}};
  failAtKey(origin, node, def.key, "expected " + expected.at(def.kind) + ", found " + found);
}

// The first key of the table inside section `key` ("" when `key` is no section).
std::string firstKeyIn(const std::string& key) {
  // The prefix built once, not once per key of the table (an allocation each: issue 25, item 19).
  const std::string section = key + ".";
  for (const KeyDef& d : biomech::scenarioKeys())
    if (d.key.compare(0, section.size(), section) == 0) return d.key;
  return "";
}

}  // namespace

KeyValue keyValueOf(const KeyDef& def, const YAML::Node& node, const std::string& origin) {
  KeyValue v = converted(def, node, origin);
  const std::string bad = biomech::checkValue(def, v);
  if (!bad.empty()) failAtKey(origin, node, def.key, bad);
  return v;
}

void applyKeyMap(biomech::Scenario& s, const YAML::Node& node, const std::string& origin, const std::string& prefix) {
  // yaml-cpp keeps both entries of a repeated key and the later would silently
  // win; YAML 1.2 (section 3.2.1.1) requires the keys of a map to be unique.
  // A map of a dozen keys is searched faster than a std::map is built (issue 25, item 19).
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  seen.reserve(node.size());
  for (const auto& kv : node) {
    // A key that is no plain scalar: yaml-cpp's own text for it ("null"), or its conversion error, as before.
    std::string other;
    const std::string& name = kv.first.IsScalar() ? kv.first.Scalar() : (other = kv.first.as<std::string>());
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    const auto first = std::find_if(seen.begin(), seen.end(), [&](const auto& earlier) { return earlier.first == name; });
    if (first != seen.end())
      failAtKey(origin, kv.first, key,
                "given twice (first at line " + std::to_string(first->second.line + 1) + "); a YAML map needs unique keys");
    seen.emplace_back(name, kv.first.Mark());
    if (key == kVersionKey) continue;
    const KeyDef* def = biomech::findKey(key);
    if (!def && kv.second.IsMap()) {
      applyKeyMap(s, kv.second, origin, key);
      continue;
    }
    if (const std::string first = def ? "" : firstKeyIn(key); !first.empty()) {
      const std::string found = kv.second.IsScalar() ? "'" + kv.second.Scalar() + "'"
                                : kv.second.IsSequence() ? "a list" : "nothing";
      failAtKey(origin, kv.second, key, "is a section (a map of keys such as " + first + "), found " + found);
    }
    if (!def) failUnknownKey(origin, kv.first, key);
    def->set(s, keyValueOf(*def, kv.second, origin));
  }
}

}  // namespace mrknee::io
