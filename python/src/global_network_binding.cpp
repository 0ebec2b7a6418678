// cellfly.GlobalNetwork: the `global` method's preprocessed network, for many start -> goal
// queries; the GIL is released while the network is built and while queries run.

#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cellfly/core/global/global_network.hpp"

namespace py = pybind11;

namespace cellfly::python {

namespace {

// The query workspaces of one network, each lent to one query at a time: Python threads may
// query a network at once (the GIL is released), and each query needs a workspace of its own.
class WorkspacePool {
 public:
  explicit WorkspacePool(const core::global::GlobalNetwork& network) : network_(network) {
    idle_.push_back(std::make_unique<core::global::QueryWorkspace>(network_));
  }

  // A workspace for the lifetime of the lease, an idle one when there is one.
  class Lease {
   public:
    explicit Lease(WorkspacePool& pool) : pool_(pool), workspace_(pool.take()) {}
    ~Lease() { pool_.give_back(std::move(workspace_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    core::global::QueryWorkspace& operator*() const { return *workspace_; }

   private:
    WorkspacePool& pool_;
    std::unique_ptr<core::global::QueryWorkspace> workspace_;
  };

 private:
  const core::global::GlobalNetwork& network_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<core::global::QueryWorkspace>> idle_;

  std::unique_ptr<core::global::QueryWorkspace> take() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!idle_.empty()) {
        std::unique_ptr<core::global::QueryWorkspace> w = std::move(idle_.back());
        idle_.pop_back();
        return w;
      }
    }
    return std::make_unique<core::global::QueryWorkspace>(network_);
  }
  void give_back(std::unique_ptr<core::global::QueryWorkspace> w) {
    const std::lock_guard<std::mutex> lock(mutex_);
    idle_.push_back(std::move(w));
  }
};

struct NetworkObject {
  std::shared_ptr<const core::Scenario> scenario;
  std::unique_ptr<core::global::GlobalNetwork> network;
  std::unique_ptr<WorkspacePool> workspaces;  // of `network`
};

core::global::GlobalOptions::Search search_kind(const std::string& name) {
  if (name == "auto") return core::global::GlobalOptions::Search::Automatic;
  if (name == "intervals") return core::global::GlobalOptions::Search::Intervals;
  if (name == "corners") return core::global::GlobalOptions::Search::Corners;
  throw std::invalid_argument("search must be \"auto\", \"intervals\" or \"corners\", got \"" + name + "\"");
}

std::vector<core::Vec2> point_rows(const py::handle& value, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 2 || a.shape(1) != 2)
    throw std::invalid_argument(std::string(what) + " must be an (n, 2) array");
  std::vector<core::Vec2> out(static_cast<std::size_t>(a.shape(0)));
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = {a.data()[2 * i], a.data()[2 * i + 1]};
    if (!std::isfinite(out[i].x()) || !std::isfinite(out[i].y())) {
      throw std::invalid_argument(std::string(what) + "[" + std::to_string(i) + "] is not finite");
    }
  }
  return out;
}

// Queries i = first, first + step, ... of starts -> goals into results, with one workspace.
void answer(const NetworkObject& n, const std::vector<core::Vec2>& starts, const std::vector<core::Vec2>& goals,
            std::size_t first, std::size_t step, std::vector<core::PlanResult>& results) {
  const WorkspacePool::Lease workspace(*n.workspaces);
  for (std::size_t i = first; i < starts.size(); i += step)
    results[i] = n.network->query(starts[i], goals[i], *workspace);
}

}  // namespace

void bind_global_network(py::module_& m) {
  py::class_<NetworkObject>(m, "GlobalNetwork",
                            R"(The scenario's network prepared once for many queries (the `global` method).

GlobalNetwork(scenario, search="auto"): search "auto" (the corner graph where the coverage is
sparse, else the navigation mesh), "intervals" or "corners". query(start, goal) answers one
start -> goal pair exactly as cellfly.plan(..., method="global") would.)")
      .def(py::init([](const ScenarioObject& s, const std::string& search) {
             core::global::GlobalOptions options;
             options.search = search_kind(search);
             NetworkObject out{s.scenario, nullptr, nullptr};
             py::gil_scoped_release release;
             out.network = std::make_unique<core::global::GlobalNetwork>(*s.scenario, options);
             out.workspaces = std::make_unique<WorkspacePool>(*out.network);
             return out;
           }),
           py::arg("scenario"), py::arg("search") = "auto")
      .def(
          "query",
          [](const NetworkObject& n, const py::handle& start, const py::handle& goal) {
            const core::Query q{to_point(start, "start"), to_point(goal, "goal")};
            PlanObject out{{}, n.scenario, q};
            {
              py::gil_scoped_release release;
              const WorkspacePool::Lease workspace(*n.workspaces);
              out.result = n.network->query(q.start, q.goal, *workspace);
            }
            return out;
          },
          py::arg("start"), py::arg("goal"), "The shortest start -> goal path in the coverage: a Plan.")
      .def(
          "query_many",
          [](const NetworkObject& n, const py::handle& starts, const py::handle& goals, unsigned threads) {
            const std::vector<core::Vec2> s = point_rows(starts, "starts");
            const std::vector<core::Vec2> g = point_rows(goals, "goals");
            if (s.size() != g.size()) {
              throw std::invalid_argument("starts and goals differ in length (" + std::to_string(s.size()) + " and " +
                                          std::to_string(g.size()) + ")");
            }
            if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
            std::vector<core::PlanResult> results(s.size());
            {
              py::gil_scoped_release release;
              if (threads == 1 || s.size() < 2) {
                answer(n, s, g, 0, 1, results);
              } else {
                std::vector<std::exception_ptr> errors(threads);
                std::vector<std::thread> workers;
                for (unsigned t = 0; t < threads; ++t) {
                  workers.emplace_back([&, t] {
                    try {
                      answer(n, s, g, t, threads, results);
                    } catch (...) {
                      errors[t] = std::current_exception();
                    }
                  });
                }
                for (std::thread& w : workers) w.join();
                for (const std::exception_ptr& e : errors) {
                  if (e) std::rethrow_exception(e);
                }
              }
            }
            py::list out(s.size());
            for (std::size_t i = 0; i < s.size(); ++i) {
              out[i] = py::cast(PlanObject{std::move(results[i]), n.scenario, core::Query{s[i], g[i]}});
            }
            return out;
          },
          py::arg("starts"), py::arg("goals"), py::arg("threads") = 1,
          "One Plan per row of starts and goals ((n, 2) arrays), as query() would give; threads=0: one per core.")
      .def_property_readonly("uses_corner_graph", [](const NetworkObject& n) { return n.network->uses_corner_graph(); })
      .def_property_readonly("memory_bytes", [](const NetworkObject& n) { return n.network->memory_bytes(); })
      .def("__repr__", [](const NetworkObject& n) {
        return "GlobalNetwork(" + std::to_string(n.scenario->stations.size()) + " stations, " +
               (n.network->uses_corner_graph() ? "corner graph" : "navigation mesh") + ")";
      });
}

}  // namespace cellfly::python
