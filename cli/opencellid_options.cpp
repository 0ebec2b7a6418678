#include "opencellid_options.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "cellfly/core/input/opencellid_scenario.hpp"
#include "cli_support.hpp"

namespace cellfly::cli {

namespace {

std::vector<std::uint32_t> code_list(const std::vector<std::string>& values, const std::string& option) {
  std::vector<std::uint32_t> out;
  for (const std::string& v : values) {
    std::uint32_t code = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), code);
    if (v.empty() || ec != std::errc() || end != v.data() + v.size()) {
      throw UsageError(option + " " + v + ": expected non-negative integer codes, e.g. " + option + " 262,263");
    }
    out.push_back(code);
  }
  return out;
}

}  // namespace

void OpenCellidOptionSet::add_to(CLI::App& cmd, const std::string& group) {
  cmd.add_option("--radio", radios_, "keep these radio technologies: GSM, UMTS, CDMA, LTE, NR (e.g. LTE,NR)")
      ->delimiter(',')
      ->group(group);
  cmd.add_option("--mcc", mcc_, "keep these mobile country codes (e.g. 262,232)")->delimiter(',')->group(group);
  cmd.add_option("--net", net_, "keep these network (operator) codes, the MNC (e.g. 1,2)")
      ->delimiter(',')
      ->group(group);
  cmd.add_option("--bbox", bbox_, "keep cells in LON0,LAT0,LON1,LAT1 (degrees; LON0 > LON1 crosses the antimeridian)")
      ->delimiter(',')
      ->expected(4)
      ->group(group);
  cmd.add_option("--merge-distance", merge_distance_,
                 "cells at most this far apart (m) are the sectors of one site: one station (0: identical positions)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, core::kMaxMergeDistance))
      ->group(group);
  CLI::Option* link =
      cmd.add_option("--link", link_, "every station's link model: free-space (the paper's), rma-av, uma-av, umi-av")
          ->capture_default_str()
          ->check(CLI::IsMember({"free-space", "rma-av", "uma-av", "umi-av"}))
          ->group(group);
  cmd.add_option("--altitude", altitude_, "the UAV's altitude for --link, m (link.uav_altitude, default 90)")
      ->group(group);
  cmd.add_option("--carrier-ghz", carrier_ghz_, "carrier frequency for --link, GHz (link.carrier_ghz, default 2)")
      ->group(group);
  cmd.add_option("--coverage-probability", coverage_probability_,
                 "3GPP models: the probability the radius guarantees (link.coverage_probability, default 0.95)")
      ->group(group);
  CLI::Option* radius =
      cmd.add_option("--radius", radius_, "one coverage radius for every station, m, instead of --link")
          ->check(positive_number())
          ->group(group);
  CLI::Option* range =
      cmd.add_flag("--range-as-radius", range_as_radius_,
                   "take each station's radius from OpenCelliD's range column (the extent of the "
                   "measurements a cell was seen in, not its coverage; cells with range 0 are dropped)")
          ->group(group);
  radius->excludes(range);
  radius->excludes(link);
  range->excludes(link);
}

core::OpenCellidOptions OpenCellidOptionSet::reader(bool strict) const {
  core::OpenCellidOptions o;
  for (const std::string& r : radios_) {
    const std::optional<core::Radio> radio = core::parse_radio(r);
    if (!radio) throw UsageError("--radio " + r + ": expected GSM, UMTS, CDMA, LTE or NR");
    o.filter.radios.push_back(*radio);
  }
  o.filter.mcc = code_list(mcc_, "--mcc");
  o.filter.net = code_list(net_, "--net");
  if (!bbox_.empty()) {
    const core::LonLatBox box{bbox_[0], bbox_[1], bbox_[2], bbox_[3]};
    for (const double v : bbox_) {
      if (!std::isfinite(v)) throw UsageError("--bbox: the numbers must be finite");
    }
    if (std::abs(box.lon0) > 180.0 || std::abs(box.lon1) > 180.0 || std::abs(box.lat0) > 90.0 ||
        std::abs(box.lat1) > 90.0) {
      throw UsageError("--bbox LON0,LAT0,LON1,LAT1: longitudes must be in [-180, 180], latitudes in [-90, 90]");
    }
    if (!(box.lat0 < box.lat1)) throw UsageError("--bbox LON0,LAT0,LON1,LAT1: LAT0 must be below LAT1");
    o.filter.bbox = box;
  }
  o.filter.require_range = range_as_radius_;
  o.merge_distance_m = merge_distance_;
  o.strict = strict;
  return o;
}

core::ImportCoverage OpenCellidOptionSet::coverage() const {
  core::ImportCoverage c;
  c.radius = radius_;
  c.range_as_radius = range_as_radius_;
  if ((radius_ || range_as_radius_) && (altitude_ || carrier_ghz_ || coverage_probability_)) {
    throw UsageError("--altitude, --carrier-ghz and --coverage-probability set the --link budget: not with " +
                     std::string(radius_ ? "--radius" : "--range-as-radius"));
  }
  c.link = {{"model", link_}};
  if (altitude_) c.link["uav_altitude"] = *altitude_;
  if (carrier_ghz_) c.link["carrier_ghz"] = *carrier_ghz_;
  if (coverage_probability_) c.link["coverage_probability"] = *coverage_probability_;
  return c;
}

core::Scenario read_opencellid_scenario(const std::string& path, const OpenCellidOptionSet& options, bool strict,
                                        std::ostream& report) {
  const core::ImportCoverage coverage = options.coverage();
  const core::CellNetwork network = core::read_opencellid(path, options.reader(strict));
  core::Scenario sc =
      core::cell_network_scenario(network, coverage, {}, std::filesystem::path(path).stem().string(), path);
  report << core::report_text(network.report);
  return sc;
}

}  // namespace cellfly::cli
