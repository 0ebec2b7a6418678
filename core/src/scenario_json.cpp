#include "cellfly/core/scenario_json.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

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

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const { throw ScenarioError(source_ + ": " + what); }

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
};

std::optional<double> link_radius(const json& link, const Reader& r) {
  r.object(link, "link");
  LinkBudget budget;
  auto set = [&](const char* key, double& field, double limit) {
    if (link.contains(key)) field = r.bounded(link[key], std::string("link.") + key, limit);
  };
  set("snr_ref_db", budget.snr_ref_db, kMaxDecibels);
  set("snr_min_db", budget.snr_min_db, kMaxDecibels);
  set("uav_altitude", budget.uav_altitude, kMaxCoordinate);
  set("gbs_height", budget.gbs_height, kMaxCoordinate);
  const auto radius = budget.coverage_radius();
  if (!radius) {
    const double reach = std::pow(10.0, (budget.snr_ref_db - budget.snr_min_db) / 10.0);
    const double dh = budget.uav_altitude - budget.gbs_height;
    r.fail("the link budget gives no coverage at the UAV's altitude: gamma0 / s_min = " + format(reach) +
           " m^2 <= (H - Hg)^2 = " + format(dh * dh) + " m^2");
  }
  return r.checked_radius(*radius, "the link budget's coverage radius");
}

std::optional<double> shared_radius(const json& doc, const Reader& r) {
  const bool has_radius = doc.contains("radius");
  const bool has_link = doc.contains("link");
  if (has_radius && has_link) r.fail("give either \"radius\" or \"link\", not both");
  if (has_radius) return r.radius(doc["radius"], "radius");
  if (has_link) return link_radius(doc["link"], r);
  return std::nullopt;
}

void read_uav(const json& doc, const Reader& r, UavParams& uav) {
  if (!doc.contains("uav")) return;
  const json& u = r.object(doc["uav"], "uav");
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

Station read_station(const json& s, std::size_t i, const json* radii, std::optional<double> common,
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
    if (!s.contains("x")) r.fail(where + " has no \"x\"");
    if (!s.contains("y")) r.fail(where + " has no \"y\"");
    st.position = {r.coordinate(s["x"], where + ".x"), r.coordinate(s["y"], where + ".y")};
    if (s.contains("id")) {
      if (!s["id"].is_string()) r.fail(where + ".id must be a string, got " + type_name(s["id"]));
      st.id = s["id"].get<std::string>();
      if (st.id.empty()) r.fail(where + ".id is empty");
    }
    if (s.contains("radius")) radius = r.radius(s["radius"], where + ".radius");
  } else {
    r.fail(where + " must be [x, y] or an object with \"x\" and \"y\", got " + type_name(s));
  }
  if (!radius && radii != nullptr) radius = r.radius((*radii)[i], "radii[" + std::to_string(i) + "]");
  if (!radius) radius = common;
  if (!radius) r.fail("no coverage radius for " + where + ": give \"radius\", \"radii\" or \"link\"");
  st.radius = *radius;
  return st;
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
      const std::string cap = max_bytes % (1u << 20) == 0 ? std::to_string(max_bytes >> 20) + " MiB"
                                                           : std::to_string(max_bytes) + " bytes";
      throw ScenarioError(name + ": larger than " + cap + ", too large for a " + kind);
    }
  }
  if (in.bad()) throw ScenarioError(name + ": read error");
  return text;
}

}  // namespace

Scenario parse_scenario(std::string_view json_text, const std::string& source) {
  const Reader r(source);
  const json doc = parse_document(json_text, r);
  if (!doc.is_object()) r.fail("the top level must be a JSON object, got " + type_name(doc));

  Scenario sc;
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

  const std::optional<double> common = shared_radius(doc, r);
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
    Station st = read_station(stations[i], i, radii, common, r);
    const auto [it, fresh] = first_with_id.emplace(st.id, i);
    if (!fresh) {
      r.fail("duplicate station id " + quote_for_message(st.id) + " (stations[" + std::to_string(it->second) + "] and stations[" +
             std::to_string(i) + "])");
    }
    sc.stations.push_back(std::move(st));
  }

  if (!doc.contains("start")) r.fail("missing \"start\"");
  if (!doc.contains("goal")) r.fail("missing \"goal\"");
  sc.start = r.point(doc["start"], "start");
  sc.goal = r.point(doc["goal"], "goal");
  if (doc.contains("queries")) sc.queries = read_queries(doc["queries"], "queries", r);
  read_uav(doc, r, sc.uav);
  read_outage(doc, r, sc.outage);
  check_precision(sc, r);
  return sc;
}

Scenario load_scenario(const std::filesystem::path& path) { return load_scenario(path, kMaxScenarioBytes); }

Scenario load_scenario(const std::filesystem::path& path, std::size_t max_bytes) {
  Scenario sc = parse_scenario(read_capped(path, max_bytes, "scenario file"), path.string());
  if (sc.name.empty()) sc.name = path.stem().string();
  return sc;
}

std::vector<Query> parse_queries(std::string_view json_text, const std::string& source) {
  const Reader r(source);
  const json doc = parse_document(json_text, r, "a JSON array");
  if (!doc.is_array()) {
    r.fail("the top level must be an array of {\"start\": [x, y], \"goal\": [x, y]}, got " + type_name(doc));
  }
  return read_queries(doc, "queries", r);
}

std::vector<Query> load_queries(const std::filesystem::path& path) {
  return parse_queries(read_capped(path, kMaxScenarioBytes, "queries file"), path.string());
}

std::string scenario_to_json(const Scenario& sc) {
  json doc;
  doc["name"] = sc.name;
  json stations = json::array();
  for (const Station& s : sc.stations) {
    stations.push_back({{"id", s.id}, {"x", s.position.x()}, {"y", s.position.y()}, {"radius", s.radius}});
  }
  doc["stations"] = stations;
  doc["start"] = {sc.start.x(), sc.start.y()};
  doc["goal"] = {sc.goal.x(), sc.goal.y()};
  if (!sc.queries.empty()) {
    json queries = json::array();
    for (const Query& q : sc.queries) {
      queries.push_back({{"start", {q.start.x(), q.start.y()}}, {"goal", {q.goal.x(), q.goal.y()}}});
    }
    doc["queries"] = queries;
  }
  const EnergyParams& e = sc.uav.energy;
  doc["uav"] = {{"speed", sc.uav.speed},       {"max_speed", sc.uav.max_speed},
                {"P0", e.blade_profile_power}, {"Pi", e.induced_power},
                {"U_tip", e.tip_speed},        {"v0", e.mean_induced_velocity},
                {"d0", e.fuselage_drag_ratio}, {"rho", e.air_density},
                {"s", e.rotor_solidity},       {"A", e.rotor_disc_area}};
  if (sc.outage.max_duration_s) doc["outage"]["max_duration_s"] = *sc.outage.max_duration_s;
  if (sc.outage.total_duration_s) doc["outage"]["total_duration_s"] = *sc.outage.total_duration_s;
  return doc.dump(2, ' ', false, json::error_handler_t::replace);
}

}  // namespace cellfly::core
