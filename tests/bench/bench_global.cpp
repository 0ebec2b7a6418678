// The global method at network scale and against the other methods, side by side in one run.
//   build/tests/bench/bench_global            (docs/benchmarks/global-network-scale.md; about two minutes)
//   build/tests/bench/bench_global --quick    (L <= 10,000 and fewer instances)
// Prints Markdown tables. Times are CPU seconds of the process (CLOCK_PROCESS_CPUTIME_ID, one
// thread), the measure to read on a shared machine. Every row runs in its own child process,
// so its peak resident memory (getrusage ru_maxrss) is its own, and a method that runs away
// is stopped by a time limit instead of stalling the run.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/generators/query_generator.hpp"
#include "cellfly/core/generators/rng.hpp"
#include "cellfly/core/global/global_network.hpp"
#include "cellfly/core/planner_registry.hpp"
#include "cellfly/core/scenario_error.hpp"
#include "cellfly/geometry/huge_pages.hpp"

namespace {

using namespace cellfly::core;

constexpr std::uint64_t kNetworkSeed = 4;
constexpr std::uint64_t kQuerySeed = 2024;

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// Runs `work` in a child process killed after `seconds`; its text, or nothing when it failed
// or ran out of time.
std::optional<std::string> in_child(const std::function<std::string()>& work, unsigned seconds) {
  std::fflush(stdout);
  int fd[2];
  if (pipe(fd) != 0) return std::nullopt;
  const pid_t pid = fork();
  if (pid < 0) return std::nullopt;
  if (pid == 0) {
    close(fd[0]);
    alarm(seconds);
    std::string text;
    try {
      text = work();
    } catch (const std::exception& e) {
      text = std::string("error: ") + e.what();
    }
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = write(fd[1], text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(fd[1]);
  std::string text;
  char buffer[4096];
  for (ssize_t n; (n = read(fd[0], buffer, sizeof buffer)) > 0;) text.append(buffer, static_cast<std::size_t>(n));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return text;
}

std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string ratio(double x) { return fixed(x, x < 10.0 ? 1 : 0) + "x"; }

// Hexagonal sites at inter-site distance isd (10% jitter, 5% missing), or uniform sites at 2
// per km^2 (a box of L * 0.5 km^2); R = 500 m.
LayoutOptions layout(const std::string& name, std::size_t stations) {
  LayoutOptions o;
  o.stations = stations;
  o.radius = 500.0;
  if (name == "uniform") {
    o.layout = Layout::Uniform;
    o.width = o.height = std::sqrt(static_cast<double>(stations) * 0.5e6);
  } else {
    o.layout = Layout::Hex;
    o.isd = std::stod(name.substr(3));
  }
  return o;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(k, v.size() - 1)];
}

// One network: preprocessing, memory, and `count` queries on it.
std::string scale_row(const std::string& name, std::size_t stations, std::size_t count, bool missions = false,
                      const global::GlobalOptions& options = {}) {
  const Scenario sc = generate_instance(layout(name, stations), kNetworkSeed);
  const std::vector<Query> pairs =
      missions ? mission_queries(sc, count, 10000.0, 30000.0, kQuerySeed + 1) : crossing_queries(sc, count, kQuerySeed);
  const double rss_before = peak_rss_mb();
  const double t0 = cpu_seconds();
  const global::GlobalNetwork net(sc, options);
  global::QueryWorkspace workspace(net);  // set up once, as the network's preprocessing
  const double prep = cpu_seconds() - t0;
  std::vector<double> ms;
  double feasible = 0.0;
  double straight = 0.0;
  double nodes = 0.0;
  for (const Query& q : pairs) {
    global::QueryStats st;
    const double c0 = cpu_seconds();
    const PlanResult r = net.query(q.start, q.goal, workspace, &st);
    ms.push_back(1e3 * (cpu_seconds() - c0));
    feasible += r.feasible() ? 1.0 : 0.0;
    straight += st.straight ? 1.0 : 0.0;
    nodes += static_cast<double>(st.nodes_generated);
  }
  double mean = 0.0;
  for (double m : ms) mean += m;
  mean /= static_cast<double>(ms.size());
  const double n = static_cast<double>(pairs.size());
  std::ostringstream os;
  os << "| " << name << " | " << stations << " | " << (net.uses_corner_graph() ? "corners" : "intervals") << " | "
     << fixed(prep, 3) << " | " << fixed(static_cast<double>(net.memory_bytes()) / 1048576.0, 1) << " | "
     << fixed(peak_rss_mb(), 1) << " (" << fixed(rss_before, 1) << ") | " << fixed(mean, 3) << " | "
     << fixed(percentile(ms, 0.5), 3) << " | " << fixed(percentile(ms, 0.95), 3) << " | "
     << fixed(percentile(ms, 1.0), 3) << " | " << fixed(ms.front(), 3) << " | " << fixed(100.0 * feasible / n, 0)
     << " | " << fixed(100.0 * straight / n, 0) << " | " << fixed(nodes / n, 0) << " |\n";
  return os.str();
}

struct Timed {
  bool ok = false;  // planned (feasible or not) within its limits
  bool feasible = false;
  double length = 0.0;
  double cpu = 0.0;  // seconds
};

// One plan in a child process: "ok feasible length cpu", or not ok (limit, time out).
Timed timed_plan(const std::string& method, const Scenario& sc, unsigned seconds) {
  const auto text = in_child(
      [&] {
        auto planner = make_planner(method);
        try {
          (void)planner->plan(sc);  // warm-up: the process's first plan pays for page faults and lazy set-up
          const double t0 = cpu_seconds();
          const PlanResult r = planner->plan(sc);
          const double dt = cpu_seconds() - t0;
          char buf[128];
          std::snprintf(buf, sizeof buf, "1 %d %.17g %.17g", r.feasible() ? 1 : 0, r.length, dt);
          return std::string(buf);
        } catch (const LimitError&) {
          return std::string("0 0 0 0");
        }
      },
      seconds);
  Timed t;
  if (!text) return t;
  int ok = 0;
  int feasible = 0;
  if (std::sscanf(text->c_str(), "%d %d %lf %lf", &ok, &feasible, &t.length, &t.cpu) != 4) return t;
  t.ok = ok != 0;
  t.feasible = feasible != 0;
  return t;
}

// global against visibility at L stations: one plan each per instance (global's includes its
// preprocessing), and global's query alone on a network built beforehand.
std::string versus_visibility_row(const std::string& name, std::size_t stations, std::size_t instances) {
  double vis = 0.0;
  double glob = 0.0;
  double query = 0.0;
  double worst = 0.0;
  int feasible = 0;
  int agree = 0;
  for (std::size_t i = 0; i < instances; ++i) {
    const Scenario sc = generate_instance(layout(name, stations), instance_seed(kQuerySeed, i));
    const Timed v = timed_plan("visibility", sc, 600);
    const Timed g = timed_plan("global", sc, 600);
    const auto q = in_child(
        [&] {
          const global::GlobalNetwork net(sc);
          global::QueryWorkspace workspace(net);
          (void)net.query(sc.start, sc.goal, workspace);  // warm-up
          const double t0 = cpu_seconds();
          const int reps = 20;
          for (int k = 0; k < reps; ++k) (void)net.query(sc.start, sc.goal, workspace);
          return std::to_string((cpu_seconds() - t0) / reps);
        },
        600);
    vis += v.cpu;
    glob += g.cpu;
    query += q ? std::stod(*q) : 0.0;
    agree += v.ok && g.ok && v.feasible == g.feasible ? 1 : 0;
    if (v.feasible && g.feasible) {
      ++feasible;
      worst = std::max(worst, std::abs(g.length - v.length) / v.length);
    }
  }
  const double n = static_cast<double>(instances);
  std::ostringstream os;
  char rel[32];
  std::snprintf(rel, sizeof rel, "%.1e", worst);
  os << "| " << name << " | " << stations << " | " << instances << " (" << feasible << ") | " << fixed(1e3 * vis / n, 1)
     << " | " << fixed(1e3 * glob / n, 2) << " | " << fixed(1e3 * query / n, 3) << " | " << ratio(vis / glob) << " | "
     << ratio(vis / query) << " | " << agree << "/" << instances << " | " << rel << " |\n";
  return os.str();
}

// The paper's maps (L stations uniform in 3 km x 3 km, R = 500 m): global against visibility,
// method2 at Q = 8 and the paper method with branch and bound, on the instances feasible for
// global.
std::string versus_baselines_row(std::size_t stations, std::size_t instances) {
  const std::vector<std::string> methods{"global", "visibility", "method2", "paper"};
  std::vector<double> cpu(methods.size(), 0.0);
  std::vector<int> planned(methods.size(), 0);
  std::vector<int> not_longer(methods.size(), 0);   // global's length <= the method's
  std::vector<double> excess(methods.size(), 0.0);  // largest (method - global) / global
  std::vector<double> mean_excess(methods.size(), 0.0);
  int feasible = 0;
  for (std::uint64_t i = 0; feasible < static_cast<int>(instances) && i < 20 * instances; ++i) {
    LayoutOptions o;
    o.layout = Layout::Uniform;
    o.stations = stations;
    const Scenario sc = generate_instance(o, instance_seed(kQuerySeed, i));
    std::vector<Timed> t;
    for (const std::string& m : methods) t.push_back(timed_plan(m, sc, 40));
    if (!t[0].feasible) continue;
    ++feasible;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (!t[m].ok || !t[m].feasible) continue;
      ++planned[m];
      cpu[m] += t[m].cpu;
      const double e = (t[m].length - t[0].length) / t[0].length;
      excess[m] = std::max(excess[m], e);
      mean_excess[m] += e;
      not_longer[m] += t[0].length <= t[m].length * (1.0 + 1e-9) ? 1 : 0;
    }
  }
  std::ostringstream os;
  auto ms = [&](std::size_t m) { return planned[m] ? 1e3 * cpu[m] / planned[m] : 0.0; };
  auto pct = [&](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2g %%", 100.0 * x);
    return std::string(buf);
  };
  os << "| " << stations << " | " << feasible;
  for (std::size_t m = 0; m < methods.size(); ++m)
    os << " | " << fixed(ms(m), 3) << (planned[m] < feasible ? " (" + std::to_string(planned[m]) + " planned)" : "");
  for (std::size_t m = 1; m < methods.size(); ++m) os << " | " << ratio(ms(m) / ms(0));
  for (std::size_t m = 2; m < methods.size(); ++m) {
    os << " | " << (planned[m] ? pct(mean_excess[m] / planned[m]) : "-") << " / " << pct(excess[m]);
  }
  os << " | " << not_longer[1] << ", " << not_longer[2] << ", " << not_longer[3] << " of " << planned[1] << ", "
     << planned[2] << ", " << planned[3] << " |\n";
  return os.str();
}

void print_or_fail(const std::optional<std::string>& row, const std::string& what) {
  std::fputs(row ? row->c_str() : ("| " + what + " | failed or out of time |\n").c_str(), stdout);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  cellfly::geometry::restart_with_huge_page_malloc(argv);  // as the command line does
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::vector<std::size_t> sizes =
      quick ? std::vector<std::size_t>{1000, 10000} : std::vector<std::size_t>{1000, 10000, 100000};
  const std::size_t queries = quick ? 50 : 200;

  std::printf("## global at network scale\n\n");
  std::printf(
      "Preprocessing (CPU s), bytes held by the preprocessed structures, the row's peak resident\n"
      "memory (before preprocessing in parentheses), and %zu queries on the network (CPU ms; first:\n"
      "the network's first query, which also sets up the per-thread search storage).\n\n",
      queries);
  std::printf(
      "| layout | L | search | preprocess s | structures MB | peak RSS MB | query mean ms | median | p95 | max | first "
      "| feasible %% | straight %% | nodes |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"hex600", "hex800", "hex1000", "uniform"}) {
    for (std::size_t l : sizes) {
      print_or_fail(in_child([&] { return scale_row(name, l, queries); }, 600), name + " | " + std::to_string(l));
    }
  }

  std::printf("\n## global at network scale, mission-length queries\n\n");
  std::printf(
      "The same networks and columns, with %zu query pairs 10-30 km apart (a UAV mission) instead\n"
      "of crossings of the whole network.\n\n",
      queries);
  std::printf(
      "| layout | L | search | preprocess s | structures MB | peak RSS MB | query mean ms | median | p95 | max | first "
      "| feasible %% | straight %% | nodes |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"hex600", "hex800", "hex1000", "uniform"}) {
    const std::size_t l = sizes.back();
    print_or_fail(in_child([&] { return scale_row(name, l, queries, true); }, 600), name + " | " + std::to_string(l));
  }

  std::printf("\n## global's two searches side by side\n\n");
  std::printf(
      "The crossing queries of the first table with each search forced (GlobalOptions::Search):\n"
      "the corner graph with landmark bounds, and the interval search over the navigation mesh.\n\n");
  std::printf(
      "| layout | L | search | preprocess s | structures MB | peak RSS MB | query mean ms | median | p95 | max | first "
      "| feasible %% | straight %% | nodes |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"hex1000", "uniform"}) {
    for (const auto search : {global::GlobalOptions::Search::Corners, global::GlobalOptions::Search::Intervals}) {
      global::GlobalOptions options;
      options.search = search;
      const std::size_t l = sizes.back();
      print_or_fail(in_child([&] { return scale_row(name, l, queries, false, options); }, 600),
                    name + " | " + std::to_string(l));
    }
  }

  const std::size_t instances = quick ? 3 : 8;
  std::printf("\n## global against visibility at L = 1,000\n\n");
  std::printf(
      "Mean CPU ms per instance: one plan each (global's includes its preprocessing; each after\n"
      "one untimed warm-up plan), and global's query alone on the network built beforehand. Ratios are visibility / "
      "global. Agree: same\n"
      "status; length: the largest relative difference where both are feasible.\n\n");
  std::printf(
      "| layout | L | instances (feasible) | visibility ms | global plan ms | global query ms | plan ratio | query "
      "ratio | agree | length |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const std::string name : {"hex800", "hex1000", "uniform"}) {
    print_or_fail(versus_visibility_row(name, 1000, instances), name);
  }

  const std::size_t seed_instances = quick ? 4 : 12;
  std::printf("\n## global against the paper's methods (L uniform stations in 3 km x 3 km, R = 500 m)\n\n");
  std::printf(
      "Instances feasible for global; mean CPU ms per plan (preprocessing included, after one\n"
      "untimed warm-up plan of the same instance) of global, visibility, method2 (Q = 8) and\n"
      "paper (branch and bound), each instance and method limited to 40 s; time\n"
      "ratios to global; length above global's (mean / largest); and on how many instances\n"
      "global's length is at most visibility's, method2's, paper's (within 1e-9 relative).\n\n");
  std::printf(
      "| L | instances | global ms | visibility ms | method2 ms | paper ms | visibility / global | method2 / global | "
      "paper / global | method2 above | paper above | global not longer |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t l : {10, 20, 30}) print_or_fail(versus_baselines_row(l, seed_instances), std::to_string(l));
  return 0;
}
