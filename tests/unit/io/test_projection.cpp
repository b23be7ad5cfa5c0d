// UTM projection with an origin (Lanelet2 UtmProjector semantics), checked against values
// derived independently: the meridian arc integrated numerically on the WGS84 ellipsoid.
#include <gtest/gtest.h>

#include <cmath>

#include "io_test_util.hpp"
#include "lanegeo/io/projection.hpp"

namespace lanegeo::io {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kA = 6378137.0;              // WGS84 semi-major axis, m
constexpr double kF = 1.0 / 298.257223563;    // WGS84 flattening
constexpr double kK0 = 0.9996;                // UTM central scale factor

/// Meridian arc length from the equator to latitude `lat_deg` (m), by Simpson's rule on
/// M(phi) = a (1 - e^2) * integral_0^phi (1 - e^2 sin^2 t)^(-3/2) dt.
double meridianArc(double lat_deg) {
  const double e2 = kF * (2.0 - kF);
  const double phi = lat_deg * kPi / 180.0;
  const int n = 2000;  // even
  const double h = phi / n;
  const auto g = [e2](double t) { return std::pow(1.0 - e2 * std::sin(t) * std::sin(t), -1.5); };
  double sum = g(0.0) + g(phi);
  for (int i = 1; i < n; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * g(i * h);
  return kA * (1.0 - e2) * sum * h / 3.0;
}

TEST(UtmProjector, OriginMapsToZero) {
  const UtmProjector projector({49.0, 8.4});
  EXPECT_EQ(projector.zone(), 32);
  EXPECT_TRUE(projector.northp());
  const Eigen::Vector2d xy = projector.forward({49.0, 8.4});
  EXPECT_EQ(xy.x(), 0.0);
  EXPECT_EQ(xy.y(), 0.0);
}

TEST(UtmProjector, AlongTheCentralMeridianYIsTheScaledMeridianArc) {
  // Zone 32 has its central meridian at 9 E: there x stays 0 and y = k0 (M(50) - M(49)).
  const UtmProjector projector({49.0, 9.0});
  const Eigen::Vector2d xy = projector.forward({50.0, 9.0});
  EXPECT_NEAR(xy.x(), 0.0, 1e-9);
  const double expected = kK0 * (meridianArc(50.0) - meridianArc(49.0));
  // Sanity of the derivation: the textbook length of one degree of latitude at 49.5 deg,
  // 111132.954 - 559.822 cos(2 phi) + 1.175 cos(4 phi) = 111219.41 m, times k0.
  EXPECT_NEAR(expected, kK0 * 111219.41, 0.5);
  EXPECT_NEAR(xy.y(), expected, 1e-3);
}

TEST(UtmProjector, PointsAcrossTheEquatorStayInTheOriginsHemisphere) {
  // Origin 0.5 N, point 0.5 S on the central meridian: one continuous plane, so the distance
  // is k0 * 2 M(0.5 deg), not the 10 000 km false-northing jump of the southern zone.
  const UtmProjector projector({0.5, 9.0});
  const Eigen::Vector2d xy = projector.forward({-0.5, 9.0});
  EXPECT_NEAR(xy.x(), 0.0, 1e-6);
  EXPECT_NEAR(xy.y(), -2.0 * kK0 * meridianArc(0.5), 1e-3);
}

TEST(UtmProjector, PointsBeyondTheZoneBorderStayInTheOriginsZone) {
  // 12 E is the border of zones 32 and 33; two points 0.0002 deg apart across it must be
  // ~14.6 m apart (R cos(lat) dlon, scale ~1.0002 there), not ~400 km.
  const UtmProjector projector({49.0, 8.4});
  const Eigen::Vector2d west = projector.forward({49.0, 11.9999});
  const Eigen::Vector2d east = projector.forward({49.0, 12.0001});
  const double nominal = 6378137.0 * std::cos(49.0 * kPi / 180.0) * 0.0002 * kPi / 180.0;
  EXPECT_NEAR((east - west).norm(), nominal, 0.01 * nominal);
}

TEST(UtmProjector, ReverseUndoesForward) {
  const UtmProjector projector({48.35, 11.72});
  for (const GeoPoint p : {GeoPoint{48.297408, 11.713140}, GeoPoint{48.4, 11.9}, GeoPoint{48.35, 11.72}}) {
    const GeoPoint back = projector.reverse(projector.forward(p));
    EXPECT_NEAR(back.lat_deg, p.lat_deg, 1e-11);
    EXPECT_NEAR(back.lon_deg, p.lon_deg, 1e-11);
  }
}

TEST(UtmProjector, InvalidOriginIsAnError) {
  EXPECT_CONTAINS(test::ioErrorMessage([] { UtmProjector({85.0, 8.4}); }),
                  "lat/lon out of the UTM range");
  EXPECT_CONTAINS(test::ioErrorMessage([] { UtmProjector({std::nan(""), 8.4}); }),
                  "lat/lon out of the UTM range");
}

TEST(ProjectionType, ParsesUtmAndLocalAndNamesUnknownOnes) {
  EXPECT_EQ(parseProjectionType("utm", "f", "k"), Projection::Type::Utm);
  EXPECT_EQ(parseProjectionType("local", "f", "k"), Projection::Type::Local);
  EXPECT_STREQ(projectionTypeName(Projection::Type::Utm), "utm");
  EXPECT_STREQ(projectionTypeName(Projection::Type::Local), "local");
  EXPECT_EQ(test::ioErrorMessage([] { parseProjectionType("mercator", "dataset.yaml", "projection.type"); }),
            "dataset.yaml: projection.type: unknown projection 'mercator' (expected utm or local)");
}

}  // namespace
}  // namespace lanegeo::io
