// cellfly._run_campaign: verify::run_campaign into a folder (the same campaign.json,
// results.csv and summary.json as `cellfly campaign`), its rows read back from results.csv.

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "cellfly/verify/campaign/campaign_runner.hpp"
#include "json_bridge.hpp"

namespace py = pybind11;

namespace cellfly::python {

namespace {

template <class T>
py::object optional(const std::optional<T>& v) {
  return v ? py::cast(*v) : py::none();
}

py::dict row_dict(const verify::CampaignRow& r) {
  // The keys of campaign_csv_columns(), in its order.
  py::dict d;
  d["instance"] = r.instance;
  d["seed"] = r.seed;
  d["L"] = r.stations;
  d["layout"] = r.layout;
  d["method"] = r.method;
  d["status"] = r.status;
  d["feasible"] = optional(r.feasible);
  d["length"] = optional(r.length);
  d["gap"] = optional(r.gap);
  d["certified_gap"] = optional(r.certified_gap);
  d["iterations"] = r.iterations;
  d["sequences"] = r.sequences;
  d["outage_max_limit_s"] = optional(r.outage_max_limit_s);
  d["outage_total_limit_s"] = optional(r.outage_total_limit_s);
  d["outage_max_s"] = optional(r.outage_max_s);
  d["outage_total_s"] = optional(r.outage_total_s);
  d["time_s"] = r.time_s;
  return d;
}

py::list run(const py::dict& config_doc, const std::filesystem::path& out, unsigned threads, bool resume) {
  const verify::CampaignConfig config = verify::campaign_config_from_json(to_json(config_doc, "campaign"), "campaign");
  const verify::MethodRunners runners = verify::MethodRunners::standard(config.method_options);
  runners.require(config.methods);
  verify::CampaignRunOptions options;
  options.threads = threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : threads;
  options.resume = resume;
  std::vector<std::string> warnings;
  options.on_warning = [&](const std::string& message) { warnings.push_back(message); };
  std::vector<verify::CampaignRow> rows;
  {
    py::gil_scoped_release release;
    std::filesystem::create_directories(out);
    verify::run_campaign(config, out, runners, options);
    rows = verify::read_campaign_csv((out / "results.csv").string()).rows;
  }
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const std::string& w : warnings) warn(w, py::module_::import("builtins").attr("UserWarning"), 2);
  py::list list;
  for (const verify::CampaignRow& r : rows) list.append(row_dict(r));
  return list;
}

}  // namespace

void bind_campaign(py::module_& m) {
  m.def("_run_campaign", &run, py::arg("config"), py::arg("out"), py::arg("threads"), py::arg("resume"));
  py::list columns;
  const std::string& text = verify::campaign_csv_columns();
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    columns.append(text.substr(at, comma - at));
    at = comma + 1;
  }
  m.attr("CAMPAIGN_COLUMNS") = columns;
}

}  // namespace cellfly::python
