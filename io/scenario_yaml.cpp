#include "io/scenario_yaml.h"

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
#include "io/input_file.h"
#include "io/yaml_keys.h"

namespace mrknee::io {

using biomech::KeyDef;
using biomech::KeyKind;
using biomech::KeyValue;

namespace {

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
    throw InputError(yamlPlace(origin, e.mark) + ": not valid YAML: " + e.msg);
  }
  if (root.IsNull()) {
    // Not an error (the defaults are a valid scenario) but rarely what was meant.
    std::cerr << "mrknee: warning: " << origin << ": the scenario is empty; running the defaults\n";
    return;
  }
  if (!root.IsMap()) throw InputError(yamlPlace(origin, root.Mark()) + ": a scenario is a map of keys");
  try {
    applyKeyMap(s, root, origin);
  } catch (const YAML::Exception& e) {  // e.g. a key that is a list (found by fuzz/fuzz_scenario_yaml.cpp)
    failWrongKind(origin, e);
  }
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
        if (k == rest) return yamlPlace(path, kv.first.Mark()) + ": ";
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

void applySet(biomech::Scenario& s, const std::string& assignment, const std::string& origin) {
  const std::string at = origin.empty() ? "" : origin + ": ";
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw InputError(at + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq);
  // "a.b.c=v" becomes the YAML "a.b.c: v" as a flat key of the table.
  const KeyDef* def = biomech::findKey(key);
  if (!def) {
    const std::string hint = biomech::closestKey(key);
    throw InputError(at + "key " + key + ": unknown key" + (hint.empty() ? "" : " (did you mean " + hint + "?)"));
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::ParserException& e) {
    throw InputError(at + "key " + key + ": not a valid value: " + e.msg);
  }
  YAML::Node root;
  root[key] = value;
  // One value has no line to name ("--set:1:" said nothing): the origin alone.
  try {
    applyKeyMap(s, root, "");
  } catch (const InputError& e) {
    throw InputError(at + e.what());
  }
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

}  // namespace mrknee::io
