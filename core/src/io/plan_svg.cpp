#include "cellfly/core/io/plan_svg.hpp"

#include <array>
#include <iomanip>
#include <sstream>

#include "cellfly/core/io/svg_document.hpp"

namespace cellfly::core {

namespace {

constexpr std::array<const char*, 6> kPalette{"#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
constexpr const char* kFont = "font-family=\"sans-serif\" ";
// Beyond this many handovers over all trajectories their labels would cover the map.
constexpr std::size_t kMaxHandoverLabels = 200;

std::string default_label(const PlanResult& r) {
  std::ostringstream os;
  os << r.method;
  if (r.feasible()) {
    os << std::fixed << std::setprecision(1) << ": " << r.length << " m";
  } else {
    os << ": infeasible (" << to_string(r.status) << ")";
  }
  return os.str();
}

// "g1→g2": the stations left and joined.
std::string handover_label(const Scenario& sc, const Handover& h) {
  return sc.stations[static_cast<std::size_t>(h.from)].id + "\u2192" + sc.stations[static_cast<std::size_t>(h.to)].id;
}

}  // namespace

std::string plan_svg(const Scenario& sc, const std::vector<PlanDrawing>& plans, const std::string& title,
                     const std::vector<std::vector<Vec2>>& highlights) {
  Vec2 lo = sc.start.cwiseMin(sc.goal);
  Vec2 hi = sc.start.cwiseMax(sc.goal);
  for (const Station& s : sc.stations) {
    lo = lo.cwiseMin(s.position - Vec2(s.radius, s.radius));
    hi = hi.cwiseMax(s.position + Vec2(s.radius, s.radius));
  }
  const Vec2 pad = 0.04 * (hi - lo) + Vec2(1.0, 1.0);
  SvgDocument svg(lo - pad, hi + pad, 900.0, 50.0);
  const bool many = sc.stations.size() > 300;
  std::size_t handovers = 0;
  for (const PlanDrawing& d : plans) handovers += d.plan->handovers.size();
  const bool label_handovers = handovers <= kMaxHandoverLabels;

  for (const Station& s : sc.stations) {
    svg.circle(s.position, s.radius,
               "fill=\"#4a90d9\" fill-opacity=\"0.10\" stroke=\"#4a90d9\" stroke-opacity=\"0.6\" stroke-width=\"1\"");
  }
  for (const Station& s : sc.stations) {
    svg.dot(s.position, many ? 1.0 : 3.0, "fill=\"#1b4f8a\"");
    if (!many) svg.text(s.position, s.id, std::string(kFont) + "font-size=\"11\" fill=\"#1b4f8a\"", {5, -5});
  }

  for (const std::vector<Vec2>& h : highlights) {
    svg.polyline(h,
                 "stroke=\"#ff00ff\" stroke-opacity=\"0.6\" stroke-width=\"9\" stroke-linecap=\"round\" "
                 "stroke-linejoin=\"round\"");
  }
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const PlanResult& r = *plans[i].plan;
    const std::string colour = plans[i].colour.empty() ? kPalette[i % kPalette.size()] : plans[i].colour;
    if (r.feasible() && r.waypoints.size() >= 2) {
      svg.polyline(r.waypoints, "stroke=\"" + colour + "\" stroke-width=\"2.5\" stroke-linejoin=\"round\"");
      // Pieces outside the coverage (the outage method): dashed.
      if (r.outage) {
        for (const OutagePiece& piece : r.outage->pieces) {
          svg.polyline({piece.from, piece.to}, "stroke=\"white\" stroke-width=\"3.5\"");
          svg.polyline({piece.from, piece.to},
                       "stroke=\"" + colour + "\" stroke-width=\"2.5\" stroke-dasharray=\"7 5\"");
        }
      }
      for (const Handover& h : r.handovers) {
        const bool turning = h.kind == HandoverKind::Turning;
        svg.dot(h.point, 4.5,
                turning ? "fill=\"" + colour + "\" stroke=\"#222\" stroke-width=\"1\""
                        : "fill=\"white\" stroke=\"" + colour + "\" stroke-width=\"2\"");
        if (label_handovers && h.from >= 0 && h.to >= 0) {
          svg.text(h.point, handover_label(sc, h), std::string(kFont) + "font-size=\"10\" fill=\"" + colour + "\"",
                   {6, 14});
        }
      }
    }
  }

  svg.dot(sc.start, 6.0, "fill=\"#2ca02c\" stroke=\"#222\" stroke-width=\"1\"");
  svg.text(sc.start, "start", std::string(kFont) + "font-size=\"13\" font-weight=\"bold\" fill=\"#222\"", {8, 16});
  svg.dot(sc.goal, 6.0, "fill=\"#111\" stroke=\"#fff\" stroke-width=\"1.5\"");
  svg.text(sc.goal, "goal", std::string(kFont) + "font-size=\"13\" font-weight=\"bold\" fill=\"#222\"", {8, 16});

  // Legend: one row per trajectory, then the handover markers.
  const double row = 18.0;
  const double rows = static_cast<double>(plans.size()) + 2.0;
  svg.screen_rect({10, 10}, {300, row * rows + 10}, "fill=\"white\" fill-opacity=\"0.85\" stroke=\"#999\"");
  double y = 10 + row;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const std::string colour = plans[i].colour.empty() ? kPalette[i % kPalette.size()] : plans[i].colour;
    svg.screen_line({20, y - 4}, {50, y - 4}, "stroke=\"" + colour + "\" stroke-width=\"3\"");
    const std::string label = plans[i].label.empty() ? default_label(*plans[i].plan) : plans[i].label;
    svg.screen_text({58, y}, label, std::string(kFont) + "font-size=\"12\" fill=\"#222\"");
    y += row;
  }
  svg.screen_text({58, y}, "turning handover", std::string(kFont) + "font-size=\"12\" fill=\"#222\"");
  svg.screen_text({20, y}, "\u25CF", std::string(kFont) + "font-size=\"14\" fill=\"#444\"");
  y += row;
  svg.screen_text({58, y}, "non-turning handover", std::string(kFont) + "font-size=\"12\" fill=\"#222\"");
  svg.screen_text({20, y}, "\u25CB", std::string(kFont) + "font-size=\"14\" fill=\"#444\"");
  if (!title.empty()) {
    svg.screen_text({svg.width() / 2 - 150, 30}, title,
                    std::string(kFont) + "font-size=\"16\" font-weight=\"bold\" fill=\"#222\"");
  }
  svg.scale_bar();
  return svg.str();
}

}  // namespace cellfly::core
