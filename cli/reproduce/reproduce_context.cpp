#include "reproduce/reproduce_context.hpp"

#include <chrono>
#include <iomanip>
#include <sstream>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cli_support.hpp"

namespace cellfly::cli::reproduce {

TimedPlan timed_plan(const std::string& method, const core::Scenario& scenario, int quantisation) {
  core::MethodParameters options;
  options.set("quantisation", static_cast<long long>(quantisation));
  auto planner = core::make_planner(method, options);
  const auto t0 = std::chrono::steady_clock::now();
  TimedPlan p{planner->plan(scenario), 0.0};
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

std::string exact_method() {
  for (const core::MethodDescription& m : core::method_descriptions()) {
    if (m.name == "global") return "global";
  }
  return "visibility";
}

std::vector<std::string> compared_methods() {
  std::vector<std::string> names{"paper", "method1", "method2"};
  for (const core::MethodDescription& m : core::method_descriptions()) {
    if (m.name == "visibility" || m.name == "global") names.push_back(m.name);
  }
  return names;
}

std::string save(const Context& ctx, const std::string& name, const std::string& text) {
  write_text((ctx.out / name).string(), text);
  return name;
}

std::string fixed(double value, int decimals) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(decimals) << value;
  return os.str();
}

std::vector<InstanceRun> run_instances(const Context& ctx) {
  const std::size_t count = ctx.quick ? 12 : 200;
  const std::string exact = exact_method();
  std::vector<InstanceRun> runs;
  for (std::size_t i = 0; i < count; ++i) {
    core::LayoutOptions layout;  // uniform 3 km x 3 km, R = 500 m
    layout.stations = 10 + i % 21;
    InstanceRun r;
    r.seed = core::instance_seed(ctx.seed, i);
    r.stations = layout.stations;
    const core::Scenario sc = core::generate_instance(layout, r.seed);
    r.paper = timed_plan("paper", sc).result;
    r.exact = timed_plan(exact, sc).result;
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace cellfly::cli::reproduce
