// cellfly.verify and cellfly.check: the documents of `cellfly verify --json` and
// `cellfly check --json`, from the functions that write them (verify::report_to_json,
// verify::check_to_json).

#include <map>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/verify/check_json.hpp"
#include "cellfly/verify/check_trajectory.hpp"
#include "cellfly/verify/report_json.hpp"
#include "cellfly/verify/verifier.hpp"
#include "json_bridge.hpp"
#include "method_options.hpp"

namespace py = pybind11;

namespace cellfly::python {

namespace {

// Station indices, or ids looked up in the scenario.
std::vector<int> station_sequence(const py::handle& value, const core::Scenario& sc) {
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < sc.stations.size(); ++i) index.emplace(sc.stations[i].id, static_cast<int>(i));
  std::vector<int> out;
  std::size_t i = 0;
  for (const py::handle item : value) {
    const std::string at = "sequence[" + std::to_string(i++) + "]";
    if (py::isinstance<py::str>(item)) {
      const auto it = index.find(item.cast<std::string>());
      if (it == index.end())
        throw std::invalid_argument(at + ": no station with id \"" + item.cast<std::string>() + "\"");
      out.push_back(it->second);
    } else if (py::hasattr(item, "__index__") && !py::isinstance<py::bool_>(item)) {
      out.push_back(py::int_(item.attr("__index__")()).cast<int>());
    } else {
      throw std::invalid_argument(at + " must be a station index or id");
    }
  }
  return out;
}

std::vector<core::Vec2> waypoint_rows(const py::handle& value) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || a.shape(1) != 2) throw std::invalid_argument("waypoints must be an (n, 2) array of x, y");
  std::vector<core::Vec2> out(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {a.data()[2 * i], a.data()[2 * i + 1]};
  return out;
}

py::dict verify_document(const ScenarioObject& s, const std::string& method, std::size_t sequences,
                         const py::kwargs& kwargs) {
  if (!s.mission) throw std::invalid_argument("verify: the scenario has no start and goal");
  const core::MethodParameters o = method_options(kwargs);
  verify::VerifyOptions options;
  options.max_sequences = sequences;
  verify::VerificationReport report;
  {
    py::gil_scoped_release release;
    if (method == "paper") {
      report = verify::verify_scenario(*s.scenario, core::paper::paper_search_options(o), options);
    } else {
      const core::PlanResult plan = core::make_planner(method, o)->plan(*s.scenario);
      if (plan.feasible() && !verify::verifiable(plan)) {
        throw std::invalid_argument("verify method=\"" + method +
                                    "\": its path is not one handover point per region "
                                    "of a station sequence, so it cannot be verified");
      }
      report = verify::verify_plan(*s.scenario, plan, options);
    }
  }
  return to_python(verify::report_to_json(report, *s.scenario, options)).cast<py::dict>();
}

py::dict check_document(const ScenarioObject& s, const py::handle& waypoints, const py::object& sequence,
                        const py::object& times) {
  verify::Trajectory trajectory;
  trajectory.waypoints = waypoint_rows(waypoints);
  if (!sequence.is_none()) trajectory.sequence = station_sequence(sequence, *s.scenario);
  if (!times.is_none()) trajectory.times = times.cast<std::vector<double>>();
  verify::TrajectoryCheck check;
  {
    py::gil_scoped_release release;
    if (s.mission || trajectory.waypoints.empty()) {
      check = verify::check_trajectory(*s.scenario, trajectory);
    } else {
      // No mission of its own: the path's end points are the mission (no warning that they differ).
      core::Scenario own = *s.scenario;
      own.start = trajectory.waypoints.front();
      own.goal = trajectory.waypoints.back();
      check = verify::check_trajectory(own, trajectory);
    }
  }
  const py::module_ warnings = py::module_::import("warnings");
  for (const std::string& w : check.warnings)
    warnings.attr("warn")(w, py::module_::import("builtins").attr("UserWarning"), 2);
  return to_python(verify::check_to_json(check, *s.scenario, "")).cast<py::dict>();
}

}  // namespace

void bind_verify(py::module_& m) {
  m.def("verify", &verify_document, py::arg("scenario"), py::arg("method") = "paper", py::arg("sequences") = 0,
        R"(Plans and verifies, as cellfly verify --json: the paper method's every evaluated sequence (the best
`sequences` of them when > 0), or another method's own sequence and path; the report as a dict
(verdict, rigorous bounds, exact feasibility, numerical checks per sequence). Method options by name.)");
  m.def("check", &check_document, py::arg("scenario"), py::arg("waypoints"), py::arg("sequence") = py::none(),
        py::arg("times") = py::none(),
        R"(Checks a given path, as cellfly check --json: exact coverage, rigorous length, uncovered stretches,
serving stations, and the gap to the exact optimum between its end points. waypoints: (n, 2)
array; sequence: the association it claims (station indices or ids); times: one per waypoint,
seconds. The document as a dict; its warnings are also issued as UserWarning.)");
}

}  // namespace cellfly::python
