// cellfly.Plan and cellfly.plan: any method's answer on a scenario, with its JSON (the
// document of `cellfly plan --json`) from core::plan_to_json.

#include <iomanip>
#include <sstream>
#include <string>
#include <variant>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cellfly/core/io/plan_json.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "json_bridge.hpp"
#include "method_options.hpp"

namespace py = pybind11;

namespace cellfly::python {

namespace {

py::object length_or_none(const PlanObject& p, double value) {
  return p.result.feasible() ? py::object(py::float_(value)) : py::object(py::none());
}

py::dict plan_dict(const PlanObject& p) {
  nlohmann::json doc = core::plan_to_json(p.result, *p.scenario);
  if (p.query) {
    // As `cellfly plan --queries` writes each query's plan.
    doc["start"] = core::to_json(p.query->start);
    doc["goal"] = core::to_json(p.query->goal);
  }
  return to_python(doc).cast<py::dict>();
}

std::string plan_repr(const PlanObject& p) {
  std::ostringstream os;
  os << "Plan(method='" << p.result.method << "', ";
  if (!p.result.feasible()) {
    os << "status='" << core::to_string(p.result.status) << "')";
    return os.str();
  }
  os << std::setprecision(9) << "length=" << p.result.length << ", stations=" << p.result.sequence.size()
     << ", handovers=" << p.result.handovers.size() << ")";
  return os.str();
}

}  // namespace

void bind_plan(py::module_& m) {
  py::class_<PlanObject>(m, "Plan", "One method's answer: a path through the coverage, or why there is none.")
      .def_property_readonly("feasible", [](const PlanObject& p) { return p.result.feasible(); })
      .def_property_readonly(
          "status", [](const PlanObject& p) { return std::string(core::to_string(p.result.status)); },
          "planned, start-uncovered, goal-uncovered or disconnected")
      .def_property_readonly("method", [](const PlanObject& p) { return p.result.method; })
      .def_property_readonly(
          "length", [](const PlanObject& p) { return length_or_none(p, p.result.length); },
          "metres; None when infeasible")
      .def_property_readonly(
          "time", [](const PlanObject& p) { return length_or_none(p, p.result.time); },
          "seconds at the UAV's cruise speed; None when infeasible")
      .def_property_readonly(
          "waypoints",
          [](const PlanObject& p) {
            const std::vector<core::Vec2>& w = p.result.waypoints;
            py::array_t<double> out({static_cast<py::ssize_t>(w.size()), py::ssize_t{2}});
            double* d = out.mutable_data();
            for (std::size_t i = 0; i < w.size(); ++i) {
              d[2 * i] = w[i].x();
              d[2 * i + 1] = w[i].y();
            }
            return out;
          },
          "(n, 2) float64 array: start, handover points, goal")
      .def_property_readonly(
          "sequence", [](const PlanObject& p) { return p.result.sequence; },
          "0-based station indices in association order")
      .def_property_readonly("sequence_ids",
                             [](const PlanObject& p) {
                               std::vector<std::string> ids;
                               for (int k : p.result.sequence)
                                 ids.push_back(p.scenario->stations[static_cast<std::size_t>(k)].id);
                               return ids;
                             })
      .def_property_readonly(
          "radii",
          [](const PlanObject& p) {
            py::array_t<double> out(static_cast<py::ssize_t>(p.result.sequence.size()));
            for (std::size_t i = 0; i < p.result.sequence.size(); ++i) {
              out.mutable_data()[i] = p.scenario->stations[static_cast<std::size_t>(p.result.sequence[i])].radius;
            }
            return out;
          },
          "(N,) float64 array: the coverage radius of each station of the sequence")
      .def_property_readonly(
          "handovers",
          [](const PlanObject& p) {
            const py::dict doc = plan_dict(p);
            return py::object(doc["handovers"]);
          },
          "list of {x, y, from, to, kind} (station indices; kind turning or non-turning)")
      .def_property_readonly("wall_time_s", [](const PlanObject& p) { return p.result.stats.wall_time_s; })
      .def("to_dict", &plan_dict, "the plan as the JSON of cellfly plan --json")
      .def("__repr__", &plan_repr);

  m.def(
      "plan",
      [](const ScenarioObject& s, const std::string& method, const py::kwargs& options) {
        if (!s.mission) {
          throw std::invalid_argument("plan: the scenario has no start and goal (give Scenario(..., start=, goal=))");
        }
        const core::MethodParameters o = method_options(options);
        PlanObject out{{}, s.scenario, std::nullopt};
        {
          py::gil_scoped_release release;
          out.result = core::make_planner(method, o)->plan(*s.scenario);
        }
        return out;
      },
      py::arg("scenario"), py::arg("method") = "paper",
      "Plans the scenario's start -> goal with a method (cellfly.methods()); options are the methods' "
      "parameters by name (cellfly.parameters(), the table of cellfly methods). Raises LimitError when the "
      "method's limits are exceeded.");

  m.def(
      "parameters",
      [] {
        py::list out;
        for (const core::MethodDescription& m : core::method_descriptions()) {
          for (const core::ParameterSpec& p : m.parameters) {
            py::dict row;
            row["method"] = m.name;
            row["name"] = p.name;
            row["flag"] = p.cli_flag();
            row["default"] = std::visit([](const auto& v) { return py::cast(v); }, p.default_value);
            row["range"] = p.range_text();
            row["help"] = p.help;
            out.append(row);
          }
        }
        return out;
      },
      "The methods' parameters, one dict each (method, name, flag, default, range, help): the table of "
      "cellfly methods.");

  m.def(
      "methods",
      [] {
        py::dict out;
        for (const core::MethodDescription& m : core::method_descriptions()) out[py::str(m.name)] = m.summary;
        return out;
      },
      "The planning methods by name, with a line on each.");
}

}  // namespace cellfly::python
