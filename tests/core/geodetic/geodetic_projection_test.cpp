#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cellfly/core/geodetic/geodesic.hpp"
#include "cellfly/core/geodetic/geodetic_projection.hpp"

namespace cellfly::core {
namespace {

// PROJ's own direct geodesic problem, independent of the projection under test.
Vec2 destination(Vec2 from, double azimuth_deg, double metres) {
  return geodesic_destination(from, azimuth_deg, metres);
}

const std::vector<Vec2> kCentres{{0.0, 0.0},     {13.4, 52.5},  {-70.6, -33.4},
                                 {151.2, -60.0}, {-21.9, 75.0}, {179.9, 10.0}};

TEST(GeodeticProjection, CentreMapsToTheOrigin) {
  for (const Vec2& c : kCentres) {
    const GeodeticProjection p(c);
    EXPECT_LT(p.to_metres(c).norm(), 1e-6) << c.transpose();
    EXPECT_LT(p.scale_error(c), 1e-8);
  }
}

TEST(GeodeticProjection, RoundTripsWithinItsReach) {
  for (const Vec2& c : kCentres) {
    const GeodeticProjection p(c);
    for (double azimuth = 0.0; azimuth < 360.0; azimuth += 37.0) {
      for (const double d : {1.0, 1e3, 1e5, 5e5, kMaxProjectionReach}) {
        const Vec2 q = destination(c, azimuth, d);
        const Vec2 back = p.to_lonlat(p.to_metres(q));
        // Longitudes across the antimeridian may come back as their +-360 twin.
        EXPECT_NEAR(std::remainder(back.x() - q.x(), 360.0), 0.0, 1e-10) << c.transpose() << " " << azimuth << " " << d;
        EXPECT_NEAR(back.y(), q.y(), 1e-10);
        const Vec2 xy = p.to_metres(q);
        EXPECT_LT((p.to_metres(p.to_lonlat(xy)) - xy).norm(), 1e-6);
        EXPECT_NEAR(p.reach(q), d, 1e-6 * d + 1e-6);
      }
    }
  }
}

TEST(GeodeticProjection, IsStereographicInItsScale) {
  // On a sphere of radius R the stereographic scale at great-circle distance d is
  // 1 / cos^2(d / 2R); R between the ellipsoid's extremes (6357 and 6399 km) brackets it.
  const GeodeticProjection p({13.4, 52.5});
  for (const double d : {5e4, 1.27e5, 5e5, 1e6}) {
    const double e = p.scale_error(destination({13.4, 52.5}, 60.0, d));
    auto sphere = [&](double radius) { return 1.0 / std::pow(std::cos(d / (2.0 * radius)), 2) - 1.0; };
    EXPECT_GT(e, sphere(6.41e6)) << d;
    EXPECT_LT(e, sphere(6.35e6)) << d;
  }
  // The documented 1e-4 radius and the scale at the reach limit.
  EXPECT_LT(p.scale_error(destination({13.4, 52.5}, 0.0, 1.27e5)), 1e-4);
  EXPECT_LT(p.scale_error(destination({13.4, 52.5}, 0.0, kMaxProjectionReach)), 6.5e-3);
}

TEST(GeodeticProjection, MapsEastToXAndNorthToY) {
  const GeodeticProjection p({2.35, 48.85});
  const Vec2 east = p.to_metres(destination({2.35, 48.85}, 90.0, 1000.0));
  const Vec2 north = p.to_metres(destination({2.35, 48.85}, 0.0, 1000.0));
  EXPECT_NEAR(east.x(), 1000.0, 1e-3);
  EXPECT_NEAR(east.y(), 0.0, 0.1);  // the parallel bends away from the east-going geodesic
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  EXPECT_NEAR(north.y(), 1000.0, 1e-3);
}

TEST(GeodeticProjection, CentresOnThePointsAcrossTheAntimeridian) {
  const GeodeticProjection p = GeodeticProjection::centred_on({{179.5, -17.0}, {-179.5, -17.0}});
  EXPECT_NEAR(std::abs(p.centre().x()), 180.0, 1e-9);
  EXPECT_NEAR(p.centre().y(), -17.0, 0.01);
  const GeodeticProjection q = GeodeticProjection::centred_on({{10.0, 50.0}, {12.0, 50.0}, {11.0, 52.0}});
  EXPECT_NEAR(q.centre().x(), 11.0, 1e-9);
  EXPECT_GT(q.centre().y(), 50.0);
  EXPECT_LT(q.centre().y(), 52.0);
}

TEST(GeodeticProjection, PlanarDistanceIsTheGeodesicOneNearTheCentre) {
  // 200 km chords through the centre, at several latitudes and azimuths: the scale error is at
  // most about 6e-5 at their ends, so their planar length is within 1e-4 of the geodesic.
  for (const Vec2& c : kCentres) {
    const GeodeticProjection p(c);
    for (const double azimuth : {0.0, 45.0, 90.0, 135.0}) {
      const Vec2 a = destination(c, azimuth, 1e5);
      const Vec2 b = destination(c, azimuth + 180.0, 1e5);
      const double geodesic = geodesic_distance(a, b);
      EXPECT_NEAR(geodesic, 2e5, 1e-3);
      EXPECT_NEAR((p.to_metres(a) - p.to_metres(b)).norm() / geodesic, 1.0, 1e-4) << c.transpose() << " " << azimuth;
    }
  }
}

TEST(Geodesic, KnownDistances) {
  // The WGS84 meridian quadrant, equator to pole: 10001965.729 m.
  EXPECT_NEAR(geodesic_distance({30.0, 0.0}, {30.0, 90.0}), 10001965.729, 1e-3);
  // A quarter of the equator, a * pi / 2.
  EXPECT_NEAR(geodesic_distance({0.0, 0.0}, {90.0, 0.0}), 6378137.0 * M_PI / 2.0, 1e-6);
  EXPECT_NEAR(geodesic_length({{0.0, 0.0}, {45.0, 0.0}, {90.0, 0.0}}), 6378137.0 * M_PI / 2.0, 1e-6);
}

TEST(LonLatError, NamesWhatIsWrong) {
  EXPECT_EQ(lonlat_error({180.0, 89.9}), "");
  EXPECT_EQ(lonlat_error({-180.0, -89.9}), "");
  EXPECT_EQ(lonlat_error({180.5, 0.0}), "longitude 180.5 is out of range [-180, 180]");
  EXPECT_EQ(lonlat_error({0.0, 90.0}), "latitude 90 is out of range (-90, 90)");
  EXPECT_EQ(lonlat_error({0.0, -95.0}), "latitude -95 is out of range (-90, 90)");
  EXPECT_EQ(lonlat_error({std::nan(""), 0.0}), "longitude nan is not finite");
  EXPECT_EQ(lonlat_error({0.0, INFINITY}), "latitude inf is not finite");
}

}  // namespace
}  // namespace cellfly::core
