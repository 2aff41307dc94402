#pragma once
// Shard results on disk: DIR/<kind>-shard-K-of-N.json holds the spec, the shard and its run
// records. Merging reads the shard files of one or more folders (e.g. one per Slurm array task,
// or one shared folder), checks they are one campaign split completely, and returns all records.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/campaign/campaign_runs.hpp"

namespace hri::campaign {

std::string shardFileName(const std::string& kind, const Shard& shard);
// "" or an error naming the file.
std::string writeShardFile(const std::string& dir, const CampaignSpec& spec, const Shard& shard,
                           const std::vector<RunRecord>& records, double wall_s);

struct MergedShards {
  CampaignSpec spec;
  std::vector<RunRecord> records;
  int shards = 0;
  double wall_s_sum = 0;  // the shards' own wall times, added up
};
// False + error if a folder has no shard files of this kind, the shards disagree on the spec or
// on N, a shard is missing or twice, or a run is missing, twice or out of range.
bool mergeShards(const std::vector<std::string>& dirs, const std::string& kind,
                 MergedShards& merged, std::string& error);

}  // namespace hri::campaign
