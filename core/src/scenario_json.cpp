#include "cellfly/core/scenario_json.hpp"

#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cellfly/core/link_budget.hpp"

namespace cellfly::core {

namespace {

using nlohmann::json;

// Coordinates beyond this are not a cellular network on Earth (and lose metre precision).
constexpr double kMaxCoordinate = 1e9;
constexpr std::size_t kMaxStations = 10'000'000;

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw ScenarioError(source_ + ": " + what);
  }

  double number(const json& v, const std::string& where) const {
    if (!v.is_number()) fail(where + " must be a number, got " + type_name(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(where + " must be finite");
    return x;
  }

  double coordinate(const json& v, const std::string& where) const {
    const double x = number(v, where);
    if (std::abs(x) > kMaxCoordinate) fail(where + " is out of range (|x| > 1e9 m)");
    return x;
  }

  double positive(const json& v, const std::string& where) const {
    const double x = number(v, where);
    if (!(x > 0.0)) fail(where + " must be positive, got " + format(x));
    return x;
  }

  Vec2 point(const json& v, const std::string& where) const {
    if (!v.is_array() || v.size() != 2) fail(where + " must be [x, y]");
    return {coordinate(v[0], where + "[0]"), coordinate(v[1], where + "[1]")};
  }

  static std::string type_name(const json& v) {
    if (v.is_null()) return "null";  // NaN is written as null by most JSON encoders
    return v.type_name();
  }

  static std::string format(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  }

 private:
  std::string source_;
};

std::optional<double> shared_radius(const json& doc, const Reader& r) {
  const bool has_radius = doc.contains("radius");
  const bool has_link = doc.contains("link");
  if (has_radius && has_link) r.fail("give either \"radius\" or \"link\", not both");
  if (has_radius) return r.positive(doc["radius"], "\"radius\"");
  if (!has_link) return std::nullopt;
  const json& link = doc["link"];
  if (!link.is_object()) r.fail("\"link\" must be an object");
  LinkBudget budget;
  if (link.contains("snr_ref_db")) budget.snr_ref_db = r.number(link["snr_ref_db"], "\"link.snr_ref_db\"");
  if (link.contains("snr_min_db")) budget.snr_min_db = r.number(link["snr_min_db"], "\"link.snr_min_db\"");
  if (link.contains("uav_altitude")) budget.uav_altitude = r.number(link["uav_altitude"], "\"link.uav_altitude\"");
  if (link.contains("gbs_height")) budget.gbs_height = r.number(link["gbs_height"], "\"link.gbs_height\"");
  const auto radius = budget.coverage_radius();
  if (!radius) {
    r.fail("the link budget gives no coverage at the UAV's altitude "
           "(gamma0 / s_min <= (H - Hg)^2)");
  }
  return radius;
}

void read_uav(const json& doc, const Reader& r, UavParams& uav) {
  if (!doc.contains("uav")) return;
  const json& u = doc["uav"];
  if (!u.is_object()) r.fail("\"uav\" must be an object");
  auto set = [&](const char* key, double& field) {
    if (u.contains(key)) field = r.positive(u[key], std::string("\"uav.") + key + "\"");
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
    r.fail("\"uav.speed\" (" + Reader::format(uav.speed) + ") exceeds \"uav.max_speed\" (" +
           Reader::format(uav.max_speed) + ")");
  }
}

}  // namespace

Scenario parse_scenario(std::string_view json_text, const std::string& source) {
  const Reader r(source);
  json doc;
  try {
    doc = json::parse(json_text.begin(), json_text.end());
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find("parse error");
    r.fail("not valid JSON (" + (colon == std::string::npos ? what : what.substr(colon)) + ")");
  }
  if (!doc.is_object()) r.fail("the top level must be a JSON object");

  Scenario sc;
  if (doc.contains("name") && doc["name"].is_string()) sc.name = doc["name"].get<std::string>();

  if (!doc.contains("stations")) r.fail("missing \"stations\"");
  const json& stations = doc["stations"];
  if (!stations.is_array()) r.fail("\"stations\" must be an array");
  if (stations.empty()) r.fail("\"stations\" is empty: at least one station is needed");
  if (stations.size() > kMaxStations) r.fail("too many stations (more than 10,000,000)");

  const std::optional<double> common = shared_radius(doc, r);
  const json* radii = nullptr;
  if (doc.contains("radii")) {
    radii = &doc["radii"];
    if (!radii->is_array()) r.fail("\"radii\" must be an array");
    if (radii->size() != stations.size()) {
      r.fail("\"radii\" has " + std::to_string(radii->size()) + " entries for " +
             std::to_string(stations.size()) + " stations");
    }
  }

  std::set<std::string> ids;
  sc.stations.reserve(stations.size());
  for (std::size_t i = 0; i < stations.size(); ++i) {
    const json& s = stations[i];
    const std::string where = "station " + std::to_string(i);
    Station st;
    st.id = "g" + std::to_string(i);
    std::optional<double> radius;
    if (s.is_array()) {
      st.position = r.point(s, where);
    } else if (s.is_object()) {
      if (!s.contains("x") || !s.contains("y")) r.fail(where + " needs \"x\" and \"y\"");
      st.position = {r.coordinate(s["x"], where + " \"x\""), r.coordinate(s["y"], where + " \"y\"")};
      if (s.contains("id")) {
        if (!s["id"].is_string()) r.fail(where + " \"id\" must be a string");
        st.id = s["id"].get<std::string>();
      }
      if (s.contains("radius")) radius = r.positive(s["radius"], where + " \"radius\"");
    } else {
      r.fail(where + " must be [x, y] or an object with \"x\", \"y\"");
    }
    if (!radius && radii) radius = r.positive((*radii)[i], "\"radii\"[" + std::to_string(i) + "]");
    if (!radius) radius = common;
    if (!radius) r.fail("no coverage radius for " + where + ": give \"radius\", \"radii\" or \"link\"");
    st.radius = *radius;
    if (!ids.insert(st.id).second) r.fail("duplicate station id \"" + st.id + "\"");
    sc.stations.push_back(std::move(st));
  }

  if (!doc.contains("start")) r.fail("missing \"start\"");
  if (!doc.contains("goal")) r.fail("missing \"goal\"");
  sc.start = r.point(doc["start"], "\"start\"");
  sc.goal = r.point(doc["goal"], "\"goal\"");
  read_uav(doc, r, sc.uav);
  return sc;
}

Scenario load_scenario(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw ScenarioError(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw ScenarioError(path.string() + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path.string() + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  Scenario sc = parse_scenario(text.str(), path.string());
  if (sc.name.empty()) sc.name = path.stem().string();
  return sc;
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
  const EnergyParams& e = sc.uav.energy;
  doc["uav"] = {{"speed", sc.uav.speed},       {"max_speed", sc.uav.max_speed},
                {"P0", e.blade_profile_power}, {"Pi", e.induced_power},
                {"U_tip", e.tip_speed},        {"v0", e.mean_induced_velocity},
                {"d0", e.fuselage_drag_ratio}, {"rho", e.air_density},
                {"s", e.rotor_solidity},       {"A", e.rotor_disc_area}};
  return doc.dump(2);
}

}  // namespace cellfly::core
