#pragma once

// Every way a scenario text can be wrong, with the message the loader must give (after
// "<source>: "). Shared by the loader tests (tests/core) and the command tests (tests/cli);
// docs/errors.md lists the same table.

#include <ostream>
#include <string>
#include <vector>

namespace cellfly::testing {

struct ScenarioErrorCase {
  std::string label;    ///< a test name: letters, digits and underscores
  std::string text;     ///< the file's content
  std::string message;  ///< expected message after "<source>: "
  bool prefix = false;  ///< message is a prefix (the rest is the JSON library's own wording)
};

// gtest prints parameters in test listings: the label, not the bytes.
inline void PrintTo(const ScenarioErrorCase& c, std::ostream* os) { *os << c.label; }

inline std::string with_stations(const std::string& rest) {
  return R"({"stations": [[0, 0], [800, 0]], )" + rest + "}";
}

inline std::vector<ScenarioErrorCase> scenario_error_cases() {
  const std::string ok_ends = R"("start": [0, 0], "goal": [800, 0])";
  const std::string ok = R"("radius": 500, )" + ok_ends;
  return {
      // Not a JSON object.
      {"EmptyFile", "", "empty file (expected a JSON object)"},
      {"WhitespaceOnly", " \n\t\n", "empty file (expected a JSON object)"},
      {"NotJson", "stations: 3",
       "not valid JSON: parse error at line 1, column 1: syntax error while parsing value - invalid literal", true},
      {"Truncated", R"({"stations": [[0, 0])",
       "not valid JSON: parse error at line 1, column 21: syntax error while parsing array - unexpected end of input",
       true},
      {"TrailingGarbage", with_stations(ok) + " x",
       "not valid JSON: parse error at line 1, column 84: syntax error while parsing value - invalid literal", true},
      {"TopLevelArray", "[[0, 0]]", "the top level must be a JSON object, got array"},
      {"TopLevelNumber", "42", "the top level must be a JSON object, got number"},
      // Non-finite numbers.
      {"BareNaN", with_stations(R"("radius": NaN, )" + ok_ends),
       "not valid JSON: NaN and Infinity are not JSON numbers (parse error at line 1, column 44:", true},
      {"BareLowercaseNan", with_stations(R"("radius": nan, )" + ok_ends),
       "not valid JSON: NaN and Infinity are not JSON numbers (parse error at line 1, column 45:", true},
      {"BareInfinity", with_stations(R"("radius": Infinity, )" + ok_ends),
       "not valid JSON: NaN and Infinity are not JSON numbers (parse error at line 1, column 44:", true},
      {"BareMinusInfinity", with_stations(R"("radius": 500, "start": [-Infinity, 0], "goal": [800, 0])"),
       "not valid JSON: NaN and Infinity are not JSON numbers (parse error at line 1, column 60:", true},
      {"NullRadius", with_stations(R"("radius": null, )" + ok_ends),
       "radius must be a number, got null (NaN and infinite values are not allowed)"},
      {"NullCoordinate", with_stations(R"("radius": 500, "start": [null, 0], "goal": [800, 0])"),
       "start[0] must be a number, got null (NaN and infinite values are not allowed)"},
      {"OverflowingNumber", with_stations(R"("radius": 1e400, )" + ok_ends),
       "a number is out of the range of a double: number overflow parsing '1e400'"},
      // Stations.
      {"MissingStations", "{" + ok + "}", "missing \"stations\""},
      {"StationsNotArray", R"({"stations": {"x": 0, "y": 0}, )" + ok + "}", "stations must be an array, got object"},
      {"StationsEmpty", R"({"stations": [], )" + ok + "}", "stations is empty: at least one station is needed"},
      {"StationNotPoint", R"({"stations": ["g0"], )" + ok + "}",
       "stations[0] must be [x, y] or an object with \"x\" and \"y\", got string"},
      {"StationThreeNumbers", R"({"stations": [[0, 0, 500]], )" + ok + "}",
       "stations[0] must be [x, y], got an array of 3"},
      {"StationMissingX", R"({"stations": [{"y": 0}], )" + ok + "}", "stations[0] has no \"x\""},
      {"StationMissingY", R"({"stations": [{"x": 0}], )" + ok + "}", "stations[0] has no \"y\""},
      {"StationCoordinateString", R"({"stations": [[0, 0], {"x": "800", "y": 0}], )" + ok + "}",
       "stations[1].x must be a number, got string"},
      {"StationCoordinateTooLarge", R"({"stations": [[0, 0], [2e9, 0]], )" + ok + "}",
       "stations[1][0] = 2e+09 is out of range (|x| <= 1e9 m)"},
      {"StationIdNotString", R"({"stations": [{"id": 7, "x": 0, "y": 0}], )" + ok + "}",
       "stations[0].id must be a string, got number"},
      {"StationIdEmpty", R"({"stations": [{"id": "", "x": 0, "y": 0}], )" + ok + "}", "stations[0].id is empty"},
      {"DuplicateId", R"({"stations": [{"id": "a", "x": 0, "y": 0}, {"id": "a", "x": 800, "y": 0}], )" + ok + "}",
       "duplicate station id \"a\" (stations[0] and stations[1])"},
      {"DuplicateOfDefaultId", R"({"stations": [{"id": "g1", "x": 0, "y": 0}, [800, 0]], )" + ok + "}",
       "duplicate station id \"g1\" (stations[0] and stations[1])"},
      {"DuplicateIdControlCharacter",
       R"({"stations": [{"id": "a\nb", "x": 0, "y": 0}, {"id": "a\nb", "x": 800, "y": 0}], )" + ok + "}",
       "duplicate station id \"a\\x0ab\" (stations[0] and stations[1])"},
      // Coverage radii and the link budget.
      {"NoRadius", with_stations(ok_ends),
       "no coverage radius for stations[0]: give \"radius\", \"radii\" or \"link\""},
      {"ZeroRadius", with_stations(R"("radius": 0, )" + ok_ends), "radius must be positive, got 0"},
      {"NegativeRadius", with_stations(R"("radius": -500, )" + ok_ends), "radius must be positive, got -500"},
      {"RadiusString", with_stations(R"("radius": "500", )" + ok_ends), "radius must be a number, got string"},
      {"RadiusTooSmall", with_stations(R"("radius": 1e-4, )" + ok_ends),
       "radius = 0.0001 m is out of range (1e-3 m <= radius <= 1e9 m)"},
      {"RadiusTooLarge", with_stations(R"("radius": 1e12, )" + ok_ends),
       "radius = 1e+12 m is out of range (1e-3 m <= radius <= 1e9 m)"},
      {"StationRadiusNegative", R"({"stations": [{"x": 0, "y": 0, "radius": -1}], )" + ok_ends + "}",
       "stations[0].radius must be positive, got -1"},
      {"RadiiNotArray", with_stations(R"("radii": 500, )" + ok_ends), "radii must be an array, got number"},
      {"RadiiWrongLength", with_stations(R"("radii": [500], )" + ok_ends), "radii has 1 entries for 2 stations"},
      {"RadiiEntryZero", with_stations(R"("radii": [500, 0], )" + ok_ends), "radii[1] must be positive, got 0"},
      {"RadiusAndLink", with_stations(R"("radius": 500, "link": {}, )" + ok_ends),
       "give either \"radius\" or \"link\", not both"},
      {"LinkNotObject", with_stations(R"("link": 80, )" + ok_ends), "link must be an object, got number"},
      {"LinkNoCoverage", with_stations(R"("link": {"uav_altitude": 5000}, )" + ok_ends),
       "the link budget gives no coverage at the UAV's altitude: gamma0 / s_min = 257040 m^2 <= (H - Hg)^2 = "
       "2.48752e+07 m^2"},
      {"LinkFieldNull", with_stations(R"("link": {"snr_min_db": null}, )" + ok_ends),
       "link.snr_min_db must be a number, got null (NaN and infinite values are not allowed)"},
      {"LinkDecibelsAbsurd", with_stations(R"("link": {"snr_ref_db": 5000}, )" + ok_ends),
       "link.snr_ref_db = 5000 is out of range (|x| <= 1000)"},
      {"LinkRadiusAbsurd", with_stations(R"("link": {"snr_ref_db": 300}, )" + ok_ends),
       "the link budget's coverage radius = 5.06991e+13 m is out of range (1e-3 m <= radius <= 1e9 m)"},
      // The heights of TR 36.777 Table B-2: (10, 300] m for RMa-AV, (22.5, 300] m for UMa-AV and UMi-AV.
      {"LinkHeightBelowUmiAv", with_stations(R"("link": {"model": "umi-av", "uav_altitude": 20}, )" + ok_ends),
       "link: link.model \"umi-av\" is defined for UAV heights 22.5 m < uav_altitude <= 300 m (TR 36.777 Table B-2), "
       "got 20 m; below that the report uses the terrestrial UMi model of TR 38.901, which cellfly does not implement"},
      {"LinkHeightAboveRmaAv", with_stations(R"("link": {"model": "rma-av", "uav_altitude": 300.5}, )" + ok_ends),
       "link: link.model \"rma-av\" is defined for UAV heights 10 m < uav_altitude <= 300 m (TR 36.777 Table B-2), "
       "got 300.5 m"},
      {"LinkHeightBelowAnyModel", with_stations(R"("link": {"model": "rma-av", "uav_altitude": 1}, )" + ok_ends),
       "link: link.model \"rma-av\" is defined for UAV heights 10 m < uav_altitude <= 300 m (TR 36.777 Table B-2), "
       "got 1 m"},
      {"StationLinkHeightOutsideUmaAv",
       R"({"link": {"model": "uma-av", "uav_altitude": 50, "gbs_height": 25}, "stations": [[0, 0],
          {"x": 800, "y": 0, "link": {"uav_altitude": 22.5}}], )" +
           ok_ends + "}",
       "stations[1].link: link.model \"uma-av\" is defined for UAV heights 22.5 m < uav_altitude <= 300 m (TR 36.777 "
       "Table B-2), got 22.5 m; below that the report uses the terrestrial UMa model of TR 38.901, which cellfly does "
       "not implement"},
      // Start and goal.
      {"MissingStart", with_stations(R"("radius": 500, "goal": [800, 0])"), "missing \"start\""},
      {"MissingGoal", with_stations(R"("radius": 500, "start": [0, 0])"), "missing \"goal\""},
      {"StartNotArray", with_stations(R"("radius": 500, "start": "0,0", "goal": [800, 0])"),
       "start must be [x, y], got string"},
      {"StartOneNumber", with_stations(R"("radius": 500, "start": [0], "goal": [800, 0])"),
       "start must be [x, y], got an array of 1"},
      {"GoalTooFar", with_stations(R"("radius": 500, "start": [0, 0], "goal": [800, -1e10])"),
       "goal[1] = -1e+10 is out of range (|x| <= 1e9 m)"},
      // Precision: at 1e8 m doubles are 2^-26 = 1.49012e-08 m apart, more than half the
      // 1e-9 (1 + R) m tolerance of a 1 m disk (2e-9 m).
      {"CoordinatesTooCoarse",
       R"({"stations": [[1e8, 0], [1e8, 1.5]], "radius": 1, "start": [1e8, 0], "goal": [1e8, 1]})",
       "coordinates reach 1e+08 m, where doubles are 1.49012e-08 m apart: too coarse for the 2e-09 m tolerance of "
       "the smallest radius (1 m); move the origin nearer the stations"},
      // Other fields.
      {"NameNotString", with_stations(R"("name": 3, )" + ok), "name must be a string, got number"},
      {"UavNotObject", with_stations(R"("uav": [30, 70], )" + ok), "uav must be an object, got array"},
      {"UavSpeedZero", with_stations(R"("uav": {"speed": 0}, )" + ok), "uav.speed must be positive, got 0"},
      {"UavSpeedAboveMax", with_stations(R"("uav": {"speed": 80, "max_speed": 70}, )" + ok),
       "uav.speed (80) exceeds uav.max_speed (70)"},
      // The optional "queries" (further start -> goal pairs).
      {"QueriesNotArray", with_stations(R"("queries": {"start": [0, 0]}, )" + ok),
       R"(queries must be an array of {"start": [x, y], "goal": [x, y]}, got object)"},
      {"QueriesEmpty", with_stations(R"("queries": [], )" + ok), "queries is empty: at least one query is needed"},
      {"QueryNotObject", with_stations(R"("queries": [[0, 0, 800, 0]], )" + ok),
       R"(queries[0] must be an object with "start" and "goal", got array)"},
      {"QueryWithoutGoal", with_stations(R"("queries": [{"start": [0, 0], "goal": [1, 0]}, {"start": [0, 0]}], )" + ok),
       R"(queries[1] has no "goal")"},
      {"QueryCoordinateString", with_stations(R"("queries": [{"start": [0, "0"], "goal": [1, 0]}], )" + ok),
       "queries[0].start[1] must be a number, got string"},
      {"InvalidUtf8",
       with_stations(R"("name": ")"
                     "\xff\xfe"
                     R"(", )" +
                     ok),
       "not valid JSON: parse error at line 1, column 43: syntax error while parsing value - invalid string: "
       "ill-formed UTF-8 byte",
       true},
  };
}

}  // namespace cellfly::testing
