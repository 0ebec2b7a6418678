#include "cellfly/core/scenario_json.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cellfly/core/geodetic/lonlat_scenario.hpp"
#include "cellfly/core/input/known_keys.hpp"
#include "cellfly/core/link_budget.hpp"
#include "cellfly/core/scenario_limits.hpp"

namespace cellfly::core {

namespace {

using nlohmann::json;

std::string format(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// A string from the file, quoted for a one-line message (control characters escaped).
std::string quote_for_message(const std::string& text) {
  std::string out = "\"";
  for (const char c : text.substr(0, 80)) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + (text.size() > 80 ? "...\"" : "\"");
}

std::string type_name(const json& v) {
  // JSON has no NaN or infinity: encoders write them as null.
  if (v.is_null()) return "null (NaN and infinite values are not allowed)";
  return v.type_name();
}

using std::literals::string_view_literals::operator""sv;

// The keys of each object of the format (docs/cli.md "Scenario files"), and spellings users
// write for them that edit distance alone would not suggest.
constexpr std::array kTopKeys{"name"sv,  "description"sv, "stations"sv, "radius"sv, "radii"sv,       "link"sv,
                              "start"sv, "goal"sv,        "queries"sv,  "uav"sv,    "coordinates"sv, "outage"sv};
constexpr std::array kTopAliases{std::pair{"r"sv, "radius"sv},         std::pair{"range"sv, "radius"sv},
                                 std::pair{"gbs"sv, "stations"sv},     std::pair{"source"sv, "start"sv},
                                 std::pair{"destination"sv, "goal"sv}, std::pair{"target"sv, "goal"sv}};
constexpr std::array kStationKeys{"id"sv, "x"sv, "y"sv, "radius"sv, "link"sv};
constexpr std::array kStationAliases{std::pair{"r"sv, "radius"sv}, std::pair{"name"sv, "id"sv}};
constexpr std::array kUavKeys{"speed"sv, "max_speed"sv, "P0"sv,  "Pi"sv, "U_tip"sv,
                              "v0"sv,    "d0"sv,        "rho"sv, "s"sv,  "A"sv};
constexpr std::array kUavAliases{std::pair{"vmax"sv, "max_speed"sv}, std::pair{"v_max"sv, "max_speed"sv},
                                 std::pair{"Vmax"sv, "max_speed"sv}, std::pair{"cruise_speed"sv, "speed"sv},
                                 std::pair{"v"sv, "speed"sv}};
constexpr std::array kLinkKeys{"model"sv,        "snr_ref_db"sv,       "snr_min_db"sv,      "uav_altitude"sv,
                               "gbs_height"sv,   "carrier_ghz"sv,      "margin_db"sv,       "coverage_probability"sv,
                               "tx_power_dbm"sv, "antenna_gain_dbi"sv, "noise_figure_db"sv, "bandwidth_mhz"sv};
constexpr std::array kLinkAliases{std::pair{"gamma0"sv, "snr_ref_db"sv},  std::pair{"s_min"sv, "snr_min_db"sv},
                                  std::pair{"H"sv, "uav_altitude"sv},     std::pair{"altitude"sv, "uav_altitude"sv},
                                  std::pair{"Hg"sv, "gbs_height"sv},      std::pair{"channel"sv, "model"sv},
                                  std::pair{"fc"sv, "carrier_ghz"sv},     std::pair{"frequency"sv, "carrier_ghz"sv},
                                  std::pair{"power"sv, "tx_power_dbm"sv}, std::pair{"margin"sv, "margin_db"sv}};
constexpr std::array kQueryKeys{"start"sv, "goal"sv};

class Reader {
 public:
  Reader(std::string source, InputWarnings& warnings) : source_(std::move(source)), warnings_(&warnings) {}

  [[noreturn]] void fail(const std::string& what) const { throw ScenarioError(source_ + ": " + what); }

  // Unknown keys of `obj` (at JSON path `path`, "" for the top level): warnings, or errors when strict.
  void keys(const json& obj, std::string_view path, const KnownKeys& known) const {
    for (const std::string& message : unknown_keys(obj, path, known)) warnings_->add(source_, message);
  }

  double number(const json& v, const std::string& where) const {
    if (!v.is_number()) fail(where + " must be a number, got " + type_name(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(where + " must be finite, got " + format(x));
    return x;
  }

  double coordinate(const json& v, const std::string& where) const {
    const double x = number(v, where);
    if (std::abs(x) > kMaxCoordinate) {
      fail(where + " = " + format(x) + " is out of range (|x| <= 1e9 m)");
    }
    return x;
  }

  double positive(const json& v, const std::string& where) const {
    const double x = number(v, where);
    if (!(x > 0.0)) fail(where + " must be positive, got " + format(x));
    return x;
  }

  double radius(const json& v, const std::string& where) const { return checked_radius(positive(v, where), where); }

  double checked_radius(double r, const std::string& where) const {
    if (r < kMinRadius || r > kMaxRadius) {
      fail(where + " = " + format(r) + " m is out of range (1e-3 m <= radius <= 1e9 m)");
    }
    return r;
  }

  double bounded(const json& v, const std::string& where, double limit) const {
    const double x = number(v, where);
    if (std::abs(x) > limit) fail(where + " = " + format(x) + " is out of range (|x| <= " + format(limit) + ")");
    return x;
  }

  Vec2 point(const json& v, const std::string& where) const {
    if (!v.is_array()) fail(where + " must be [x, y], got " + type_name(v));
    if (v.size() != 2) fail(where + " must be [x, y], got an array of " + std::to_string(v.size()));
    return {coordinate(v[0], where + "[0]"), coordinate(v[1], where + "[1]")};
  }

  const json& object(const json& v, const std::string& where) const {
    if (!v.is_object()) fail(where + " must be an object, got " + type_name(v));
    return v;
  }

 private:
  std::string source_;
  InputWarnings* warnings_;
};

// A "link" object (`where`: "link" or "stations[i].link") over `base`: the keys it gives
// replace base's, the rest stay.
LinkBudget read_link(const json& link, const std::string& where, const LinkBudget& base, const Reader& r) {
  r.object(link, where);
  r.keys(link, where, {kLinkKeys, kLinkAliases});
  LinkBudget budget = base;
  auto at = [&](const char* key) { return where + "." + key; };
  auto set = [&](const char* key, double& field, double limit) {
    if (link.contains(key)) field = r.bounded(link[key], at(key), limit);
  };
  if (link.contains("model")) {
    const json& m = link["model"];
    std::optional<Channel> channel;
    if (m.is_string()) channel = parse_channel(m.get<std::string>());
    if (!channel) {
      r.fail(at("model") + " must be one of \"free-space\", \"rma-av\", \"uma-av\", \"umi-av\", got " +
             (m.is_string() ? quote_for_message(m.get<std::string>()) : type_name(m)));
    }
    budget.channel = *channel;
  }
  set("snr_ref_db", budget.snr_ref_db, kMaxDecibels);
  set("snr_min_db", budget.snr_min_db, kMaxDecibels);
  set("uav_altitude", budget.uav_altitude, kMaxCoordinate);
  set("gbs_height", budget.gbs_height, kMaxCoordinate);
  if (link.contains("carrier_ghz")) {
    budget.carrier_ghz = r.positive(link["carrier_ghz"], at("carrier_ghz"));
    if (budget.carrier_ghz > 100.0)
      r.fail(at("carrier_ghz") + " = " + format(budget.carrier_ghz) + " is out of range (0 < fc <= 100 GHz)");
  }
  if (link.contains("margin_db")) {
    budget.margin_db = r.bounded(link["margin_db"], at("margin_db"), kMaxDecibels);
    if (budget.margin_db < 0.0) r.fail(at("margin_db") + " must not be negative, got " + format(budget.margin_db));
  }
  if (link.contains("coverage_probability")) {
    budget.coverage_probability = r.number(link["coverage_probability"], at("coverage_probability"));
    if (!(budget.coverage_probability > 0.0 && budget.coverage_probability < 1.0)) {
      r.fail(at("coverage_probability") + " must be in (0, 1), got " + format(budget.coverage_probability));
    }
  }
  const bool gives_power = link.contains("tx_power_dbm") || link.contains("antenna_gain_dbi") ||
                           link.contains("noise_figure_db") || link.contains("bandwidth_mhz");
  if (gives_power && link.contains("snr_ref_db")) {
    r.fail(where +
           ": give either snr_ref_db or the transmit budget (tx_power_dbm, antenna_gain_dbi, noise_figure_db, "
           "bandwidth_mhz), not both");
  }
  if (link.contains("snr_ref_db")) budget.power.reset();
  if (gives_power) {
    TransmitPower power = budget.power.value_or(TransmitPower{});
    set("tx_power_dbm", power.tx_power_dbm, kMaxDecibels);
    set("antenna_gain_dbi", power.antenna_gain_dbi, kMaxDecibels);
    set("noise_figure_db", power.noise_figure_db, kMaxDecibels);
    if (link.contains("bandwidth_mhz")) {
      power.bandwidth_mhz = r.positive(link["bandwidth_mhz"], at("bandwidth_mhz"));
      if (power.bandwidth_mhz > 1e6)
        r.fail(at("bandwidth_mhz") + " = " + format(power.bandwidth_mhz) + " is out of range (<= 1e6 MHz)");
    }
    budget.power = power;
  }
  if (budget.power) budget.snr_ref_db = budget.power->snr_ref_db(budget.carrier_ghz);
  if (budget.channel == Channel::FreeSpace && link.contains("coverage_probability")) {
    r.fail(at("coverage_probability") +
           " applies to the 3GPP models (rma-av, uma-av, umi-av); the free-space model has no fading");
  }
  if (const auto error = height_error(budget.channel, budget.uav_altitude)) r.fail(where + ": " + *error);
  return budget;
}

// The radius `budget` gives, or the loader's error; `owner` ("" or "stations[i]: ") prefixes it.
double link_radius(const LinkBudget& budget, const std::string& owner, const Reader& r) {
  const auto radius = budget.coverage_radius();
  if (!radius && budget.channel == Channel::FreeSpace) {
    const double reach = std::pow(10.0, (budget.snr_ref_db - budget.snr_min_db - budget.margin_db) / 10.0);
    const double dh = budget.uav_altitude - budget.gbs_height;
    r.fail(owner + "the link budget gives no coverage at the UAV's altitude: gamma0 / s_min = " + format(reach) +
           " m^2 <= (H - Hg)^2 = " + format(dh * dh) + " m^2" + (budget.margin_db > 0.0 ? " (with the margin)" : ""));
  }
  if (!radius) {
    r.fail(owner + "the link budget gives no coverage at the UAV's altitude: P(snr >= " +
           format(budget.snr_min_db + budget.margin_db) + " dB) = " + format(budget.coverage_probability_at(0.0)) +
           " above the station, below coverage_probability = " + format(budget.coverage_probability));
  }
  return r.checked_radius(*radius, owner + "the link budget's coverage radius");
}

// The scenario-wide radius: "radius", or the radius of "link" (then links[0]).
struct SharedRadius {
  std::optional<double> radius;
  LinkBudget link;  ///< the scenario's budget (defaults without "link"), the base of the stations'
  bool from_link = false;
};

SharedRadius shared_radius(const json& doc, const Reader& r) {
  const bool has_radius = doc.contains("radius");
  const bool has_link = doc.contains("link");
  if (has_radius && has_link) r.fail("give either \"radius\" or \"link\", not both");
  SharedRadius out;
  if (has_radius) out.radius = r.radius(doc["radius"], "radius");
  if (has_link) {
    out.link = read_link(doc["link"], "link", LinkBudget{}, r);
    out.radius = link_radius(out.link, "", r);
    out.from_link = true;
  }
  return out;
}

// Resolved budgets, each distinct one stored once in Scenario::links.
class LinkTable {
 public:
  explicit LinkTable(std::vector<LinkBudget>& links) : links_(links) {}
  // The index of `budget` in links, and its radius.
  std::pair<int, double> add(const LinkBudget& budget, const std::string& owner, const Reader& r) {
    const auto found = index_.find(budget);
    if (found != index_.end()) return found->second;
    const double radius = link_radius(budget, owner, r);
    links_.push_back(budget);
    const std::pair<int, double> entry{static_cast<int>(links_.size() - 1), radius};
    index_.emplace(budget, entry);
    return entry;
  }

 private:
  std::vector<LinkBudget>& links_;
  std::map<LinkBudget, std::pair<int, double>> index_;
};

void read_uav(const json& doc, const Reader& r, UavParams& uav) {
  if (!doc.contains("uav")) return;
  const json& u = r.object(doc["uav"], "uav");
  r.keys(u, "uav", {kUavKeys, kUavAliases});
  auto set = [&](const char* key, double& field) {
    if (u.contains(key)) field = r.positive(u[key], std::string("uav.") + key);
  };
  set("speed", uav.speed);
  set("max_speed", uav.max_speed);
  EnergyParams& e = uav.energy;
  set("P0", e.blade_profile_power);
  set("Pi", e.induced_power);
  set("U_tip", e.tip_speed);
  set("v0", e.mean_induced_velocity);
  set("d0", e.fuselage_drag_ratio);
  set("rho", e.air_density);
  set("s", e.rotor_solidity);
  set("A", e.rotor_disc_area);
  if (uav.speed > uav.max_speed) {
    r.fail("uav.speed (" + format(uav.speed) + ") exceeds uav.max_speed (" + format(uav.max_speed) + ")");
  }
}

// "outage": {"max_duration_s": .., "total_duration_s": ..}, seconds >= 0 (docs/outage.md).
void read_outage(const json& doc, const Reader& r, OutageLimits& outage) {
  if (!doc.contains("outage")) return;
  const json& o = r.object(doc["outage"], "outage");
  for (const auto& [key, value] : o.items()) {
    std::optional<double>* field = key == "max_duration_s"     ? &outage.max_duration_s
                                   : key == "total_duration_s" ? &outage.total_duration_s
                                                               : nullptr;
    if (field == nullptr) r.fail("unknown key outage." + key + " (known: max_duration_s, total_duration_s)");
    const double x = r.bounded(value, "outage." + key, kMaxCoordinate);
    if (x < 0.0) r.fail("outage." + key + " must be >= 0 seconds, got " + format(x));
    *field = x;
  }
}

Station read_station(const json& s, std::size_t i, const json* radii, const SharedRadius& common, LinkTable& links,
                     const Reader& r) {
  const std::string where = "stations[" + std::to_string(i) + "]";
  Station st;
  st.id = "g";
  st.id += std::to_string(i);  // not "g" + ...: GCC 12 warns falsely (-Wrestrict) on that
  std::optional<double> radius;
  if (s.is_array()) {
    if (s.size() != 2) r.fail(where + " must be [x, y], got an array of " + std::to_string(s.size()));
    st.position = r.point(s, where);
  } else if (s.is_object()) {
    r.keys(s, where, {kStationKeys, kStationAliases});
    if (!s.contains("x")) r.fail(where + " has no \"x\"");
    if (!s.contains("y")) r.fail(where + " has no \"y\"");
    st.position = {r.coordinate(s["x"], where + ".x"), r.coordinate(s["y"], where + ".y")};
    if (s.contains("id")) {
      if (!s["id"].is_string()) r.fail(where + ".id must be a string, got " + type_name(s["id"]));
      st.id = s["id"].get<std::string>();
      if (st.id.empty()) r.fail(where + ".id is empty");
    }
    if (s.contains("radius") && s.contains("link")) r.fail(where + ": give either \"radius\" or \"link\", not both");
    if (s.contains("radius")) radius = r.radius(s["radius"], where + ".radius");
    if (s.contains("link")) {
      const auto [k, own] = links.add(read_link(s["link"], where + ".link", common.link, r), where + ": ", r);
      st.link = k;
      radius = own;
    }
  } else {
    r.fail(where + " must be [x, y] or an object with \"x\" and \"y\", got " + type_name(s));
  }
  if (!radius && radii != nullptr) radius = r.radius((*radii)[i], "radii[" + std::to_string(i) + "]");
  if (!radius && common.from_link) st.link = 0;
  if (!radius) radius = common.radius;
  if (!radius) r.fail("no coverage radius for " + where + ": give \"radius\", \"radii\" or \"link\"");
  st.radius = *radius;
  return st;
}

// "planar" (metres, the default) or "lonlat" ([longitude, latitude] in degrees).
std::string read_coordinates(const json& doc, const Reader& r) {
  if (!doc.contains("coordinates")) return "planar";
  const json& c = doc["coordinates"];
  if (!c.is_string()) r.fail("coordinates must be \"planar\" or \"lonlat\", got " + type_name(c));
  const std::string kind = c.get<std::string>();
  if (kind != "planar" && kind != "lonlat") {
    r.fail("coordinates must be \"planar\" or \"lonlat\", got " + quote_for_message(kind));
  }
  return kind;
}

// Doubles near |x| are ulp(|x|) apart; once that step is more than half the membership slack
// of the smallest disk, answers written back in these coordinates cannot be checked against
// that disk (docs/numerics.md).
void check_precision(const Scenario& sc, const Reader& r) {
  double reach = std::max(sc.start.cwiseAbs().maxCoeff(), sc.goal.cwiseAbs().maxCoeff());
  for (const Query& q : sc.queries) {
    reach = std::max({reach, q.start.cwiseAbs().maxCoeff(), q.goal.cwiseAbs().maxCoeff()});
  }
  double smallest = sc.stations.front().radius;
  for (const Station& s : sc.stations) {
    reach = std::max(reach, s.position.cwiseAbs().maxCoeff());
    smallest = std::min(smallest, s.radius);
  }
  const double step = std::nextafter(reach, std::numeric_limits<double>::infinity()) - reach;
  const double tolerance = geometry::slack(smallest);
  if (step > 0.5 * tolerance) {
    r.fail("coordinates reach " + format(reach) + " m, where doubles are " + format(step) +
           " m apart: too coarse for the " + format(tolerance) + " m tolerance of the smallest radius (" +
           format(smallest) + " m); move the origin nearer the stations");
  }
}

// The one-line reason nlohmann gives, without its "[json.exception...] " prefix.
std::string short_reason(const std::string& what) {
  const auto at = what.find("] ");
  return at == std::string::npos ? what : what.substr(at + 2);
}

// NaN, Infinity and their spellings are common in hand-edited or script-written files.
bool is_non_finite_word(std::string_view text, std::size_t at) {
  if (at >= text.size()) at = text.size() == 0 ? 0 : text.size() - 1;
  std::size_t lo = at;
  std::size_t hi = at;
  auto alpha = [&](std::size_t k) { return std::isalpha(static_cast<unsigned char>(text[k])) != 0; };
  if (text.empty() || !alpha(at)) return false;
  while (lo > 0 && alpha(lo - 1)) --lo;
  while (hi + 1 < text.size() && alpha(hi + 1)) ++hi;
  std::string word(text.substr(lo, hi - lo + 1));
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return word == "nan" || word == "inf" || word == "infinity";
}

json parse_document(std::string_view text, const Reader& r, const char* expected = "a JSON object") {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    r.fail(std::string("empty file (expected ") + expected + ")");
  }
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // e.byte is the 1-based offset of the last character read.
    if (e.byte > 0 && is_non_finite_word(text, e.byte - 1)) {
      r.fail("not valid JSON: NaN and Infinity are not JSON numbers (" + short_reason(e.what()) + ")");
    }
    r.fail("not valid JSON: " + short_reason(e.what()));
  } catch (const json::out_of_range& e) {
    r.fail("a number is out of the range of a double: " + short_reason(e.what()));
  } catch (const json::exception& e) {
    r.fail("not valid JSON: " + short_reason(e.what()));
  }
}

// An array of {"start": [x, y], "goal": [x, y]}, located as `where` in messages.
std::vector<Query> read_queries(const json& list, const std::string& where, const Reader& r) {
  if (!list.is_array()) {
    r.fail(where + " must be an array of {\"start\": [x, y], \"goal\": [x, y]}, got " + type_name(list));
  }
  if (list.empty()) r.fail(where + " is empty: at least one query is needed");
  if (list.size() > kMaxQueries) {
    r.fail("too many queries (" + std::to_string(list.size()) + " > 1,000,000)");
  }
  std::vector<Query> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    const json& q = list[i];
    if (!q.is_object()) r.fail(at + " must be an object with \"start\" and \"goal\", got " + type_name(q));
    r.keys(q, at, {kQueryKeys});
    if (!q.contains("start")) r.fail(at + " has no \"start\"");
    if (!q.contains("goal")) r.fail(at + " has no \"goal\"");
    out.push_back({r.point(q["start"], at + ".start"), r.point(q["goal"], at + ".goal")});
  }
  return out;
}

// The file's text, at most max_bytes; `kind` ("scenario file", ...) names it in messages.
std::string read_capped(const std::filesystem::path& path, std::size_t max_bytes, const std::string& kind) {
  const std::string name = path.string();
  std::error_code ec;
  if (path.empty()) throw ScenarioError("no " + kind + " given (empty path)");
  if (!std::filesystem::exists(path, ec)) throw ScenarioError(name + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw ScenarioError(name + ": is a directory, not a " + kind);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(name + ": cannot be read (permission denied?)");
  // Read at most the cap (plus one byte to detect more): pipes and devices have no size.
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      const std::string cap =
          max_bytes % (1u << 20) == 0 ? std::to_string(max_bytes >> 20) + " MiB" : std::to_string(max_bytes) + " bytes";
      throw ScenarioError(name + ": larger than " + cap + ", too large for a " + kind);
    }
  }
  if (in.bad()) throw ScenarioError(name + ": read error");
  return text;
}

}  // namespace

Scenario parse_scenario(std::string_view json_text, const std::string& source) {
  InputWarnings ignored;
  return parse_scenario(json_text, source, ignored);
}

Scenario parse_scenario(std::string_view json_text, const std::string& source, InputWarnings& warnings) {
  const Reader r(source, warnings);
  const json doc = parse_document(json_text, r);
  if (!doc.is_object()) r.fail("the top level must be a JSON object, got " + type_name(doc));
  r.keys(doc, "", {kTopKeys, kTopAliases});

  Scenario sc;
  const bool lonlat = read_coordinates(doc, r) == "lonlat";
  if (doc.contains("name")) {
    if (!doc["name"].is_string()) r.fail("name must be a string, got " + type_name(doc["name"]));
    sc.name = doc["name"].get<std::string>();
  }

  if (!doc.contains("stations")) r.fail("missing \"stations\"");
  const json& stations = doc["stations"];
  if (!stations.is_array()) r.fail("stations must be an array, got " + type_name(stations));
  if (stations.empty()) r.fail("stations is empty: at least one station is needed");
  if (stations.size() > kMaxStations) {
    r.fail("too many stations (" + std::to_string(stations.size()) + " > 1,000,000)");
  }

  const SharedRadius common = shared_radius(doc, r);
  LinkTable links(sc.links);
  if (common.from_link) (void)links.add(common.link, "", r);  // links[0]
  const json* radii = nullptr;
  if (doc.contains("radii")) {
    radii = &doc["radii"];
    if (!radii->is_array()) r.fail("radii must be an array, got " + type_name(*radii));
    if (radii->size() != stations.size()) {
      r.fail("radii has " + std::to_string(radii->size()) + " entries for " + std::to_string(stations.size()) +
             " stations");
    }
  }

  std::map<std::string, std::size_t> first_with_id;
  sc.stations.reserve(stations.size());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    Station st = read_station(stations[i], i, radii, common, links, r);
    const auto [it, fresh] = first_with_id.emplace(st.id, i);
    if (!fresh) {
      r.fail("duplicate station id " + quote_for_message(st.id) + " (stations[" + std::to_string(it->second) +
             "] and stations[" + std::to_string(i) + "])");
    }
    sc.stations.push_back(std::move(st));
  }

  if (!doc.contains("start")) r.fail("missing \"start\"");
  if (!doc.contains("goal")) r.fail("missing \"goal\"");
  sc.start = r.point(doc["start"], "start");
  sc.goal = r.point(doc["goal"], "goal");
  if (doc.contains("queries")) sc.queries = read_queries(doc["queries"], "queries", r);
  if (lonlat) project_lonlat_scenario(sc, source);
  read_uav(doc, r, sc.uav);
  read_outage(doc, r, sc.outage);
  check_precision(sc, r);
  return sc;
}

Scenario load_scenario(const std::filesystem::path& path) { return load_scenario(path, kMaxScenarioBytes); }

Scenario load_scenario(const std::filesystem::path& path, std::size_t max_bytes) {
  InputWarnings ignored;
  return load_scenario(path, ignored, max_bytes);
}

Scenario load_scenario(const std::filesystem::path& path, InputWarnings& warnings, std::size_t max_bytes) {
  Scenario sc = parse_scenario(read_capped(path, max_bytes, "scenario file"), path.string(), warnings);
  if (sc.name.empty()) sc.name = path.stem().string();
  return sc;
}

std::vector<Query> parse_queries(std::string_view json_text, const std::string& source) {
  InputWarnings ignored;
  return parse_queries(json_text, source, ignored);
}

std::vector<Query> parse_queries(std::string_view json_text, const std::string& source, InputWarnings& warnings) {
  const Reader r(source, warnings);
  const json doc = parse_document(json_text, r, "a JSON array");
  if (!doc.is_array()) {
    r.fail("the top level must be an array of {\"start\": [x, y], \"goal\": [x, y]}, got " + type_name(doc));
  }
  return read_queries(doc, "queries", r);
}

std::vector<Query> load_queries(const std::filesystem::path& path) {
  InputWarnings ignored;
  return load_queries(path, ignored);
}

std::vector<Query> load_queries(const std::filesystem::path& path, InputWarnings& warnings) {
  return parse_queries(read_capped(path, kMaxScenarioBytes, "queries file"), path.string(), warnings);
}

std::string scenario_to_json(const Scenario& sc) {
  json doc;
  doc["name"] = sc.name;
  // A lon/lat scenario is written back in lon/lat.
  auto given = [&](const Vec2& p) { return sc.projection ? sc.projection->to_lonlat(p) : p; };
  if (sc.projection) doc["coordinates"] = "lonlat";
  json stations = json::array();
  for (const Station& s : sc.stations) {
    const Vec2 p = given(s.position);
    stations.push_back({{"id", s.id}, {"x", p.x()}, {"y", p.y()}, {"radius", s.radius}});
  }
  doc["stations"] = stations;
  doc["start"] = {given(sc.start).x(), given(sc.start).y()};
  doc["goal"] = {given(sc.goal).x(), given(sc.goal).y()};
  if (!sc.queries.empty()) {
    json queries = json::array();
    for (const Query& q : sc.queries) {
      const Vec2 s = given(q.start);
      const Vec2 g = given(q.goal);
      queries.push_back({{"start", {s.x(), s.y()}}, {"goal", {g.x(), g.y()}}});
    }
    doc["queries"] = queries;
  }
  const EnergyParams& e = sc.uav.energy;
  doc["uav"] = {{"speed", sc.uav.speed},       {"max_speed", sc.uav.max_speed}, {"P0", e.blade_profile_power},
                {"Pi", e.induced_power},       {"U_tip", e.tip_speed},          {"v0", e.mean_induced_velocity},
                {"d0", e.fuselage_drag_ratio}, {"rho", e.air_density},          {"s", e.rotor_solidity},
                {"A", e.rotor_disc_area}};
  if (sc.outage.max_duration_s) doc["outage"]["max_duration_s"] = *sc.outage.max_duration_s;
  if (sc.outage.total_duration_s) doc["outage"]["total_duration_s"] = *sc.outage.total_duration_s;
  return doc.dump(2, ' ', false, json::error_handler_t::replace);
}

}  // namespace cellfly::core
