// The one conversion from YAML to scenario keys (issue 24): a scenario file,
// --set, a sweep's `set:`, its grid, list and random values all go through it,
// so they accept and reject the same things with the same messages
// ("FILE:LINE: key K: ...", bad input, exit status 2).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "biomech/scenario.h"
#include "biomech/scenario_keys.h"

namespace mrknee::io {

// The key written into every resolved scenario; accepted and ignored on input.
inline constexpr const char* kVersionKey = "mrknee_version";

// "origin:line" of a node (1-based line).
std::string yamlPlace(const std::string& origin, const YAML::Mark& mark);
// Throws InputError "origin:line: key K: what", the line being the node's.
[[noreturn]] void failAtKey(const std::string& origin, const YAML::Node& node, const std::string& key,
                            const std::string& what);
// Throws InputError for a key the table does not have, with a did-you-mean.
[[noreturn]] void failUnknownKey(const std::string& origin, const YAML::Node& node, const std::string& key);

// A yaml-cpp conversion error (a list or a section where a key, a name or a file
// name, a word, belongs: `[1, 2]: 3`) as the InputError of bad input, naming the
// place; the parsers catch it at their door so that it never escapes as exit 1.
[[noreturn]] void failWrongKind(const std::string& origin, const YAML::Exception& e);

// A YAML value as the key's kind (number, integer, bool, word, list), checked
// against the key's range.
biomech::KeyValue keyValueOf(const biomech::KeyDef& def, const YAML::Node& node, const std::string& origin);

// Applies a map of keys over s: nested sections ("damper: {tau_s: 0.02}") or
// dotted keys ("damper.tau_s: 0.02") at any level. A key given twice in one map,
// a section given a value, an unknown key and a bad value are errors; the
// version key of a resolved scenario is accepted and ignored.
void applyKeyMap(biomech::Scenario& s, const YAML::Node& map, const std::string& origin, const std::string& prefix = "");

}  // namespace mrknee::io
