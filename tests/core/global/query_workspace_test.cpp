#include "cellfly/core/global/query_workspace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cellfly/core/generators/instance_generator.hpp"
#include "cellfly/core/global/global_network.hpp"

namespace cellfly::core::global {
namespace {

const GlobalOptions::Search kBothSearches[] = {GlobalOptions::Search::Corners, GlobalOptions::Search::Intervals};

GlobalOptions with_search(GlobalOptions::Search search) {
  GlobalOptions options;
  options.search = search;
  options.landmarks_from_corners = 0;  // landmark bounds on these small graphs too
  return options;
}

// Bit for bit: a query depends on the network and its ends only, not on the workspace's past.
void expect_identical(const PlanResult& a, const PlanResult& b) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.length, b.length);
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.waypoints, b.waypoints);
  EXPECT_EQ(a.stats.fallbacks, b.stats.fallbacks);
}

// A hexagonal network with holes, and pairs of points near stations across it.
Scenario holed_network() {
  LayoutOptions o;
  o.layout = Layout::Hex;
  o.stations = 150;
  o.isd = 900.0;
  o.radius = 500.0;
  o.hole_probability = 0.15;
  return generate_instance(o, 23);
}

std::vector<Query> crossings(const Scenario& sc, std::size_t count) {
  std::vector<Query> q;
  const std::size_t n = sc.stations.size();
  for (std::size_t i = 0; i < count; ++i) {
    q.push_back({sc.stations[(13 * i) % n].position + Vec2(25.0, -15.0),
                 sc.stations[(13 * i + n / 2 + i) % n].position + Vec2(-35.0, 20.0)});
  }
  return q;
}

// Two threads, each with its own workspace, query one shared const network at once (one in
// order, one in reverse, several rounds) and get what sequential queries on one workspace
// get, which is what a fresh workspace per query gets.
TEST(QueryWorkspace, ThreadsWithTheirOwnWorkspacesAgreeWithSequentialQueries) {
  const Scenario sc = holed_network();
  const std::vector<Query> queries = crossings(sc, 30);
  for (const auto search : kBothSearches) {
    const GlobalNetwork net(sc, with_search(search));
    ASSERT_FALSE(net.degenerate());
    ASSERT_EQ(net.uses_corner_graph(), search == GlobalOptions::Search::Corners);
    std::vector<PlanResult> sequential;
    QueryWorkspace workspace(net);
    int searched = 0;
    for (const Query& q : queries) {
      QueryStats stats;
      sequential.push_back(net.query(q.start, q.goal, workspace, &stats));
      if (sequential.back().feasible() && !stats.straight) ++searched;
    }
    ASSERT_GE(searched, 10);  // the searches themselves are exercised, not only straight answers
    for (std::size_t i = 0; i < queries.size(); ++i) {
      expect_identical(net.query(queries[i].start, queries[i].goal), sequential[i]);
    }

    constexpr int kRounds = 3;
    std::vector<std::vector<PlanResult>> answers(2, std::vector<PlanResult>(kRounds * queries.size()));
    auto worker = [&](int t) {
      QueryWorkspace own(net);
      for (int round = 0; round < kRounds; ++round) {
        for (std::size_t k = 0; k < queries.size(); ++k) {
          const std::size_t i = t == 0 ? k : queries.size() - 1 - k;
          answers[static_cast<std::size_t>(t)][round * queries.size() + i] =
              net.query(queries[i].start, queries[i].goal, own);
        }
      }
    };
    std::thread first(worker, 0);
    std::thread second(worker, 1);
    first.join();
    second.join();
    for (const std::vector<PlanResult>& thread_answers : answers) {
      for (std::size_t j = 0; j < thread_answers.size(); ++j) {
        expect_identical(thread_answers[j], sequential[j % queries.size()]);
      }
    }
  }
}

// The ring round a hole (GlobalNetwork.GoesAroundAHole's hand length), queried on another
// thread with a workspace made there and with one made on the building thread.
TEST(QueryWorkspace, AnotherThreadGetsTheHandLength) {
  std::vector<Disk> ring;
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3.0;
    ring.push_back({{1.8 * std::cos(a), 1.8 * std::sin(a)}, 1.0});
  }
  const Vec2 s(-1.8, 0.0);
  const Vec2 t(1.8, 0.0);
  const double rho = 0.9 * std::sqrt(3.0) - std::sqrt(0.19);
  const Vec2 c150(-rho * std::sqrt(3.0) / 2.0, rho / 2.0);
  const double hand = 2.0 * (s - c150).norm() + 2.0 * rho;
  for (const auto search : kBothSearches) {
    const GlobalNetwork net(ring, {}, with_search(search));
    QueryWorkspace made_here(net);
    const PlanResult here = net.query(s, t, made_here);
    EXPECT_NEAR(here.length, hand, 1e-12);
    PlanResult made_there;
    PlanResult handed_over;
    std::thread worker([&] {
      QueryWorkspace own(net);
      made_there = net.query(s, t, own);
      handed_over = net.query(s, t, made_here);
    });
    worker.join();
    expect_identical(made_there, here);
    expect_identical(handed_over, here);
  }
}

TEST(QueryWorkspace, ServesOnlyItsOwnNetwork) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}};
  const GlobalNetwork a(disks);
  const GlobalNetwork b(disks);
  QueryWorkspace for_a(a);
  EXPECT_NEAR(a.query({0.0, -0.9}, {1.6, -0.9}, for_a).length, 2.0 * std::sqrt(0.73), 1e-12);
  EXPECT_THROW((void)b.query({0.0, -0.9}, {1.6, -0.9}, for_a), std::invalid_argument);
}

// Moving a network keeps its search, so the workspaces made for it still serve it.
TEST(QueryWorkspace, SurvivesMovingItsNetwork) {
  const std::vector<Disk> disks{{{0.0, 0.0}, 1.0}, {{1.6, 0.0}, 1.0}};
  GlobalNetwork built(disks);
  QueryWorkspace workspace(built);
  const GlobalNetwork moved(std::move(built));
  EXPECT_NEAR(moved.query({0.0, -0.9}, {1.6, -0.9}, workspace).length, 2.0 * std::sqrt(0.73), 1e-12);
}

}  // namespace
}  // namespace cellfly::core::global
