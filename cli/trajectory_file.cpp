#include "trajectory_file.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "cellfly/core/input/did_you_mean.hpp"
#include "cellfly/core/input/known_keys.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/scenario_limits.hpp"

namespace cellfly::cli {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw core::ScenarioError(path + ": " + what);
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (path.empty()) throw core::ScenarioError("no trajectory file given (empty path)");
  if (!std::filesystem::exists(path, ec)) fail(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory, not a trajectory file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be read (permission denied?)");
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > core::kMaxScenarioBytes) fail(path, "larger than 256 MiB, too large for a trajectory file");
  }
  if (in.bad()) fail(path, "read error");
  return text;
}

std::string type_name(const json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "boolean";
  if (v.is_number()) return "number";
  if (v.is_string()) return "string";
  if (v.is_array()) return "array";
  return "object";
}

double number(const std::string& path, const json& v, const std::string& where) {
  if (!v.is_number()) {
    fail(path, where + " must be a number, got " + type_name(v) +
                   (v.is_null() ? " (NaN and infinite values are not allowed)" : ""));
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(path, where + " is not finite");
  return x;
}

void check_coordinate(const std::string& path, double x, const std::string& where) {
  if (std::abs(x) > core::kMaxCoordinate) fail(path, where + " is out of range (|x| <= 1e9 m)");
}

using std::literals::string_view_literals::operator""sv;
constexpr std::array kTrajectoryKeys{"waypoints"sv, "sequence"sv, "times"sv};
constexpr std::array kTrajectoryAliases{std::pair{"points"sv, "waypoints"sv}, std::pair{"path"sv, "waypoints"sv},
                                        std::pair{"t"sv, "times"sv}};
constexpr std::array kTrajectoryColumns{"x"sv, "y"sv, "t"sv};

TrajectoryFile parse_json(const std::string& path, const std::string& text, const core::Scenario& sc,
                          core::InputWarnings& warnings) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    std::string what = e.what();
    const auto at = what.find("] ");
    fail(path, "not valid JSON: " + (at == std::string::npos ? what : what.substr(at + 2)));
  }
  if (!doc.is_object()) fail(path, "the top level must be a JSON object, got " + type_name(doc));
  TrajectoryFile out;
  for (const std::string& message : core::unknown_keys(doc, "", {kTrajectoryKeys, kTrajectoryAliases})) {
    warnings.add(path, message);
  }
  if (!doc.contains("waypoints")) fail(path, "missing \"waypoints\"");
  const json& w = doc["waypoints"];
  if (!w.is_array()) fail(path, "waypoints must be an array of [x, y], got " + type_name(w));
  for (std::size_t i = 0; i < w.size(); ++i) {
    const std::string at = "waypoints[" + std::to_string(i) + "]";
    if (!w[i].is_array() || w[i].size() != 2)
      fail(path, at + " must be [x, y], got " +
                     (w[i].is_array() ? "an array of " + std::to_string(w[i].size()) : type_name(w[i])));
    const double x = number(path, w[i][0], at + "[0]");
    const double y = number(path, w[i][1], at + "[1]");
    check_coordinate(path, x, at + "[0]");
    check_coordinate(path, y, at + "[1]");
    out.trajectory.waypoints.emplace_back(x, y);
  }
  if (doc.contains("sequence")) {
    const json& s = doc["sequence"];
    if (!s.is_array()) fail(path, "sequence must be an array of station ids, got " + type_name(s));
    std::unordered_map<std::string, int> ids;
    for (std::size_t k = 0; k < sc.stations.size(); ++k) ids.emplace(sc.stations[k].id, static_cast<int>(k));
    for (std::size_t i = 0; i < s.size(); ++i) {
      const std::string at = "sequence[" + std::to_string(i) + "]";
      if (!s[i].is_string()) fail(path, at + " must be a station id (string), got " + type_name(s[i]));
      const auto it = ids.find(s[i].get<std::string>());
      if (it == ids.end()) fail(path, at + " = \"" + s[i].get<std::string>() + "\" is not a station of the scenario");
      out.trajectory.sequence.push_back(it->second);
    }
    if (s.empty()) fail(path, "sequence is empty (leave it out instead)");
  }
  if (doc.contains("times")) {
    const json& t = doc["times"];
    if (!t.is_array()) fail(path, "times must be an array of numbers, got " + type_name(t));
    for (std::size_t i = 0; i < t.size(); ++i)
      out.trajectory.times.push_back(number(path, t[i], "times[" + std::to_string(i) + "]"));
  }
  return out;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double csv_number(const std::string& path, const std::string& cell, std::size_t line, const std::string& column) {
  const std::string where = "line " + std::to_string(line) + ", column " + column;
  if (cell.empty()) fail(path, where + " is empty");
  std::size_t used = 0;
  double x = 0.0;
  try {
    x = std::stod(cell, &used);
  } catch (const std::exception&) {
    fail(path, where + ": \"" + cell + "\" is not a number");
  }
  if (used != cell.size()) fail(path, where + ": \"" + cell + "\" is not a number");
  if (!std::isfinite(x)) fail(path, where + ": \"" + cell + "\" is not finite");
  return x;
}

TrajectoryFile parse_csv(const std::string& path, const std::string& text, core::InputWarnings& warnings) {
  TrajectoryFile out;
  std::stringstream in(text);
  std::string line;
  std::size_t number_of_line = 0;
  std::vector<std::string> header;
  int cx = -1, cy = -1, ct = -1;
  while (std::getline(in, line)) {
    ++number_of_line;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (header.empty()) {
      header = cells;
      for (std::size_t k = 0; k < header.size(); ++k) {
        const std::string& h = header[k];
        const int col = static_cast<int>(k);
        if (h == "x")
          cx = col;
        else if (h == "y")
          cy = col;
        else if (h == "t")
          ct = col;
        else {
          const auto meant = core::did_you_mean(h, kTrajectoryColumns);
          warnings.add(path, "unknown column \"" + h + "\"" + (meant ? " (did you mean \"" + *meant + "\"?)" : ""));
        }
      }
      if (cx < 0 || cy < 0)
        fail(path, "line " + std::to_string(number_of_line) + ": the header must name the columns x,y[,t]");
      continue;
    }
    if (cells.size() != header.size()) {
      fail(path, "line " + std::to_string(number_of_line) + " has " + std::to_string(cells.size()) +
                     " values, the header " + std::to_string(header.size()));
    }
    const double x = csv_number(path, cells[static_cast<std::size_t>(cx)], number_of_line, "x");
    const double y = csv_number(path, cells[static_cast<std::size_t>(cy)], number_of_line, "y");
    check_coordinate(path, x, "line " + std::to_string(number_of_line) + ", column x");
    check_coordinate(path, y, "line " + std::to_string(number_of_line) + ", column y");
    out.trajectory.waypoints.emplace_back(x, y);
    if (ct >= 0)
      out.trajectory.times.push_back(csv_number(path, cells[static_cast<std::size_t>(ct)], number_of_line, "t"));
  }
  if (header.empty()) fail(path, "empty file (expected a header line x,y[,t] and waypoints)");
  return out;
}

}  // namespace

TrajectoryFile load_trajectory(const std::string& path, const core::Scenario& scenario, core::InputWarnings& warnings) {
  const std::string text = read_file(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) fail(path, "empty file (expected a JSON object or CSV with a header x,y[,t])");
  TrajectoryFile out = text[first] == '{' || text[first] == '[' ? parse_json(path, text, scenario, warnings)
                                                                : parse_csv(path, text, warnings);
  const verify::Trajectory& t = out.trajectory;
  if (t.waypoints.size() < 2)
    fail(path, "a trajectory needs at least 2 waypoints, got " + std::to_string(t.waypoints.size()));
  if (!t.times.empty()) {
    if (t.times.size() != t.waypoints.size()) {
      fail(path, "times has " + std::to_string(t.times.size()) + " values for " + std::to_string(t.waypoints.size()) +
                     " waypoints");
    }
    for (std::size_t i = 1; i < t.times.size(); ++i) {
      if (t.times[i] < t.times[i - 1]) fail(path, "times decrease at waypoint " + std::to_string(i));
    }
  }
  return out;
}

}  // namespace cellfly::cli
