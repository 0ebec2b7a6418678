#include "cellfly/core/generators/query_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cellfly/core/generators/rng.hpp"

namespace cellfly::core {

namespace {

std::size_t any_station(const Scenario& sc, Rng& rng) {
  return std::min(static_cast<std::size_t>(rng.uniform() * static_cast<double>(sc.stations.size())),
                  sc.stations.size() - 1);
}

// A uniform point of station i's disk.
Vec2 point_in_disk(const Scenario& sc, std::size_t i, Rng& rng) {
  const double r = std::sqrt(rng.uniform()) * sc.stations[i].radius;
  const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
  return Vec2(sc.stations[i].position + r * Vec2(std::cos(a), std::sin(a)));
}

std::string metres(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

void require_stations(const Scenario& sc, const char* what) {
  if (sc.stations.empty()) throw std::invalid_argument(std::string(what) + ": the network has no stations");
}

}  // namespace

std::vector<Query> crossing_queries(const Scenario& sc, std::size_t count, std::uint64_t seed) {
  require_stations(sc, "crossing queries");
  Rng rng(seed);
  auto covered = [&] { return point_in_disk(sc, any_station(sc, rng), rng); };
  Vec2 lo = sc.stations.front().position;
  Vec2 hi = lo;
  for (const Station& s : sc.stations) {
    lo = lo.cwiseMin(s.position);
    hi = hi.cwiseMax(s.position);
  }
  const double wanted = 0.5 * (hi - lo).norm();
  std::vector<Query> pairs;
  pairs.reserve(count);
  while (pairs.size() < count) {
    const Vec2 s = covered();
    Vec2 t = covered();
    for (int k = 0; k < 64 && (t - s).norm() < wanted; ++k) {
      const Vec2 c = covered();
      if ((c - s).norm() > (t - s).norm()) t = c;
    }
    pairs.push_back({s, t});
  }
  return pairs;
}

std::vector<Query> mission_queries(const Scenario& sc, std::size_t count, double near, double far, std::uint64_t seed) {
  require_stations(sc, "mission queries");
  if (!(near >= 0.0) || !(far >= near) || !std::isfinite(far)) {
    throw std::invalid_argument("mission queries: the distance band must satisfy 0 <= near <= far (got " +
                                metres(near) + " to " + metres(far) + " m)");
  }
  constexpr int kDraws = 100000;
  Rng rng(seed);
  std::vector<Query> pairs;
  pairs.reserve(count);
  while (pairs.size() < count) {
    const Vec2 s = point_in_disk(sc, any_station(sc, rng), rng);
    bool found = false;
    for (int tries = 0; tries < kDraws && !found; ++tries) {
      const std::size_t j = any_station(sc, rng);
      const double d = (sc.stations[j].position - s).norm();
      if (d < near || d > far) continue;
      pairs.push_back({s, point_in_disk(sc, j, rng)});
      found = true;
    }
    if (!found) {
      throw std::invalid_argument("mission queries: no station centre " + metres(near) + " to " + metres(far) +
                                  " m from a start in " + std::to_string(kDraws) +
                                  " draws; the band does not fit this network");
    }
  }
  return pairs;
}

}  // namespace cellfly::core
