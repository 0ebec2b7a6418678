#include "cellfly/verify/campaign/campaign_config.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <string_view>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>
#include <variant>

#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/input/known_keys.hpp"

namespace cellfly::verify {

using nlohmann::json;
using std::literals::string_view_literals::operator""sv;

Shard parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  auto number = [&](std::string_view s, std::size_t& out) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
  };
  Shard shard;
  if (slash == std::string_view::npos || !number(text.substr(0, slash), shard.index) ||
      !number(text.substr(slash + 1), shard.count) || shard.count == 0 || shard.index >= shard.count) {
    throw std::invalid_argument("shard \"" + std::string(text) + "\" is not i/n with 0 <= i < n");
  }
  return shard;
}

std::string to_string(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

CampaignInstance campaign_instance(const CampaignConfig& c, std::size_t k) {
  if (k >= c.total_instances()) throw std::invalid_argument("campaign instance index out of range");
  return {k, c.stations[k / c.instances], core::instance_seed(c.seed, k)};
}

core::Scenario make_instance_scenario(const CampaignConfig& c, const CampaignInstance& inst) {
  core::LayoutOptions layout = c.layout;
  layout.stations = inst.stations;
  core::Scenario sc = core::generate_instance(layout, inst.seed);
  sc.name = "campaign-" + std::to_string(inst.index) + "-" + sc.name;
  sc.outage = c.outage;
  return sc;
}

void validate(const CampaignConfig& c) {
  if (c.instances == 0) throw std::invalid_argument("campaign: at least one instance per station count");
  if (c.stations.empty()) throw std::invalid_argument("campaign: at least one station count");
  for (std::size_t l : c.stations) {
    if (l == 0) throw std::invalid_argument("campaign: station counts must be positive");
  }
  if (c.methods.empty()) throw std::invalid_argument("campaign: at least one method");
  std::set<std::string> seen;
  for (const std::string& m : c.methods) {
    if (!seen.insert(m).second) throw std::invalid_argument("campaign: method \"" + m + "\" is listed twice");
    if (m.empty() || m.find_first_of(",\"#\n\r") != std::string::npos) {
      throw std::invalid_argument("campaign: bad method name \"" + m + "\"");
    }
  }
  const core::LayoutOptions& g = c.layout;
  auto positive = [](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("campaign: layout ") + what + " must be positive");
  };
  positive(g.radius, "radius");
  positive(g.width, "width");
  positive(g.height, "height");
  positive(g.isd, "isd");
  for (const auto& [limit, what] : {std::pair{c.outage.max_duration_s, "max_duration_s"},
                                    std::pair{c.outage.total_duration_s, "total_duration_s"}}) {
    if (limit && !(*limit >= 0.0 && std::isfinite(*limit))) {
      throw std::invalid_argument(std::string("campaign: outage.") + what + " must be a number >= 0 seconds");
    }
  }
  if (!(g.jitter >= 0.0)) throw std::invalid_argument("campaign: layout jitter must be non-negative");
  if (!(g.hole_probability >= 0.0 && g.hole_probability < 1.0)) {
    throw std::invalid_argument("campaign: layout hole_probability must be in [0, 1)");
  }
}

namespace {

// Every parameter of every method, with the value the config gives or its default.
json method_options_to_json(const core::MethodParameters& parameters) {
  json out = json::object();
  for (const core::ParameterSpec& spec : core::all_parameters()) {
    std::visit([&](const auto& v) { out[spec.name] = v; }, parameters.value(spec.name));
  }
  return out;
}

// A JSON value as the kind of value the parameter `name` takes; the kind and the range are
// then checked by MethodParameters::set. Unknown names are left to it too.
core::ParameterValue parameter_value(const std::string& name, const json& v) {
  const core::ParameterSpec* spec = core::find_parameter(name);
  if (spec == nullptr) return v.is_string() ? core::ParameterValue(v.get<std::string>()) : core::ParameterValue(false);
  switch (spec->kind) {
    case core::ParameterKind::Switch:
      if (v.is_boolean()) return v.get<bool>();
      break;
    case core::ParameterKind::Count:
      if (v.is_number_integer()) return v.get<long long>();
      break;
    case core::ParameterKind::Real:
      if (v.is_number()) return v.get<double>();
      break;
    case core::ParameterKind::Choice:
      if (v.is_string()) return v.get<std::string>();
      break;
  }
  return v.dump();
}

}  // namespace

json to_json(const CampaignConfig& c) {
  const core::LayoutOptions& g = c.layout;
  json doc = {
      {"instances", c.instances},
      {"stations", c.stations},
      {"seed", c.seed},
      {"methods", c.methods},
      {"layout",
       {{"type", std::string(core::to_string(g.layout))},
        {"radius", g.radius},
        {"width", g.width},
        {"height", g.height},
        {"isd", g.isd},
        {"jitter", g.jitter},
        {"hole_probability", g.hole_probability}}},
      {"method_options", method_options_to_json(c.method_options)},
  };
  // Only when given, so that the stored config of a campaign without limits is unchanged.
  if (c.outage.any()) {
    json o = json::object();
    if (c.outage.max_duration_s) o["max_duration_s"] = *c.outage.max_duration_s;
    if (c.outage.total_duration_s) o["total_duration_s"] = *c.outage.total_duration_s;
    doc["outage"] = o;
  }
  return doc;
}

namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const { throw std::invalid_argument(source_ + ": " + what); }

  // Unknown keys are errors here: a campaign is long, and a typo must not run on defaults.
  void only(const json& obj, const std::string& where, std::span<const std::string_view> keys) const {
    if (!obj.is_object())
      fail((where.empty() ? std::string("the campaign") : "\"" + where + "\"") + " must be an object");
    const std::vector<std::string> unknown = core::unknown_keys(obj, where, {keys});
    if (!unknown.empty()) fail(unknown.front());
  }

  template <class T>
  void unsigned_number(const json& obj, const char* key, T& field) const {
    if (!obj.contains(key)) return;
    const json& v = obj[key];
    if (!v.is_number_unsigned()) fail(std::string("\"") + key + "\" must be a non-negative integer");
    field = v.get<T>();
  }

  void number(const json& obj, const char* key, double& field) const {
    if (!obj.contains(key)) return;
    if (!obj[key].is_number()) fail(std::string("\"") + key + "\" must be a number");
    field = obj[key].get<double>();
  }

  void integer(const json& obj, const char* key, long& field) const {
    if (!obj.contains(key)) return;
    if (!obj[key].is_number_integer()) fail(std::string("\"") + key + "\" must be an integer");
    field = obj[key].get<long>();
  }

 private:
  std::string source_;
};

}  // namespace

CampaignConfig campaign_config_from_json(const json& doc, const std::string& source) {
  const Reader r(source);
  // shard, version and merged_from are what cellfly adds to a stored campaign.json: ignored.
  static constexpr std::array kCampaignKeys{"instances"sv,      "stations"sv, "seed"sv,  "methods"sv, "layout"sv,
                                            "method_options"sv, "outage"sv,   "shard"sv, "version"sv, "merged_from"sv};
  r.only(doc, "", kCampaignKeys);
  CampaignConfig c;
  r.unsigned_number(doc, "instances", c.instances);
  r.unsigned_number(doc, "seed", c.seed);
  if (doc.contains("stations")) {
    const json& s = doc["stations"];
    if (!s.is_array() || s.empty()) r.fail("\"stations\" must be a non-empty array of positive integers");
    c.stations.clear();
    for (const json& v : s) {
      if (!v.is_number_unsigned() || v.get<std::size_t>() == 0) r.fail("\"stations\" must hold positive integers");
      c.stations.push_back(v.get<std::size_t>());
    }
  }
  if (doc.contains("methods")) {
    const json& m = doc["methods"];
    if (!m.is_array() || m.empty()) r.fail("\"methods\" must be a non-empty array of names");
    c.methods.clear();
    for (const json& v : m) {
      if (!v.is_string()) r.fail("\"methods\" must hold strings");
      c.methods.push_back(v.get<std::string>());
    }
  }
  if (doc.contains("layout")) {
    const json& g = doc["layout"];
    static constexpr std::array kLayoutKeys{"type"sv, "radius"sv, "width"sv,           "height"sv,
                                            "isd"sv,  "jitter"sv, "hole_probability"sv};
    r.only(g, "layout", kLayoutKeys);
    if (g.contains("type")) {
      if (!g["type"].is_string()) r.fail("\"layout.type\" must be \"uniform\" or \"hex\"");
      try {
        c.layout.layout = core::parse_layout(g["type"].get<std::string>());
      } catch (const std::invalid_argument& e) {
        r.fail(e.what());
      }
    }
    r.number(g, "radius", c.layout.radius);
    r.number(g, "width", c.layout.width);
    r.number(g, "height", c.layout.height);
    r.number(g, "isd", c.layout.isd);
    r.number(g, "jitter", c.layout.jitter);
    r.number(g, "hole_probability", c.layout.hole_probability);
  }
  if (doc.contains("method_options")) {
    const json& m = doc["method_options"];
    if (!m.is_object()) r.fail("\"method_options\" must be an object");
    for (const auto& [key, value] : m.items()) {
      try {
        c.method_options.set(key, parameter_value(key, value));
      } catch (const std::invalid_argument& e) {
        r.fail(std::string("method_options: ") + e.what());
      }
    }
  }
  if (doc.contains("outage")) {
    const json& o = doc["outage"];
    static constexpr std::array kOutageKeys{"max_duration_s"sv, "total_duration_s"sv};
    r.only(o, "outage", kOutageKeys);
    for (const auto& [key, field] : {std::pair{"max_duration_s", &c.outage.max_duration_s},
                                     std::pair{"total_duration_s", &c.outage.total_duration_s}}) {
      if (!o.contains(key)) continue;
      const double seconds = o[key].is_number() ? o[key].get<double>() : -1.0;
      if (!(seconds >= 0.0) || !std::isfinite(seconds)) {
        r.fail(std::string("\"outage.") + key + "\" must be a number >= 0 seconds");
      }
      *field = seconds;
    }
  }
  try {
    validate(c);
  } catch (const std::invalid_argument& e) {
    r.fail(e.what());
  }
  return c;
}

}  // namespace cellfly::verify
