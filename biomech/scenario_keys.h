// The scenario's keys: one table that names every key, its unit, its range and
// where it lives in Scenario. The YAML loader, --set, `scenario show` and sweeps
// all go through it, so a key exists in one place only.
#pragma once

#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "biomech/scenario.h"

namespace mrknee::biomech {

enum class KeyKind { Real, Int, Bool, Text, Vec2, Vec3 };

// A value as the user writes it (in the key's unit).
using KeyValue = std::variant<double, long long, bool, std::string, std::vector<double>>;

struct KeyDef {
  std::string key;
  KeyKind kind;
  std::string doc;
  double min, max;                   // inclusive range, in the key's unit (Real, Int)
  std::vector<std::string> choices;  // Text: the allowed values
  std::function<void(Scenario&, const KeyValue&)> set;
  std::function<KeyValue(const Scenario&)> get;
  // A further check of the value beyond kind and range: "" or what is wrong.
  std::function<std::string(const KeyValue&)> check = {};
};

const std::vector<KeyDef>& scenarioKeys();
const KeyDef* findKey(const std::string& key);
// The closest known key, for a did-you-mean hint ("" when nothing is close).
std::string closestKey(const std::string& key);
// The closest of a key's allowed values, for a did-you-mean hint on a mistyped value ("" when none is close).
std::string closestChoice(const std::string& word, const std::vector<std::string>& choices);

// Checks the value against the key's kind and range; returns "" or what is wrong
// ("expected ..., found ...").
std::string checkValue(const KeyDef& def, const KeyValue& v);
std::string formatValue(const KeyValue& v);

}  // namespace mrknee::biomech
