#include "studies/sweeps/spec.h"
#include "io/input_file.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "base/errors.h"
#include "base/random.h"
#include "base/version.h"
#include "biomech/unused_keys.h"
#include "io/scenario_yaml.h"
#include "io/yaml_keys.h"

namespace mrknee::sweeps {

using io::loadScenario;
using io::readInputFile;
using io::scenarioToYaml;

using biomech::KeyDef;
using biomech::KeyKind;
using biomech::KeyValue;

namespace {

struct Ctx {
  std::string origin;
  SweepLimits limits;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const {
    throw InputError(io::yamlPlace(origin, n.Mark()) + ": " + what);
  }
  // Refuses a sweep of more conditions than allowed, before they are made.
  void checkCount(const YAML::Node& n, const std::string& what, double count) const {
    if (count > static_cast<double>(limits.max_conditions))
      fail(n, fmt::format("{}: {:.0f} conditions, more than the {} a sweep runs unless allowed ({}); a step or "
                          "count this large is more often a typo than a plan", what, count, limits.max_conditions,
                          limits.how_to_allow));
  }
};

// yaml-cpp keeps both entries of a repeated key; in a grid the second would be
// a second column of results.csv for one value (issue 25), so every key of a
// sweep's map is checked once, as a scenario file's are (io/yaml_keys.cpp).
void refuseRepeats(const Ctx& c, const YAML::Node& map, const std::string& what) {
  std::map<std::string, YAML::Mark> seen;
  for (const auto& kv : map) {
    const std::string raw = kv.first.as<std::string>();
    const KeyDef* def = biomech::findKey(raw);
    const std::string key = def ? def->key : raw;
    if (const auto [it, fresh] = seen.emplace(key, kv.first.Mark()); !fresh)
      c.fail(kv.first, fmt::format("{}: {}{} given twice (first at line {}); YAML 1.2 (section 3.2.1.1) requires the keys "
                                   "of a map to be unique", what, def ? "key " : "", key, it->second.line + 1));
  }
}

const KeyDef& knownKey(const Ctx& c, const YAML::Node& name) {
  const std::string key = name.as<std::string>();
  if (const KeyDef* def = biomech::findKey(key)) return *def;
  io::failUnknownKey(c.origin, name, key);
}

KeyValue checked(const Ctx& c, const KeyDef& def, const YAML::Node& at, KeyValue v) {
  const std::string bad = biomech::checkValue(def, v);
  if (!bad.empty()) io::failAtKey(c.origin, at, def.key, bad);
  return v;
}

// A YAML value as the key's kind, checked against its range (the scenario file's conversion).
KeyValue convert(const Ctx& c, const KeyDef& def, const YAML::Node& n) { return io::keyValueOf(def, n, c.origin); }

// from + i * step carries binary noise (0.8 + 0.4 = 1.2000000000000002); 12
// significant digits give the decimal the user meant.
double snapped(double x) { return std::stod(fmt::format("{:.12g}", x)); }

// A number for a numeric key (ranges and draws), as the key's kind.
KeyValue numeric(const Ctx& c, const KeyDef& def, const YAML::Node& at, double x) {
  if (def.kind == KeyKind::Real) return x;
  if (def.kind == KeyKind::Int) return static_cast<long long>(std::llround(x));
  c.fail(at, "key " + def.key + ": from/to and distributions need a numeric key");
}

double number(const Ctx& c, const YAML::Node& n, const std::string& what) {
  try {
    if (n && n.IsScalar()) return n.as<double>();
  } catch (const YAML::Exception&) {
  }
  c.fail(n ? n : YAML::Node(), what + ": expected a number");
}

// A range's value for the key: an integer key takes whole numbers only, so a
// fractional step or count cannot round into repeated conditions.
KeyValue rangeValue(const Ctx& c, const KeyDef& def, const YAML::Node& n, double x) {
  if (def.kind == KeyKind::Int && std::abs(x - std::round(x)) > 1e-9)
    c.fail(n, fmt::format("key {}: an integer key, and this range gives {}; choose from, to and step (or count) "
                          "that give whole numbers", def.key, x));
  return checked(c, def, n, numeric(c, def, n, x));
}

std::vector<KeyValue> gridValues(const Ctx& c, const KeyDef& def, const YAML::Node& n) {
  std::vector<KeyValue> out;
  if (n.IsSequence()) {
    for (const auto& v : n) out.push_back(convert(c, def, v));
  } else if (n.IsMap() && n["from"] && n["to"] && (n["step"] || n["count"])) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (k != "from" && k != "to" && k != "step" && k != "count")
        c.fail(kv.first, "key " + def.key + ": unknown entry " + k + " (from, to, and step or count)");
    }
    refuseRepeats(c, n, "key " + def.key);
    if (n["step"] && n["count"])
      c.fail(n, "key " + def.key + ": give step or count, not both (they would disagree on the values)");
    const double a = number(c, n["from"], "from"), b = number(c, n["to"], "to");
    if (n["step"]) {
      const double step = number(c, n["step"], "step");
      if (!(step > 0) || b < a) c.fail(n, "key " + def.key + ": needs from <= to and step > 0");
      // Each value from its index, not by accumulating, so 0.1 steps do not drift;
      // the tolerance keeps `to` when (to - from) / step is a whole number.
      const double steps = std::floor((b - a) / step + 1e-9);
      c.checkCount(n, "key " + def.key, steps + 1);
      const auto n_steps = static_cast<long long>(steps);
      for (long long i = 0; i <= n_steps; ++i) out.push_back(rangeValue(c, def, n, snapped(a + i * step)));
    } else {
      const double count = number(c, n["count"], "count");
      if (count < 1 || count != std::floor(count)) c.fail(n, "key " + def.key + ": count must be a whole number >= 1");
      c.checkCount(n, "key " + def.key, count);
      for (long long i = 0; i < count; ++i)
        out.push_back(rangeValue(c, def, n, count == 1 ? a : snapped(a + (b - a) * i / (count - 1))));
    }
  } else {
    c.fail(n, "key " + def.key + ": expected a list of values or {from, to, step} or {from, to, count}");
  }
  if (out.empty()) c.fail(n, "key " + def.key + ": no values");
  return out;
}

void expandGrid(const Ctx& c, SweepSpec& s, const YAML::Node& grid) {
  if (!grid.IsMap() || grid.size() == 0) c.fail(grid, "grid: expected a map of key: values");
  refuseRepeats(c, grid, "grid");
  std::vector<std::vector<KeyValue>> axes;
  double product = 1;  // as a double: a product of axes cannot overflow before it is refused
  for (const auto& kv : grid) {
    const KeyDef& def = knownKey(c, kv.first);
    s.keys.push_back(def.key);
    axes.push_back(gridValues(c, def, kv.second));
    product *= static_cast<double>(axes.back().size());
    c.checkCount(grid, "grid", product);
  }
  size_t total = 1;
  for (const auto& a : axes) total *= a.size();
  // Mixed radix with the last key fastest: the first key is the slowest.
  for (size_t id = 0; id < total; ++id) {
    std::vector<KeyValue> row(axes.size());
    size_t rest = id;
    for (size_t k = axes.size(); k-- > 0;) {
      row[k] = axes[k][rest % axes[k].size()];
      rest /= axes[k].size();
    }
    s.conditions.push_back(std::move(row));
  }
}

void expandList(const Ctx& c, SweepSpec& s, const YAML::Node& list) {
  if (!list.IsSequence() || list.size() == 0) c.fail(list, "list: expected a list of maps key: value");
  for (const auto& row : list) {
    if (!row.IsMap()) c.fail(row, "list: each row is a map key: value");
    refuseRepeats(c, row, "list");
    for (const auto& kv : row) {
      const KeyDef& def = knownKey(c, kv.first);
      if (std::find(s.keys.begin(), s.keys.end(), def.key) == s.keys.end()) s.keys.push_back(def.key);
    }
  }
  for (const auto& row : list) {
    std::vector<KeyValue> values;
    // A key a row leaves out keeps the base scenario's value.
    for (const auto& key : s.keys) values.push_back(biomech::findKey(key)->get(s.base));
    for (const auto& kv : row) {
      const KeyDef& def = knownKey(c, kv.first);
      const auto k = std::find(s.keys.begin(), s.keys.end(), def.key) - s.keys.begin();
      values[k] = convert(c, def, kv.second);
    }
    s.conditions.push_back(std::move(values));
  }
}

struct Draw {
  const KeyDef* def;
  enum { Uniform, Normal, Choice } kind;
  double a = 0, b = 0;
  std::vector<KeyValue> choices;
  YAML::Node at;
};

Draw parseDraw(const Ctx& c, const KeyDef& def, const YAML::Node& n) {
  if (!n.IsMap() || n.size() != 1) c.fail(n, "key " + def.key + ": expected one of {uniform: [a, b]}, {normal: [mean, sd]}, {choice: [...]}");
  const std::string dist = n.begin()->first.as<std::string>();
  const YAML::Node args = n.begin()->second;
  Draw d{&def, Draw::Choice, 0, 0, {}, n};
  if (dist == "choice") {
    if (!args.IsSequence() || args.size() == 0) c.fail(args, "key " + def.key + ": choice: expected a list of values");
    for (const auto& v : args) d.choices.push_back(convert(c, def, v));
    return d;
  }
  if (dist != "uniform" && dist != "normal") c.fail(n, "key " + def.key + ": unknown distribution " + dist + " (uniform, normal, choice)");
  if (!args.IsSequence() || args.size() != 2) c.fail(args, "key " + def.key + ": " + dist + ": expected [a, b]");
  d.kind = dist == "uniform" ? Draw::Uniform : Draw::Normal;
  d.a = number(c, args[0], dist);
  d.b = number(c, args[1], dist);
  if (d.kind == Draw::Uniform) {
    if (d.b < d.a) c.fail(args, "key " + def.key + ": uniform: needs a <= b");
    checked(c, def, args, numeric(c, def, args, d.a));  // both ends in range: every draw is
    checked(c, def, args, numeric(c, def, args, d.b));
  } else {
    numeric(c, def, args, d.a);
    if (d.b < 0) c.fail(args, "key " + def.key + ": normal: needs sd >= 0");
  }
  return d;
}

void expandRandom(const Ctx& c, SweepSpec& s, const YAML::Node& r) {
  if (!r.IsMap() || !r["count"] || !r["keys"] || !r["keys"].IsMap())
    c.fail(r, "random: expected {seed: S, count: N, keys: {key: distribution, ...}}");
  for (const auto& kv : r) {
    const std::string k = kv.first.as<std::string>();
    if (k != "seed" && k != "count" && k != "keys") c.fail(kv.first, "random: unknown entry " + k + " (seed, count, keys)");
  }
  std::uint64_t seed = 1, count = 0;
  try {
    if (r["seed"]) seed = r["seed"].as<std::uint64_t>();
    count = r["count"].as<std::uint64_t>();
  } catch (const YAML::Exception&) {
    c.fail(r, "random: seed and count must be whole numbers >= 0");
  }
  if (count == 0) c.fail(r["count"], "random: count must be >= 1");
  c.checkCount(r["count"], "random", static_cast<double>(count));
  if (r["keys"].size() == 0) c.fail(r["keys"], "random: keys: expected at least one key: distribution");
  refuseRepeats(c, r["keys"], "random: keys");
  std::vector<Draw> draws;
  for (const auto& kv : r["keys"]) {
    draws.push_back(parseDraw(c, knownKey(c, kv.first), kv.second));
    s.keys.push_back(draws.back().def->key);
  }
  for (std::uint64_t id = 0; id < count; ++id) {
    auto g = conditionRng(seed, id);
    std::vector<KeyValue> row;
    for (const auto& d : draws) {
      if (d.kind == Draw::Choice) row.push_back(d.choices[drawChoice(g, d.choices.size())]);
      else row.push_back(numeric(c, *d.def, d.at, d.kind == Draw::Uniform ? drawUniform(g, d.a, d.b) : drawNormal(g, d.a, d.b)));
    }
    s.conditions.push_back(std::move(row));
  }
}

// Full precision, so the hash tells apart values formatValue would print alike.
std::string exactText(const KeyValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  if (const auto* xs = std::get_if<std::vector<double>>(&v)) {
    std::string t = "[";
    for (double x : *xs) t += fmt::format("{},", x);
    return t + "]";
  }
  return biomech::formatValue(v);
}

// `bound: true` computes the bound of every condition, and the bound is the
// bench's (bound/bound.h): refused up front, as `mrknee bound` refuses it.
void refuseBoundOffTheBench(const Ctx& c, const SweepSpec& s, const YAML::Node& at) {
  const auto swept = std::find(s.keys.begin(), s.keys.end(), "mode");
  for (size_t id = 0; id < s.conditions.size(); ++id) {
    const std::string mode = swept == s.keys.end() ? biomech::modeName(s.base.mode)
                                                   : std::get<std::string>(s.conditions[id][swept - s.keys.begin()]);
    if (mode != "bench")
      c.fail(at, fmt::format("bound: true: the bound is computed on the bench (mode bench), and condition {} has "
                             "mode {}", id, mode));
  }
}

// Where key is given in the sweep: its entry in grid or random keys, else set's line, else the file's start.
YAML::Node placeOf(const YAML::Node& root, const std::string& mode, const std::string& key) {
  const YAML::Node swept = mode == "random" ? root["random"]["keys"] : root[mode];
  if (swept.IsMap())
    for (const auto& kv : swept)
      if (kv.first.as<std::string>() == key) return kv.first;
  if (mode == "list" && std::find_if(swept.begin(), swept.end(), [&](const YAML::Node& row) { return row[key]; }) != swept.end())
    return swept;
  return root["set"] ? root["set"] : root;
}

// A value that can never take effect in any condition (a speed with a measured
// gait, biomech/unused_keys.h) would give rows that differ in nothing but their
// label: refused before anything runs. A sweep where some conditions use it runs,
// and the others are invalid rows that say why.
void refuseSweptValuesWithoutEffect(const Ctx& c, const SweepSpec& s, const YAML::Node& root) {
  std::string why;
  for (size_t id = 0; id < s.conditions.size(); ++id) {
    std::string bad;
    try {
      bad = biomech::valueWithoutEffect(conditionScenario(s, id));
    } catch (const InputError&) {  // a draw out of range: that condition's own row says so
      continue;
    }
    if (bad.empty()) return;
    if (why.empty()) why = bad;
  }
  if (why.empty()) return;
  const std::string key = why.substr(4, why.find(':') - 4);  // "key K: ..."
  c.fail(placeOf(root, s.mode, key), why + " (in every condition of this sweep)");
}

std::string fnv1a(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ULL;
  return fmt::format("{:016x}", h);
}

}  // namespace

namespace {
SweepSpec parseSweepText(const std::string& text, const std::string& origin, const std::string& base_dir,
                         const SweepLimits& limits);
}  // namespace

SweepSpec parseSweep(const std::string& text, const std::string& origin, const std::string& base_dir,
                     const SweepLimits& limits) {
  try {
    return parseSweepText(text, origin, base_dir, limits);
  } catch (const YAML::Exception& e) {  // e.g. a key that is a list (found by fuzz/fuzz_sweep_file.cpp)
    io::failWrongKind(origin, e);
  }
}

namespace {
SweepSpec parseSweepText(const std::string& text, const std::string& origin, const std::string& base_dir,
                         const SweepLimits& limits) {
  const Ctx c{origin, limits};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(origin + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) c.fail(root, "a sweep file is a map with base, set and one of grid, list, random");
  SweepSpec s;
  s.file = origin;
  int modes = 0;
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k == "grid" || k == "list" || k == "random") {
      s.mode = k;
      ++modes;
    } else if (k == "bound") {
      try {
        s.bound = kv.second.as<bool>();
      } catch (const YAML::Exception&) {
        c.fail(kv.second, "bound: expected true or false");
      }
    } else if (k != "base" && k != "set") {
      c.fail(kv.first, "unknown entry " + k + " (base, set, grid, list, random, bound)");
    }
  }
  if (modes != 1) c.fail(root, "a sweep has exactly one of grid, list, random");
  if (root["base"]) {
    const auto p = std::filesystem::path(base_dir) / root["base"].as<std::string>();
    s.base = loadScenario(p.lexically_normal().string());
  }
  if (root["set"]) {
    if (!root["set"].IsMap()) c.fail(root["set"], "set: expected a map of key: value");
    // Nested sections or dotted keys, checked as a scenario file is.
    io::applyKeyMap(s.base, root["set"], origin);
  }
  if (s.mode == "grid") expandGrid(c, s, root["grid"]);
  else if (s.mode == "list") expandList(c, s, root["list"]);
  else expandRandom(c, s, root["random"]);
  if (s.bound) refuseBoundOffTheBench(c, s, root["bound"]);
  refuseSweptValuesWithoutEffect(c, s, root);

  // fmt::join is avoided: with fmt 9 it trips GCC's -Wstringop-overflow.
  std::string canon = "mrknee sweep 1\n" + scenarioToYaml(s.base) + "keys:";
  for (const auto& k : s.keys) canon += " " + k;
  canon += "\n";
  for (const auto& row : s.conditions) {
    for (const auto& v : row) canon += exactText(v) + ";";
    canon += "\n";
  }
  if (s.bound) canon += "bound\n";  // only when set: the hashes of earlier sweeps stay theirs
  s.hash = fnv1a(canon);
  return s;
}
}  // namespace

SweepSpec loadSweep(const std::string& path, const SweepLimits& limits) {
  const std::string text = readInputFile(path, "sweep file");
  return parseSweep(text, path, std::filesystem::path(path).parent_path().string(), limits);
}

biomech::Scenario conditionScenario(const SweepSpec& spec, size_t id) {
  biomech::Scenario s = spec.base;
  for (size_t k = 0; k < spec.keys.size(); ++k) {
    const KeyDef& def = *biomech::findKey(spec.keys[k]);
    const std::string bad = biomech::checkValue(def, spec.conditions.at(id)[k]);
    if (!bad.empty()) throw InputError("key " + def.key + ": " + bad);
    def.set(s, spec.conditions[id][k]);
  }
  return s;
}

std::string resolvedSweepYaml(const SweepSpec& spec) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "mrknee_version" << YAML::Value << kVersion;
  out << YAML::Key << "sweep_file" << YAML::Value << spec.file;
  out << YAML::Key << "sweep_hash" << YAML::Value << spec.hash;
  out << YAML::Key << "mode" << YAML::Value << spec.mode;
  if (spec.bound) out << YAML::Key << "bound" << YAML::Value << true;
  out << YAML::Key << "conditions" << YAML::Value << spec.conditions.size();
  out << YAML::Key << "keys" << YAML::Value << YAML::Flow << spec.keys;
  out << YAML::Key << "base" << YAML::Value << YAML::Load(scenarioToYaml(spec.base));
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace mrknee::sweeps
