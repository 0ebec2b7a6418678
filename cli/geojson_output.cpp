#include "geojson_output.hpp"

#include "cellfly/core/io/plan_geojson.hpp"
#include "cli_support.hpp"

namespace cellfly::cli {

void GeoJsonOutput::add_to(CLI::App& cmd) {
  CLI::Option* geojson = cmd.add_option("--geojson", file,
                                        "write the path, handovers, start and goal as GeoJSON to FILE, or - for stdout "
                                        "([lon, lat] for a lon/lat scenario, planar metres otherwise)");
  cmd.add_flag("--geojson-disks", disks, "with --geojson: the coverage disks too (64-gons)")->needs(geojson);
}

void GeoJsonOutput::check_stdout(const std::string& json_target) const {
  if (file == "-" && json_target == "-") throw UsageError("--json - and --geojson - cannot both write to stdout");
}

void GeoJsonOutput::write(const core::Scenario& sc, const std::vector<const core::PlanResult*>& plans) const {
  if (!file.empty()) write_json(file, core::plan_geojson(sc, plans, disks));
}

}  // namespace cellfly::cli
