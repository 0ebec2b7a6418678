#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/planner_registry.hpp"

namespace cellfly::verify {

/// A disjoint slice of a campaign: the instances whose index k has k % count == index.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  [[nodiscard]] bool contains(std::size_t instance) const { return instance % count == index; }
  friend bool operator==(const Shard&, const Shard&) = default;
};
/// "i/n" with 0 <= i < n; throws std::invalid_argument otherwise.
Shard parse_shard(std::string_view text);
std::string to_string(const Shard& shard);

/// What defines a campaign's rows (threads and shards do not).
struct CampaignConfig {
  std::size_t instances = 20;                 ///< per station count
  std::vector<std::size_t> stations{10, 20};  ///< the L values, in order
  core::LayoutOptions layout;                 ///< layout kind and geometry (its `stations` is ignored)
  std::uint64_t seed = 1;
  std::vector<std::string> methods{"paper"};  ///< in the order of the rows
  core::MethodParameters method_options;      ///< every method reads its own
  /// Outage limits given to every instance (the config's "outage", or --max-outage /
  /// --total-outage): the outage methods plan within them, the others ignore them.
  core::OutageLimits outage;

  [[nodiscard]] std::size_t total_instances() const { return instances * stations.size(); }
  [[nodiscard]] std::size_t total_pairs() const { return total_instances() * methods.size(); }
};

/// Instance k of a campaign: L = stations[k / instances], seed = core::instance_seed(seed, k).
struct CampaignInstance {
  std::size_t index = 0;
  std::size_t stations = 0;
  std::uint64_t seed = 0;
};
CampaignInstance campaign_instance(const CampaignConfig& config, std::size_t index);
core::Scenario make_instance_scenario(const CampaignConfig& config, const CampaignInstance& instance);

/// Throws std::invalid_argument naming the first problem (no instances, no stations, an
/// empty method list or a repeated method, a bad geometry).
void validate(const CampaignConfig& config);

/// The config as JSON: instances, stations, seed, methods, layout {...}, method_options {...},
/// and outage {...} when a limit is given.
nlohmann::json to_json(const CampaignConfig& config);
/// Reads a config object; missing keys keep the defaults, unknown keys are an error (the keys
/// cellfly itself adds to a stored campaign.json - shard, version, merged_from - are ignored).
/// Throws std::invalid_argument naming `source` and the key.
CampaignConfig campaign_config_from_json(const nlohmann::json& doc, const std::string& source);

}  // namespace cellfly::verify
