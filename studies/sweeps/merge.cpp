// Merging the shard directories of one sweep into the results.csv a single
// unsharded run would have written, byte for byte (`mrknee merge`).
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "base/errors.h"
#include "io/outputs.h"
#include "studies/sweeps/engine.h"

namespace mrknee::sweeps {

namespace fs = std::filesystem;

MergeSummary mergeShards(const std::vector<std::string>& dirs, const std::string& out_file,
                         const std::function<void(const std::string&)>& warn) {
  MergeSummary sum;
  std::string hash, first_dir;
  size_t count = 0;
  std::vector<std::string> keys;
  std::map<size_t, ConditionRecord> rows;
  for (const auto& d : dirs) {
    if (!fs::exists(d)) throw InputError(d + ": no such directory");
    // `merge out/*` also matches out/results.csv (a first merge's) and the like: skip, but say so.
    if (!fs::is_directory(d)) {
      if (warn) warn(d + ": not a directory, not a shard; skipped");
      continue;
    }
    if (!fs::exists(fs::path(d) / "sweep.yaml")) {
      if (warn) warn(d + ": no sweep.yaml, not a sweep directory; skipped");
      continue;
    }
    YAML::Node y;
    try {
      y = YAML::LoadFile((fs::path(d) / "sweep.yaml").string());
      if (hash.empty()) {
        hash = y["sweep_hash"].as<std::string>(), count = y["conditions"].as<size_t>();
        keys = y["keys"].as<std::vector<std::string>>(), first_dir = d;
      }
    } catch (const YAML::Exception& e) {
      throw InputError(d + "/sweep.yaml: not a sweep description: " + e.what());
    }
    if (y["sweep_hash"].as<std::string>() != hash)
      throw InputError(fmt::format("{}: a different sweep from {} (sweep_hash {} against {}); refusing to merge", d,
                                   first_dir, y["sweep_hash"].as<std::string>(), hash));
    for (auto& [id, c] : readConditions(d, hash))
      if (id < count) rows.emplace(id, std::move(c));  // a condition in two shards is the same either way
  }
  if (hash.empty()) throw InputError("merge: none of the directories is a sweep directory (no sweep.yaml)");
  if (rows.size() != count) {
    std::string missing;  // the first few, enough to find the shard
    for (size_t id = 0, n = 0; id < count && n < 10; ++id)
      if (!rows.count(id)) missing += (n++ ? ", " : "") + std::to_string(id);
    throw InputError(fmt::format("merge: {} of {} conditions are missing (ids {}...); run their shards, or resume them",
                                 count - rows.size(), count, missing));
  }
  fs::path first = fs::path(first_dir).lexically_normal();
  if (!first.has_filename()) first = first.parent_path();  // "out/a/" -> "out/a"
  sum.out_file = !out_file.empty() ? out_file : (fs::absolute(first).parent_path() / "results.csv").string();
  io::writeFileAtomically(sum.out_file, resultsCsv(keys, rows));
  sum.conditions = count;
  return sum;
}

}  // namespace mrknee::sweeps
