#include "cellfly/core/generators/instance_generator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "cellfly/core/generators/rng.hpp"

namespace cellfly::core {

Layout parse_layout(std::string_view name) {
  if (name == "uniform") return Layout::Uniform;
  if (name == "hex") return Layout::Hex;
  throw std::invalid_argument("unknown layout \"" + std::string(name) + "\" (known: uniform, hex)");
}

std::string_view to_string(Layout layout) { return layout == Layout::Hex ? "hex" : "uniform"; }

namespace {

Vec2 in_unit_disk(Rng& rng) {
  const double r = std::sqrt(rng.uniform());
  const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
  return {r * std::cos(a), r * std::sin(a)};
}

std::vector<Vec2> uniform_sites(const LayoutOptions& o, Rng& rng) {
  std::vector<Vec2> sites(o.stations);
  for (Vec2& p : sites) p = {rng.uniform(0.0, o.width), rng.uniform(0.0, o.height)};
  return sites;
}

std::vector<Vec2> hex_sites(const LayoutOptions& o, Rng& rng) {
  // Roughly square patch of a hexagonal lattice, filled row by row until L sites are kept.
  const double row_height = o.isd * std::sqrt(3.0) / 2.0;
  const auto expected = static_cast<double>(o.stations) / std::max(1e-9, 1.0 - o.hole_probability);
  const auto cols = static_cast<std::size_t>(std::ceil(std::sqrt(expected * row_height / o.isd)));
  std::vector<Vec2> sites;
  sites.reserve(o.stations);
  for (std::size_t row = 0; sites.size() < o.stations; ++row) {
    for (std::size_t col = 0; col < std::max<std::size_t>(cols, 1) && sites.size() < o.stations; ++col) {
      const Vec2 lattice((static_cast<double>(col) + (row % 2 ? 0.5 : 0.0)) * o.isd,
                         static_cast<double>(row) * row_height);
      const Vec2 offset = in_unit_disk(rng) * (o.jitter * o.isd);
      if (rng.uniform() < o.hole_probability) continue;
      sites.push_back(lattice + offset);
    }
  }
  return sites;
}

}  // namespace

Scenario generate_instance(const LayoutOptions& o, std::uint64_t seed) {
  if (o.stations == 0) throw std::invalid_argument("generate_instance: at least one station");
  if (!(o.radius > 0.0)) throw std::invalid_argument("generate_instance: radius must be positive");
  Rng rng(seed);
  const std::vector<Vec2> sites = o.layout == Layout::Hex ? hex_sites(o, rng) : uniform_sites(o, rng);
  Scenario sc = make_scenario(sites, o.radius, {0.0, 0.0}, {0.0, 0.0});
  sc.name = std::string(to_string(o.layout)) + "-L" + std::to_string(o.stations) + "-seed" + std::to_string(seed);

  // Covered points: a random station, then a uniform point of its disk.
  auto covered_point = [&]() -> Vec2 {  // a Vec2, not an Eigen expression of dead temporaries
    const auto i = static_cast<std::size_t>(rng.uniform() * static_cast<double>(sites.size()));
    return sites[std::min(i, sites.size() - 1)] + in_unit_disk(rng) * o.radius;
  };
  Vec2 lo = sites.front();
  Vec2 hi = sites.front();
  for (const Vec2& p : sites) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double wanted = 0.5 * (hi - lo).norm();
  sc.start = covered_point();
  Vec2 best = covered_point();
  for (int attempt = 0; attempt < 64 && (best - sc.start).norm() < wanted; ++attempt) {
    const Vec2 candidate = covered_point();
    if ((candidate - sc.start).norm() > (best - sc.start).norm()) best = candidate;
  }
  sc.goal = best;
  return sc;
}

}  // namespace cellfly::core
