#include "cellfly/core/geodetic/geodetic_projection.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <mutex>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <proj.h>

#include "cellfly/core/geodetic/geodesic.hpp"

namespace cellfly::core {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::string format(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

struct GeodeticProjection::Impl {
  std::mutex mutex;
  PJ_CONTEXT* context = nullptr;
  PJ* pj = nullptr;

  explicit Impl(const std::string& definition) {
    context = proj_context_create();
    proj_log_level(context, PJ_LOG_NONE);
    pj = proj_create(context, definition.c_str());
    if (pj == nullptr) {
      const std::string why = proj_context_errno_string(context, proj_context_errno(context));
      proj_context_destroy(context);
      throw std::runtime_error("PROJ cannot create \"" + definition + "\": " + why);
    }
  }
  ~Impl() {
    proj_destroy(pj);
    proj_context_destroy(context);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  PJ_COORD transform(PJ_DIRECTION direction, double a, double b) {
    const std::lock_guard lock(mutex);
    return proj_trans(pj, direction, proj_coord(a, b, 0.0, 0.0));
  }
};

GeodeticProjection::GeodeticProjection(Vec2 centre) : centre_(centre) {
  std::ostringstream def;
  def << std::setprecision(17) << "+proj=sterea +lat_0=" << centre.y() << " +lon_0=" << centre.x()
      << " +k=1 +x_0=0 +y_0=0 +ellps=WGS84";
  definition_ = def.str();
  impl_ = std::make_shared<Impl>(definition_);
}

GeodeticProjection GeodeticProjection::centred_on(const std::vector<Vec2>& lonlat) {
  // The mean of the unit vectors from the Earth's centre (a sphere suffices for a centre).
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  for (const Vec2& p : lonlat) {
    const double lon = p.x() * kDegree;
    const double lat = p.y() * kDegree;
    x += std::cos(lat) * std::cos(lon);
    y += std::cos(lat) * std::sin(lon);
    z += std::sin(lat);
  }
  // Points spread evenly around the globe have no mean direction; they also fail the reach
  // check, which the first point's position makes fail cleanly.
  if (std::hypot(x, y, z) < 1e-9 * static_cast<double>(lonlat.size())) return GeodeticProjection(lonlat.front());
  const double lat = std::atan2(z, std::hypot(x, y)) / kDegree;
  const double lon = (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x) / kDegree;
  return GeodeticProjection({lon, std::clamp(lat, -89.999, 89.999)});
}

Vec2 GeodeticProjection::to_metres(Vec2 lonlat) const {
  const PJ_COORD c = impl_->transform(PJ_FWD, proj_torad(lonlat.x()), proj_torad(lonlat.y()));
  return {c.xy.x, c.xy.y};
}

Vec2 GeodeticProjection::to_lonlat(Vec2 metres) const {
  const PJ_COORD c = impl_->transform(PJ_INV, metres.x(), metres.y());
  return {proj_todeg(c.lp.lam), proj_todeg(c.lp.phi)};
}

double GeodeticProjection::reach(Vec2 lonlat) const { return geodesic_distance(centre_, lonlat); }

double GeodeticProjection::scale_error(Vec2 lonlat) const {
  // A 1 m step north, measured in the plane and on the ellipsoid (conformal: the scale is
  // the same in every direction).
  const Vec2 xy = to_metres(lonlat);
  const Vec2 north = to_lonlat(xy + Vec2(0.0, 1.0));
  return std::abs(1.0 / geodesic_distance(lonlat, north) - 1.0);
}

std::string lonlat_error(Vec2 p) {
  if (!std::isfinite(p.x())) return "longitude " + format(p.x()) + " is not finite";
  if (!std::isfinite(p.y())) return "latitude " + format(p.y()) + " is not finite";
  if (std::abs(p.x()) > 180.0) return "longitude " + format(p.x()) + " is out of range [-180, 180]";
  if (!(std::abs(p.y()) < 90.0)) return "latitude " + format(p.y()) + " is out of range (-90, 90)";
  return "";
}

}  // namespace cellfly::core
