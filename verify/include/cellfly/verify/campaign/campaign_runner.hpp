#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cellfly/verify/campaign/campaign_config.hpp"
#include "cellfly/verify/campaign/campaign_row.hpp"
#include "cellfly/verify/campaign/method_runners.hpp"
#include "cellfly/verify/campaign/progress_meter.hpp"

namespace cellfly::verify {

struct CampaignRunOptions {
  unsigned threads = 1;
  Shard shard;
  bool resume = false;                                       ///< continue the campaign stored in the folder
  const std::atomic<bool>* stop = nullptr;                   ///< when set to true: finish running pairs, start no more
  std::function<void(const ProgressSnapshot&)> on_progress;  ///< after each pair (serialised)
  std::function<void(const std::string&)> on_warning;        ///< a method's failure, and the like
};

struct CampaignOutcome {
  std::size_t pairs_total = 0;    ///< (instance, method) pairs of the shard
  std::size_t pairs_done = 0;     ///< in results.csv now
  std::size_t pairs_resumed = 0;  ///< found done when the run started
  std::size_t failures = 0;       ///< rows with status limit or error
  bool complete = false;
  bool interrupted = false;
};

/// Runs a campaign into folder `out`: campaign.json (the config and shard), results.csv (rows
/// appended and flushed as they complete, rewritten sorted by instance then method, with the
/// gap column, when the run ends) and summary.json. Rows depend only on the config: not on the
/// thread count, the shard split or the order of completion.
/// Without `resume` the folder must not hold a campaign; with it, the stored campaign must match
/// `config` and `shard`, and the pairs already in results.csv are skipped.
/// Throws std::invalid_argument on a bad config or unknown method (before any work).
CampaignOutcome run_campaign(const CampaignConfig& config, const std::filesystem::path& out,
                             const MethodRunners& runners, const CampaignRunOptions& options);

/// The stored config of a campaign folder (its campaign.json) and its shard.
struct StoredCampaign {
  CampaignConfig config;
  Shard shard;
};
StoredCampaign read_stored_campaign(const std::filesystem::path& folder);

/// Combines shard folders of one campaign into `out`, a folder identical to an unsharded run's
/// (up to time_s and the header's host and date). The shards must share the config and count
/// and be distinct; rows seen twice must agree. Returns the outcome (complete when every pair
/// of the campaign is present). Throws std::invalid_argument on mismatched shards, before
/// anything is written; `before_writing` runs once every shard has been read and checked
/// (e.g. to create `out`).
CampaignOutcome merge_campaigns(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                                const std::function<void(const std::string&)>& on_warning = {},
                                const std::function<void()>& before_writing = {});

}  // namespace cellfly::verify
