#include "cli/scenario_yaml.h"
#include "cli/input_file.h"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

#include "base/errors.h"
#include "base/version.h"
#include "biomech/scenario_keys.h"

namespace mrknee::cli {

using biomech::KeyDef;
using biomech::KeyKind;
using biomech::KeyValue;

namespace {

// The key written into every resolved scenario; accepted and ignored on input.
const char* const kVersionKey = "mrknee_version";

std::string where(const std::string& origin, const YAML::Mark& mark) {
  return origin + ":" + std::to_string(mark.line + 1);
}

[[noreturn]] void fail(const std::string& origin, const YAML::Node& node, const std::string& key, const std::string& what) {
  throw InputError(where(origin, node.Mark()) + ": key " + key + ": " + what);
}

KeyValue convert(const KeyDef& def, const YAML::Node& node, const std::string& origin) {
  const std::string found = node.IsScalar() ? "'" + node.Scalar() + "'" : node.IsSequence() ? "a list" : "a section";
  try {
    switch (def.kind) {
      case KeyKind::Real:
        if (node.IsScalar()) return node.as<double>();
        break;
      case KeyKind::Int:
        if (node.IsScalar()) return node.as<long long>();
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
  static const std::map<KeyKind, std::string> expected{{KeyKind::Real, "a number"},
                                                       {KeyKind::Int, "an integer"},
                                                       {KeyKind::Bool, "true or false"},
                                                       {KeyKind::Text, "a word"},
                                                       {KeyKind::Vec2, "a list [x, y]"},
                                                       {KeyKind::Vec3, "a list [x, y, z]"}};
  fail(origin, node, def.key, "expected " + expected.at(def.kind) + ", found " + found);
}

// The first key of the table inside section `key` ("" when `key` is no section).
std::string firstKeyIn(const std::string& key) {
  for (const KeyDef& d : biomech::scenarioKeys())
    if (d.key.compare(0, key.size() + 1, key + ".") == 0) return d.key;
  return "";
}

void applyNode(biomech::Scenario& s, const YAML::Node& node, const std::string& prefix, const std::string& origin) {
  // yaml-cpp keeps both entries of a repeated key and the later would silently
  // win; YAML 1.2 (section 3.2.1.1) requires the keys of a map to be unique.
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : node) {
    const std::string name = kv.first.as<std::string>();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (const auto [it, fresh] = seen.emplace(name, kv.first.Mark()); !fresh)
      fail(origin, kv.first, key,
           "given twice (first at line " + std::to_string(it->second.line + 1) + "); a YAML map needs unique keys");
    if (key == kVersionKey) continue;
    const KeyDef* def = biomech::findKey(key);
    if (!def && kv.second.IsMap()) {
      applyNode(s, kv.second, key, origin);
      continue;
    }
    if (const std::string first = def ? "" : firstKeyIn(key); !first.empty()) {
      const std::string found = kv.second.IsScalar() ? "'" + kv.second.Scalar() + "'"
                                : kv.second.IsSequence() ? "a list" : "nothing";
      fail(origin, kv.second, key, "is a section (a map of keys such as " + first + "), found " + found);
    }
    if (!def) {
      const std::string hint = biomech::closestKey(key);
      fail(origin, kv.first, key, "unknown key" + (hint.empty() ? std::string() : " (did you mean " + hint + "?)"));
    }
    const KeyValue v = convert(*def, kv.second, origin);
    const std::string bad = biomech::checkValue(*def, v);
    if (!bad.empty()) fail(origin, kv.second, key, bad);
    def->set(s, v);
  }
}

// The shortest of 15 to 17 significant digits that, read back through the key's
// unit conversion, gives the same stored value: rerunning the file is exact.
std::string roundTripText(const KeyDef& def, const biomech::Scenario& s, double value) {
  char buf[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, value);
    biomech::Scenario trial = s;
    def.set(trial, std::strtod(buf, nullptr));
    if (std::get<double>(def.get(trial)) == value) break;
  }
  return buf;
}

}  // namespace

void applyYaml(biomech::Scenario& s, const std::string& text, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(where(origin, e.mark) + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) {
    // Not an error (the defaults are a valid scenario) but rarely what was meant.
    std::cerr << "mrknee: warning: " << origin << ": the scenario is empty; running the defaults\n";
    return;
  }
  if (!root.IsMap()) throw InputError(where(origin, root.Mark()) + ": a scenario is a map of keys");
  applyNode(s, root, "", origin);
}

std::string keyLocation(const std::string& path, const std::string& key) {
  if (path.empty()) return "";
  try {
    YAML::Node node = YAML::LoadFile(path);
    // Either nested sections or a dotted key at any level.
    std::function<std::string(const YAML::Node&, const std::string&)> find = [&](const YAML::Node& n,
                                                                                  const std::string& rest) {
      if (!n.IsMap()) return std::string();
      for (const auto& kv : n) {
        const std::string k = kv.first.as<std::string>();
        if (k == rest) return where(path, kv.first.Mark()) + ": ";
        if (rest.compare(0, k.size() + 1, k + ".") == 0) {
          const std::string found = find(kv.second, rest.substr(k.size() + 1));
          if (!found.empty()) return found;
        }
      }
      return std::string();
    };
    return find(node, key);
  } catch (const YAML::Exception&) {
    return "";
  }
}

std::string locateKeyError(const std::string& path, const std::string& message) {
  if (message.rfind("key ", 0) != 0) return message;
  const std::string key = message.substr(4, message.find(':') - 4);
  const std::string at = keyLocation(path, key);
  return (at.empty() ? (path.empty() ? "" : path + ": ") : at) + message;
}

biomech::Scenario loadScenario(const std::string& path) {
  const std::string text = readInputFile(path, "scenario file");
  biomech::Scenario s;
  applyYaml(s, text, path);
  return s;
}

void applySet(biomech::Scenario& s, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq);
  // "a.b.c=v" becomes the YAML "a.b.c: v" as a flat key of the table.
  const KeyDef* def = biomech::findKey(key);
  if (!def) {
    const std::string hint = biomech::closestKey(key);
    throw InputError("--set: key " + key + ": unknown key" + (hint.empty() ? "" : " (did you mean " + hint + "?)"));
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    throw InputError("--set: key " + key + ": not a valid value: " + e.msg);
  }
  YAML::Node root;
  root[key] = value;
  applyNode(s, root, "", "--set");
}

std::string scenarioToYaml(const biomech::Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << kVersionKey << YAML::Value << kVersion;
  std::vector<std::string> open;  // the sections currently open
  for (const KeyDef& def : biomech::scenarioKeys()) {
    std::vector<std::string> parts;
    std::stringstream ks(def.key);
    for (std::string p; std::getline(ks, p, '.');) parts.push_back(p);
    size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    while (open.size() > common) {
      out << YAML::EndMap;
      open.pop_back();
    }
    for (size_t i = common; i + 1 < parts.size(); ++i) {
      out << YAML::Key << parts[i] << YAML::Value << YAML::BeginMap;
      open.push_back(parts[i]);
    }
    out << YAML::Key << parts.back() << YAML::Value;
    const KeyValue v = def.get(s);
    if (const auto* d = std::get_if<double>(&v)) {
      out << roundTripText(def, s, *d);
    } else if (const auto* xs = std::get_if<std::vector<double>>(&v)) {
      out << YAML::Flow << *xs;
    } else if (const auto* b = std::get_if<bool>(&v)) {
      out << *b;
    } else if (const auto* i = std::get_if<long long>(&v)) {
      out << *i;
    } else {
      out << std::get<std::string>(v);
    }
    out << YAML::Comment(def.doc);
  }
  while (!open.empty()) {
    out << YAML::EndMap;
    open.pop_back();
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mrknee::cli
