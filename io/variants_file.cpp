// The variants file of `mrknee geometry` and its translation to a sweep list.
#include "io/variants_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "base/errors.h"
#include "biomech/scenario_keys.h"
#include "io/input_file.h"
#include "io/scenario_yaml.h"
#include "io/yaml_keys.h"

namespace fs = std::filesystem;

namespace mrknee::io {

namespace {
std::string at(const std::string& path, const YAML::Node& n) { return path + ":" + std::to_string(n.Mark().line + 1); }

std::string asYamlText(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// applySet names its origin "--set: " or "--set:1: "; here the origin is the file and line.
std::string withoutSetPrefix(const std::string& what) {
  if (what.compare(0, 5, "--set") != 0) return what;
  const auto colon_space = what.find(": ");
  return colon_space == std::string::npos ? what : what.substr(colon_space + 2);
}

GeometryVariant makeVariant(const biomech::Scenario& base, std::string name,
                            std::vector<std::pair<std::string, std::string>> keys, int line, const std::string& where,
                            const std::vector<std::string>& key_where = {}) {
  GeometryVariant v{std::move(name), std::move(keys), line, base};
  v.scenario.name = v.name;
  for (size_t i = 0; i < v.keys.size(); ++i) {
    try {
      applySet(v.scenario, v.keys[i].first + "=" + v.keys[i].second);
    } catch (const InputError& e) {  // named by the key's own line when known
      throw InputError((i < key_where.size() ? key_where[i] : where) + ": variant " + v.name + ": " +
                       withoutSetPrefix(e.what()));
    }
  }
  // The station keys switch to free stations together; one alone would leave
  // the other at C, where no moment arm is possible.
  const geometry::LinkageParams& l = v.scenario.linkage;
  if (l.use_stations && (l.b_thigh_m.isZero() || l.d_shank_m.isZero()))
    throw InputError(where + ": variant " + v.name + ": key linkage.b_mm: free stations need both linkage.b_mm and linkage.d_mm");
  try {
    biomech::validate(v.scenario);
  } catch (const std::exception& e) {  // InputError, or a library's std::invalid_argument
    throw InputError(where + ": variant " + v.name + ": " + e.what());
  }
  return v;
}
}  // namespace

VariantsFile seedVariants() {
  VariantsFile f;
  f.variants.push_back(makeVariant(biomech::Scenario{}, "seed",
                                   {{"linkage.l_cb_mm", "45"}, {"linkage.l_cd_mm", "240"}, {"linkage.psi0_deg", "0"}},
                                   0, "built-in seed variant"));
  return f;
}

VariantsFile scenarioVariant(const biomech::Scenario& s) {
  VariantsFile f;
  f.variants.push_back(makeVariant(s, s.name, {}, 0, "scenario"));
  return f;
}

namespace {
VariantsFile parseVariantsFile(const std::string& path, const std::string& text);
}  // namespace

VariantsFile loadVariantsFile(const std::string& path) {
  const std::string text = readInputFile(path, "variants file");
  try {
    return parseVariantsFile(path, text);
  } catch (const YAML::Exception& e) {  // e.g. a key that is a list (found by fuzz/fuzz_variants_file.cpp)
    failWrongKind(path, e);
  }
}

namespace {
VariantsFile parseVariantsFile(const std::string& path, const std::string& text) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(path + ":1: a variants file is a map with base: and variants:");
  VariantsFile f;
  f.path = path;
  YAML::Node list;
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "base" && kv.second.IsScalar()) {
      f.base = kv.second.Scalar();
    } else if (key == "variants" && kv.second.IsSequence()) {
      list = kv.second;
    } else {
      throw InputError(at(path, kv.first) + ": key " + key +
                       (key == "base" ? ": expected a scenario file name"
                        : key == "variants" ? ": expected a list of variants"
                                            : ": unknown key (a variants file has base: and variants:)"));
    }
  }
  if (!list || list.size() == 0) throw InputError(path + ":1: key variants: expected at least one variant");
  biomech::Scenario base;
  if (!f.base.empty()) {
    const fs::path b = fs::path(f.base).is_absolute() ? fs::path(f.base) : fs::path(path).parent_path() / f.base;
    f.base_resolved = fs::absolute(b).lexically_normal().string();
    base = loadScenario(f.base_resolved);  // its errors name the base file and line
  }
  std::set<std::string> names;
  for (const auto& item : list) {
    const std::string where = at(path, item);
    if (!item.IsMap()) throw InputError(where + ": a variant is a map of scenario keys with a name");
    std::string name;
    std::vector<std::pair<std::string, std::string>> keys;
    std::vector<std::string> key_where;
    for (const auto& kv : item) {
      const std::string key = kv.first.as<std::string>();
      if (key == "name") {
        if (!kv.second.IsScalar() || kv.second.Scalar().empty()) throw InputError(at(path, kv.second) + ": key name: expected a word");
        name = kv.second.Scalar();
      } else {
        keys.emplace_back(key, asYamlText(kv.second));
        key_where.push_back(at(path, kv.first));
      }
    }
    if (name.empty()) throw InputError(where + ": variant without a name");
    if (!names.insert(name).second) throw InputError(where + ": variant " + name + ": the name is used twice");
    f.variants.push_back(makeVariant(base, name, keys, item.Mark().line + 1, where, key_where));
  }
  return f;
}
}  // namespace

std::string variantsAsSweepList(const VariantsFile& f) {
  // Every row gives every key any variant sets, with the value its analysed
  // scenario holds: the sweep fills a key a row leaves out from the base, and a
  // station key left out would switch the stations off (linkage.b_mm: []).
  std::vector<std::string> keys;
  for (const auto& v : f.variants)
    for (const auto& kv : v.keys)
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  YAML::Emitter e;
  e << YAML::BeginMap;
  if (!f.base_resolved.empty()) e << YAML::Key << "base" << YAML::Value << f.base_resolved;
  e << YAML::Key << "list" << YAML::Value << YAML::BeginSeq;
  for (const auto& v : f.variants) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << v.name;
    for (const auto& key : keys) {
      const biomech::KeyDef* def = biomech::findKey(key);
      const biomech::KeyValue value = def->get(v.scenario);
      e << YAML::Key << key << YAML::Value;
      if (const auto* text = std::get_if<std::string>(&value)) e << *text;
      else e << YAML::Load(biomech::formatValue(value));
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  const std::string from = f.path.empty() ? "the seed's linkage" : f.path;
  return "# The geometry variants of " + from + " as a sweep (written by mrknee geometry):\n" +
         "# their tracking metrics come from `mrknee sweep` on this file.\n" + e.c_str() + "\n";
}

}  // namespace mrknee::io
