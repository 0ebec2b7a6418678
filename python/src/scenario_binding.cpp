// cellfly.Scenario and cellfly.load_scenario. A Scenario built from arrays is written as the
// scenario JSON and read by core::parse_scenario, so that it is checked, and its errors worded,
// exactly as a scenario file's.

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/core/scenario_json.hpp"
#include "json_bridge.hpp"

namespace py = pybind11;
using nlohmann::json;

namespace cellfly::python {

namespace {

constexpr const char* kSource = "Scenario";

[[noreturn]] void fail(const std::string& what) { throw core::ScenarioError(std::string(kSource) + ": " + what); }

std::string shape_text(const py::array& a) {
  std::ostringstream os;
  os << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) os << (i ? ", " : "") << a.shape(i);
  os << (a.ndim() == 1 ? ",)" : ")");
  return os.str();
}

py::array_t<double> as_doubles(const py::handle& value, const std::string& what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a) fail(what + " must be an array of numbers");
  return a;
}

// Any number that is not finite, located by its JSON path: JSON has no NaN or Infinity.
void require_finite(const json& value, const std::string& where) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) fail(where + " is not finite");
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) require_finite(item, where + "." + key);
  }
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) require_finite(value[i], where + "[" + std::to_string(i) + "]");
  }
}

json data(const py::handle& value, const std::string& where) {
  json out;
  try {
    out = to_json(value, where);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  require_finite(out, where);
  return out;
}

json point(const py::handle& value, const char* what) {
  const py::array_t<double> a = as_doubles(value, what);
  if (a.size() != 2) fail(std::string(what) + " must be a point (x, y), got shape " + shape_text(a));
  const double x = a.data()[0];
  const double y = a.data()[1];
  if (!std::isfinite(x) || !std::isfinite(y)) fail(std::string(what) + " is not finite");
  return json::array({x, y});
}

ScenarioObject from_arrays(const py::object& stations, const py::object& radius, const py::object& radii,
                           const py::object& start, const py::object& goal, const py::object& link,
                           const py::object& uav, const py::object& name, const py::object& ids) {
  const py::array_t<double> xy = as_doubles(stations, "stations");
  if (xy.ndim() != 2 || xy.shape(1) != 2) {
    fail("stations must be an (L, 2) array of x, y, got shape " + shape_text(xy));
  }
  const auto count = static_cast<std::size_t>(xy.shape(0));
  std::vector<std::string> names;
  if (!ids.is_none()) {
    names = ids.cast<std::vector<std::string>>();
    if (names.size() != count) {
      fail("ids has " + std::to_string(names.size()) + " entries for " + std::to_string(count) + " stations");
    }
  }
  json doc;
  json list = json::array();
  const double* p = xy.data();
  for (std::size_t i = 0; i < count; ++i) {
    const double x = p[2 * i];
    const double y = p[2 * i + 1];
    if (!std::isfinite(x) || !std::isfinite(y)) fail("stations[" + std::to_string(i) + "] is not finite");
    if (names.empty()) {
      list.push_back(json::array({x, y}));
    } else {
      list.push_back({{"id", names[i]}, {"x", x}, {"y", y}});
    }
  }
  doc["stations"] = std::move(list);
  if (!radius.is_none()) doc["radius"] = data(radius, "radius");
  if (!radii.is_none()) {
    const py::array_t<double> r = as_doubles(radii, "radii");
    if (r.ndim() != 1) fail("radii must be a 1-d array of L radii, got shape " + shape_text(r));
    doc["radii"] = data(r, "radii");
  }
  if (!link.is_none()) doc["link"] = data(link, "link");
  if (!uav.is_none()) doc["uav"] = data(uav, "uav");
  if (!name.is_none()) doc["name"] = name.cast<std::string>();
  if (start.is_none() != goal.is_none()) fail("give both start and goal, or neither");
  const bool mission = !start.is_none();
  if (mission) {
    doc["start"] = point(start, "start");
    doc["goal"] = point(goal, "goal");
  } else if (count > 0) {
    doc["start"] = json::array({p[0], p[1]});
    doc["goal"] = doc["start"];
  }
  return {std::make_shared<const core::Scenario>(core::parse_scenario(doc.dump(), kSource)), mission};
}

py::array_t<double> points_array(const std::vector<core::Vec2>& ps) {
  py::array_t<double> out({static_cast<py::ssize_t>(ps.size()), py::ssize_t{2}});
  double* d = out.mutable_data();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    d[2 * i] = ps[i].x();
    d[2 * i + 1] = ps[i].y();
  }
  return out;
}

py::object point_or_none(const ScenarioObject& s, const core::Vec2& p) {
  if (!s.mission) return py::none();
  py::array_t<double> out(2);
  out.mutable_data()[0] = p.x();
  out.mutable_data()[1] = p.y();
  return out;
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<ScenarioObject>(m, "Scenario", R"(A network of ground base stations and a mission.

Scenario(stations, radius=None, radii=None, start=None, goal=None, link=None, uav=None,
         name=None, ids=None)

stations: (L, 2) array of x, y in metres. The coverage radius comes from `radius` (one for all),
`radii` (one per station) or `link` (the link budget: snr_ref_db, snr_min_db, uav_altitude,
gbs_height). start, goal: points (x, y); without them the scenario serves GlobalNetwork and
check() but not plan(). uav: speed, max_speed and the energy model's parameters, as in the
scenario JSON. ids: station ids (default g0, g1, ...). Bad input raises ScenarioError.)")
      .def(py::init(&from_arrays), py::arg("stations"), py::arg("radius") = py::none(), py::arg("radii") = py::none(),
           py::arg("start") = py::none(), py::arg("goal") = py::none(), py::arg("link") = py::none(),
           py::arg("uav") = py::none(), py::arg("name") = py::none(), py::arg("ids") = py::none())
      .def_property_readonly("name", [](const ScenarioObject& s) { return s.scenario->name; })
      .def_property_readonly(
          "stations",
          [](const ScenarioObject& s) {
            std::vector<core::Vec2> ps;
            ps.reserve(s.scenario->stations.size());
            for (const core::Station& st : s.scenario->stations) ps.push_back(st.position);
            return points_array(ps);
          },
          "(L, 2) float64 array of the stations' positions")
      .def_property_readonly(
          "radii",
          [](const ScenarioObject& s) {
            py::array_t<double> out(static_cast<py::ssize_t>(s.scenario->stations.size()));
            for (std::size_t i = 0; i < s.scenario->stations.size(); ++i)
              out.mutable_data()[i] = s.scenario->stations[i].radius;
            return out;
          },
          "(L,) float64 array of the coverage radii")
      .def_property_readonly("ids",
                             [](const ScenarioObject& s) {
                               std::vector<std::string> out;
                               for (const core::Station& st : s.scenario->stations) out.push_back(st.id);
                               return out;
                             })
      .def_property_readonly("start", [](const ScenarioObject& s) { return point_or_none(s, s.scenario->start); })
      .def_property_readonly("goal", [](const ScenarioObject& s) { return point_or_none(s, s.scenario->goal); })
      .def_property_readonly(
          "uav",
          [](const ScenarioObject& s) { return to_python(json::parse(core::scenario_to_json(*s.scenario))["uav"]); },
          "speed, max_speed and the energy model's parameters")
      .def("__len__", [](const ScenarioObject& s) { return s.scenario->stations.size(); })
      .def(
          "to_json", [](const ScenarioObject& s) { return core::scenario_to_json(*s.scenario); },
          "the scenario as scenario JSON text (what cellfly plan reads)")
      .def("to_dict",
           [](const ScenarioObject& s) { return to_python(json::parse(core::scenario_to_json(*s.scenario))); })
      .def("__repr__", [](const ScenarioObject& s) {
        std::ostringstream os;
        os << "Scenario(" << (s.scenario->name.empty() ? "" : "'" + s.scenario->name + "', ")
           << s.scenario->stations.size() << " stations";
        if (s.mission) {
          os << ", start=(" << s.scenario->start.x() << ", " << s.scenario->start.y() << "), goal=("
             << s.scenario->goal.x() << ", " << s.scenario->goal.y() << ")";
        }
        os << ")";
        return os.str();
      });

  m.def(
      "load_scenario",
      [](const std::filesystem::path& path) {
        return ScenarioObject{std::make_shared<const core::Scenario>(core::load_scenario(path)), true};
      },
      py::arg("path"), "Reads a scenario JSON file (the format of cellfly plan). Raises ScenarioError.");
}

core::Vec2 to_point(const py::handle& value, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.size() != 2) throw std::invalid_argument(std::string(what) + " must be a point (x, y)");
  const core::Vec2 p{a.data()[0], a.data()[1]};
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw std::invalid_argument(std::string(what) + " is not finite");
  return p;
}

}  // namespace cellfly::python
