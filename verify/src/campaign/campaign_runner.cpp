#include "cellfly/verify/campaign/campaign_runner.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "cellfly/core/io/atomic_file.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/verify/campaign/campaign_summary.hpp"

#ifndef CELLFLY_VERSION
#define CELLFLY_VERSION "unknown"
#endif

namespace cellfly::verify {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kConfigFile = "campaign.json";
constexpr const char* kResultsFile = "results.csv";
constexpr const char* kSummaryFile = "summary.json";

using PairKey = std::pair<std::size_t, std::string>;

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

json stored_json(const CampaignConfig& c, const Shard& shard, const std::vector<fs::path>& merged_from) {
  json doc = to_json(c);
  doc["shard"] = to_string(shard);
  doc["version"] = CELLFLY_VERSION;
  if (!merged_from.empty()) {
    json list = json::array();
    for (const fs::path& p : merged_from) list.push_back(p.string());
    doc["merged_from"] = list;
  }
  return doc;
}

std::size_t shard_instances(const CampaignConfig& c, const Shard& shard) {
  const std::size_t n = c.total_instances();
  return n / shard.count + (shard.index < n % shard.count ? 1 : 0);
}

std::string header(const CampaignConfig& c, const Shard& shard, std::size_t rows, std::size_t expected) {
  std::ostringstream os;
  os << "# cellfly campaign results\n";
  os << "# version: " << CELLFLY_VERSION << '\n';
  os << "# seed: " << c.seed << '\n';
  os << "# host: " << host_name() << '\n';
  os << "# date: " << utc_now() << '\n';
  os << "# shard: " << to_string(shard) << '\n';
  os << "# options: " << to_json(c).dump() << '\n';
  os << "# rows: " << rows << " of " << expected << (rows >= expected ? " (complete)" : " (incomplete)") << '\n';
  std::string refs;
  for (const std::string& m : global_optimum_methods()) refs += (refs.empty() ? "" : ", ") + m;
  os << "# gap: (length - best " << refs << " length of the instance) / that length; empty when none ran\n";
  if (c.outage.any()) {
    os << "# outage gap: rows of outage, outage-dp against the outage length of the instance\n";
  }
  os << "# load: pandas.read_csv(path, comment='#')\n";
  os << campaign_csv_columns() << '\n';
  return os.str();
}

/// Sorts, fills the gaps and writes results.csv and summary.json (atomically).
void write_final(const fs::path& out, const CampaignConfig& c, const Shard& shard, std::vector<CampaignRow> rows,
                 std::size_t expected) {
  sort_rows(rows, c.methods);
  fill_gaps(rows);
  std::string text = header(c, shard, rows.size(), expected);
  for (const CampaignRow& r : rows) text += to_csv_line(r) + '\n';
  core::write_file_atomically(out / kResultsFile, text);
  nlohmann::ordered_json summary = {{"version", CELLFLY_VERSION}, {"seed", c.seed},
                                    {"shard", to_string(shard)},  {"rows", rows.size()},
                                    {"expected_rows", expected},  {"complete", rows.size() >= expected}};
  summary.update(summarise(rows, c.methods));
  core::write_file_atomically(out / kSummaryFile, summary.dump(2) + "\n");
}

/// Checks that a stored row belongs to this campaign and shard.
void check_row(const CampaignRow& r, const CampaignConfig& c, const Shard& shard, const std::string& where) {
  if (r.instance >= c.total_instances() || !shard.contains(r.instance) ||
      std::find(c.methods.begin(), c.methods.end(), r.method) == c.methods.end()) {
    throw std::invalid_argument(where + ": row (instance " + std::to_string(r.instance) + ", method " + r.method +
                                ") is not part of campaign shard " + to_string(shard));
  }
  const CampaignInstance inst = campaign_instance(c, r.instance);
  if (r.seed != inst.seed || r.stations != inst.stations) {
    throw std::invalid_argument(where + ": row of instance " + std::to_string(r.instance) +
                                " has another seed or L than the campaign's");
  }
}

CampaignRow run_pair(const CampaignConfig& c, const CampaignInstance& inst, const core::Scenario* scenario,
                     const std::string& method, const MethodRunner& runner,
                     const std::function<void(const std::string&)>& warn) {
  CampaignRow row;
  row.instance = inst.index;
  row.seed = inst.seed;
  row.stations = inst.stations;
  row.layout = std::string(core::to_string(c.layout.layout));
  row.method = method;
  row.outage_max_limit_s = c.outage.max_duration_s;
  row.outage_total_limit_s = c.outage.total_duration_s;
  const auto t0 = std::chrono::steady_clock::now();
  auto failed = [&](const char* status, const std::string& what) {
    row.status = status;
    if (warn) warn("instance " + std::to_string(inst.index) + ", " + method + ": " + status + ": " + what);
  };
  if (scenario == nullptr) {
    failed("error", "the instance could not be generated");
    return row;
  }
  try {
    const MethodRun run = runner(*scenario);
    row.status = std::string(core::to_string(run.result.status));
    row.feasible = run.result.feasible();
    if (run.result.feasible()) row.length = run.result.length;
    row.certified_gap = run.certified_gap;
    row.iterations = run.result.stats.iterations;
    row.sequences = run.result.stats.sequences_evaluated;
    if (run.result.feasible() && run.result.outage) {
      row.outage_max_s = run.result.outage->max_duration;
      row.outage_total_s = run.result.outage->total_duration;
    }
  } catch (const core::LimitError& e) {
    failed("limit", e.what());
  } catch (const std::exception& e) {
    failed("error", e.what());
  }
  row.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return row;
}

}  // namespace

StoredCampaign read_stored_campaign(const fs::path& folder) {
  const fs::path file = folder / kConfigFile;
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(folder.string() + ": no " + kConfigFile + " (not a campaign folder)");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(file.string() + ": not valid JSON");
  }
  StoredCampaign s;
  s.config = campaign_config_from_json(doc, file.string());
  if (doc.contains("shard")) {
    if (!doc["shard"].is_string()) throw std::invalid_argument(file.string() + ": \"shard\" must be \"i/n\"");
    s.shard = parse_shard(doc["shard"].get<std::string>());
  }
  return s;
}

CampaignOutcome run_campaign(const CampaignConfig& c, const fs::path& out, const MethodRunners& runners,
                             const CampaignRunOptions& o) {
  validate(c);
  runners.require(c.methods);
  if (o.shard.count == 0 || o.shard.index >= o.shard.count) throw std::invalid_argument("campaign: bad shard");
  const fs::path results = out / kResultsFile;
  const bool stored = fs::exists(out / kConfigFile);

  std::vector<CampaignRow> rows;
  if (o.resume && stored) {
    const StoredCampaign s = read_stored_campaign(out);
    if (to_json(s.config) != to_json(c)) {
      throw std::invalid_argument(out.string() + " holds a different campaign: stored " + to_json(s.config).dump() +
                                  ", requested " + to_json(c).dump());
    }
    if (!(s.shard == o.shard)) {
      throw std::invalid_argument(out.string() + " holds shard " + to_string(s.shard) + ", not " + to_string(o.shard));
    }
    if (fs::exists(results)) {
      std::set<PairKey> seen;
      for (CampaignRow& r : read_campaign_csv(results.string()).rows) {
        check_row(r, c, o.shard, results.string());
        if (seen.insert({r.instance, r.method}).second) rows.push_back(std::move(r));
      }
    }
  } else if (o.resume && fs::exists(results)) {
    throw std::invalid_argument(out.string() + " has results.csv but no campaign.json: it cannot be resumed");
  } else if (stored || fs::exists(results)) {
    throw std::invalid_argument(out.string() +
                                " already holds a campaign: pass --resume to continue it, or choose another --out");
  }

  CampaignOutcome outcome;
  outcome.pairs_total = shard_instances(c, o.shard) * c.methods.size();
  outcome.pairs_resumed = rows.size();
  core::write_file_atomically(out / kConfigFile, stored_json(c, o.shard, {}).dump(2) + "\n");
  write_final(out, c, o.shard, rows, outcome.pairs_total);

  std::set<PairKey> done;
  for (const CampaignRow& r : rows) done.insert({r.instance, r.method});
  std::vector<std::size_t> todo;
  for (std::size_t k = o.shard.index; k < c.total_instances(); k += o.shard.count) {
    for (const std::string& m : c.methods) {
      if (!done.count({k, m})) {
        todo.push_back(k);
        break;
      }
    }
  }

  std::ofstream journal(results, std::ios::app | std::ios::binary);
  if (!journal) throw core::OutputError(results.string() + ": cannot be written");
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  const auto started = std::chrono::steady_clock::now();
  auto stopped = [&] { return o.stop != nullptr && o.stop->load(); };

  auto record = [&](CampaignRow row) {
    const std::lock_guard<std::mutex> lock(mutex);
    journal << to_csv_line(row) << '\n';
    journal.flush();
    rows.push_back(std::move(row));
    if (o.on_progress) {
      o.on_progress({rows.size(), outcome.pairs_total, outcome.pairs_resumed,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()});
    }
  };
  auto warn = [&](const std::string& message) {
    if (!o.on_warning) return;
    const std::lock_guard<std::mutex> lock(mutex);
    o.on_warning(message);
  };

  auto worker = [&] {
    for (;;) {
      if (stopped()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      const CampaignInstance inst = campaign_instance(c, todo[i]);
      std::optional<core::Scenario> scenario;
      try {
        scenario = make_instance_scenario(c, inst);
      } catch (const std::exception& e) {
        warn("instance " + std::to_string(inst.index) + ": " + e.what());
      }
      for (const std::string& m : c.methods) {
        if (done.count({inst.index, m})) continue;  // read-only after the start: no lock needed
        if (stopped()) return;
        record(run_pair(c, inst, scenario ? &*scenario : nullptr, m, runners.at(m), warn));
      }
    }
  };

  const unsigned threads =
      std::max(1u, std::min<unsigned>(o.threads, static_cast<unsigned>(std::max<std::size_t>(todo.size(), 1))));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  journal.close();

  outcome.failures = static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [](const CampaignRow& r) { return !r.feasible; }));
  outcome.pairs_done = rows.size();
  outcome.complete = rows.size() >= outcome.pairs_total;
  outcome.interrupted = !outcome.complete && stopped();
  write_final(out, c, o.shard, std::move(rows), outcome.pairs_total);
  return outcome;
}

CampaignOutcome merge_campaigns(const std::vector<fs::path>& shards, const fs::path& out,
                                const std::function<void(const std::string&)>& on_warning,
                                const std::function<void()>& before_writing) {
  if (shards.empty()) throw std::invalid_argument("campaign merge: no shard folders given");
  if (fs::exists(out / kConfigFile) || fs::exists(out / kResultsFile)) {
    throw std::invalid_argument(out.string() + " already holds a campaign: merge into a new folder");
  }
  std::optional<CampaignConfig> config;
  std::size_t count = 0;
  std::set<std::size_t> indices;
  std::map<PairKey, CampaignRow> merged;
  for (const fs::path& dir : shards) {
    const StoredCampaign s = read_stored_campaign(dir);
    if (!config) {
      config = s.config;
      count = s.shard.count;
    } else if (to_json(s.config) != to_json(*config)) {
      throw std::invalid_argument(dir.string() + " belongs to another campaign than " + shards.front().string());
    } else if (s.shard.count != count) {
      throw std::invalid_argument(dir.string() + " is shard " + to_string(s.shard) + ", the others are of " +
                                  std::to_string(count));
    }
    if (!indices.insert(s.shard.index).second) {
      throw std::invalid_argument("shard " + to_string(s.shard) + " is given twice (" + dir.string() + ")");
    }
    const fs::path results = dir / kResultsFile;
    if (!fs::exists(results)) {
      if (on_warning) on_warning(dir.string() + ": no results.csv");
      continue;
    }
    const CampaignCsv csv = read_campaign_csv(results.string());
    if (csv.truncated_tail && on_warning) on_warning(results.string() + ": an unfinished last line was dropped");
    for (const CampaignRow& r : csv.rows) {
      check_row(r, *config, s.shard, results.string());
      const auto [it, inserted] = merged.emplace(PairKey{r.instance, r.method}, r);
      if (!inserted && !it->second.same_result(r)) {
        throw std::invalid_argument(results.string() + ": instance " + std::to_string(r.instance) + ", " + r.method +
                                    " differs from the same pair in another shard");
      }
    }
  }
  if (indices.size() < count && on_warning) {
    std::string missing;
    for (std::size_t i = 0; i < count; ++i) {
      if (!indices.count(i)) missing += (missing.empty() ? "" : ", ") + to_string(Shard{i, count});
    }
    on_warning("shards missing: " + missing);
  }
  std::vector<CampaignRow> rows;
  rows.reserve(merged.size());
  for (auto& [key, row] : merged) rows.push_back(std::move(row));
  CampaignOutcome outcome;
  outcome.pairs_total = config->total_pairs();
  outcome.pairs_done = rows.size();
  outcome.failures = static_cast<std::size_t>(
      std::count_if(rows.begin(), rows.end(), [](const CampaignRow& r) { return !r.feasible; }));
  outcome.complete = rows.size() >= outcome.pairs_total;
  if (before_writing) before_writing();
  core::write_file_atomically(out / kConfigFile, stored_json(*config, Shard{}, shards).dump(2) + "\n");
  write_final(out, *config, Shard{}, std::move(rows), outcome.pairs_total);
  return outcome;
}

}  // namespace cellfly::verify
