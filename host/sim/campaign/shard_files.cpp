#include "sim/campaign/shard_files.hpp"

#include <filesystem>
#include <fstream>
#include <set>

namespace hri::campaign {

std::string shardFileName(const std::string& kind, const Shard& shard) {
  return kind + "-shard-" + std::to_string(shard.k) + "-of-" + std::to_string(shard.n) + ".json";
}

std::string writeShardFile(const std::string& dir, const CampaignSpec& spec, const Shard& shard,
                           const std::vector<RunRecord>& records, double wall_s) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return dir + ": " + ec.message();
  nlohmann::json runs = nlohmann::json::array();
  for (const RunRecord& r : records) runs.push_back(recordJson(r));
  const nlohmann::json j = {{"spec", specJson(spec)},
                            {"shard", {{"k", shard.k}, {"n", shard.n}}},
                            {"runs", runs},
                            {"timing", {{"wall_s", wall_s}}}};
  const std::string path = dir + "/" + shardFileName(spec.kind, shard);
  // Written next to the final name and renamed: a half-written shard is never merged.
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp);
    if (!out) return tmp + ": cannot open for writing";
    out << j.dump() << '\n';
    out.flush();
    if (!out) return tmp + ": write failed";
  }
  std::filesystem::rename(tmp, path, ec);
  return ec ? path + ": " + ec.message() : "";
}

bool mergeShards(const std::vector<std::string>& dirs, const std::string& kind,
                 MergedShards& merged, std::string& error) {
  merged = MergedShards{};
  nlohmann::json spec_json;
  int n = 0;
  std::set<int> seen_shards;
  const std::string prefix = kind + "-shard-";
  for (const std::string& dir : dirs) {
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind(prefix, 0) == 0 && entry.path().extension() == ".json") {
        files.push_back(entry.path());
      }
    }
    if (ec) {
      error = dir + ": " + ec.message();
      return false;
    }
    if (files.empty()) {
      error = dir + ": no " + prefix + "*.json files";
      return false;
    }
    for (const std::filesystem::path& file : files) {
      const std::string where = file.string();
      std::ifstream in(file);
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(in);
        const int k = j.at("shard").at("k").get<int>(), shard_n = j.at("shard").at("n").get<int>();
        if (spec_json.is_null()) {
          spec_json = j.at("spec");
          n = shard_n;
          if (!specFromJson(spec_json, merged.spec, error)) {
            error = where + ": " + error;
            return false;
          }
        } else if (j.at("spec") != spec_json) {
          error = where + ": a different campaign (spec) than the other shards";
          return false;
        }
        if (shard_n != n || k < 1 || k > n) {
          error = where + ": shard " + std::to_string(k) + "/" + std::to_string(shard_n) +
                  " does not fit N = " + std::to_string(n);
          return false;
        }
        if (!seen_shards.insert(k).second) {
          error = where + ": shard " + std::to_string(k) + " given twice";
          return false;
        }
        for (const nlohmann::json& r : j.at("runs")) {
          RunRecord rec;
          if (!recordFromJson(r, rec, error)) {
            error = where + ": " + error;
            return false;
          }
          merged.records.push_back(rec);
        }
        merged.wall_s_sum += j.at("timing").at("wall_s").get<double>();
      } catch (const nlohmann::json::exception& e) {
        error = where + ": " + e.what();
        return false;
      }
    }
  }
  if (static_cast<int>(seen_shards.size()) != n) {
    for (int k = 1; k <= n; ++k) {
      if (!seen_shards.count(k)) {
        error = "shard " + std::to_string(k) + "/" + std::to_string(n) + " is missing";
        return false;
      }
    }
  }
  const long per_group = merged.spec.runs_per_group;
  const long groups = static_cast<long>(merged.spec.groups.size());
  std::vector<char> have(static_cast<std::size_t>(per_group * groups), 0);
  for (const RunRecord& r : merged.records) {
    const long g = static_cast<long>(r.group) * per_group + r.run;
    if (r.group < 0 || r.group >= groups || r.run < 0 || r.run >= per_group ||
        have[static_cast<std::size_t>(g)]++) {
      error = "run " + std::to_string(r.run) + " of group " + std::to_string(r.group) +
              " is out of range or in two shards";
      return false;
    }
  }
  if (merged.records.size() != have.size()) {
    error = "the shards hold " + std::to_string(merged.records.size()) + " runs, the campaign " +
            std::to_string(have.size());
    return false;
  }
  merged.shards = n;
  return true;
}

}  // namespace hri::campaign
