#include "cellfly/verify/campaign/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace cellfly::verify {

using json = nlohmann::ordered_json;

double quantile_sorted(const std::vector<double>& x, double p) {
  if (x.empty()) throw std::invalid_argument("quantile of no values");
  const double h = (static_cast<double>(x.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= x.size()) return x.back();
  return x[lo] + (h - static_cast<double>(lo)) * (x[lo + 1] - x[lo]);
}

json distribution(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  if (values.empty()) return nullptr;
  std::sort(values.begin(), values.end());
  return {{"count", values.size()},
          {"min", values.front()},
          {"median", quantile_sorted(values, 0.5)},
          {"p95", quantile_sorted(values, 0.95)},
          {"max", values.back()}};
}

namespace {

json method_summary(const std::vector<const CampaignRow*>& rows) {
  std::size_t feasible = 0;
  std::size_t infeasible = 0;
  std::size_t failed = 0;
  std::vector<double> gap;
  std::vector<double> certified;
  std::vector<double> time;
  for (const CampaignRow* r : rows) {
    if (!r->feasible) {
      ++failed;
    } else if (*r->feasible) {
      ++feasible;
    } else {
      ++infeasible;
    }
    if (r->gap) gap.push_back(*r->gap);
    if (r->certified_gap) certified.push_back(*r->certified_gap);
    time.push_back(r->time_s);
  }
  return {{"rows", rows.size()},         {"feasible", feasible},
          {"infeasible", infeasible},    {"failed", failed},
          {"gap", distribution(gap)},    {"certified_gap", distribution(certified)},
          {"time_s", distribution(time)}};
}

json per_method(const std::vector<const CampaignRow*>& rows, const std::vector<std::string>& order) {
  std::map<std::string, std::vector<const CampaignRow*>> by_method;
  for (const CampaignRow* r : rows) by_method[r->method].push_back(r);
  json out = json::object();
  for (const std::string& m : order) {
    if (by_method.count(m)) out[m] = method_summary(by_method[m]);
  }
  for (const auto& [m, list] : by_method) {
    if (!out.contains(m)) out[m] = method_summary(list);
  }
  return out;
}

}  // namespace

json summarise(const std::vector<CampaignRow>& rows, const std::vector<std::string>& order) {
  std::vector<const CampaignRow*> all;
  std::map<std::size_t, std::vector<const CampaignRow*>> by_stations;
  for (const CampaignRow& r : rows) {
    all.push_back(&r);
    by_stations[r.stations].push_back(&r);
  }
  json stations = json::array();
  for (const auto& [l, list] : by_stations) stations.push_back({{"L", l}, {"methods", per_method(list, order)}});
  return {{"methods", per_method(all, order)}, {"by_stations", stations}};
}

}  // namespace cellfly::verify
