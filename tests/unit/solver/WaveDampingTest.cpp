// The wave-damping zones' rate profile and their checks (solver/sources/WaveDamping.h).
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

#include "solver/sources/WaveDamping.h"

using namespace keelson;

namespace {

DampingZone radialZone()
{
    DampingZone zone;
    zone.distance = DampingDistance::Radial;
    zone.origin = Vec3(1, 2, 0);
    zone.direction = Vec3(0, 0, 3);  // normalised on use
    zone.start = 2;
    zone.end = 4;
    zone.rate = 5;
    return zone;
}

}  // namespace

TEST(WaveDamping, RadialRateRisesAsHalfACosineFromStartToEnd)
{
    const DampingZone zone = radialZone();
    // Height along the axis does not matter; only the distance from it.
    EXPECT_EQ(dampingRate(zone, Vec3(1, 2, -7)), 0.0);
    EXPECT_EQ(dampingRate(zone, Vec3(2.9, 2, 1)), 0.0);                  // d = 1.9
    EXPECT_NEAR(dampingRate(zone, Vec3(1, 5, 9)), 2.5, 1e-14);           // d = 3, s = 1/2
    const double s = 0.25;                                               // d = 2.5
    EXPECT_NEAR(dampingRate(zone, Vec3(1 + 1.5, 2 + 2, 0)),
                5 * 0.5 * (1 - std::cos(std::numbers::pi * s)), 1e-14);  // (1.5, 2) has d = 2.5
    EXPECT_EQ(dampingRate(zone, Vec3(1, 6, 0)), 5.0);                    // d = 4
    EXPECT_EQ(dampingRate(zone, Vec3(11, 2, 0)), 5.0);                   // beyond the end
}

TEST(WaveDamping, PlanarRateUsesTheSignedDistanceAlongTheNormal)
{
    DampingZone zone;
    zone.distance = DampingDistance::Planar;
    zone.origin = Vec3(10, 0, 0);
    zone.direction = Vec3(-2, 0, 0);  // the zone lies at x < 10
    zone.start = 1;
    zone.end = 3;
    zone.rate = 2;
    EXPECT_EQ(dampingRate(zone, Vec3(12, 5, 5)), 0.0);  // d = −2
    EXPECT_EQ(dampingRate(zone, Vec3(9, 5, 5)), 0.0);   // d = 1, the start
    EXPECT_NEAR(dampingRate(zone, Vec3(8, -4, 1)), 1.0, 1e-14);
    EXPECT_EQ(dampingRate(zone, Vec3(0, 0, 0)), 2.0);
}

TEST(WaveDamping, UnusableZonesAreRefusedNamingTheField)
{
    auto message = [](const DampingZone& zone) {
        try {
            checkDampingZone(zone, "'beach'");
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(message(radialZone()), "accepted");
    DampingZone zone = radialZone();
    zone.end = zone.start;
    EXPECT_NE(message(zone).find("damping zone 'beach': end must lie beyond start"), std::string::npos);
    zone = radialZone();
    zone.direction = Vec3::Zero();
    EXPECT_NE(message(zone).find("direction"), std::string::npos);
    zone = radialZone();
    zone.rate = -1;
    EXPECT_NE(message(zone).find("rate"), std::string::npos);
    zone = radialZone();
    zone.start = -1;
    zone.end = 1;
    EXPECT_NE(message(zone).find("start"), std::string::npos);
    zone.distance = DampingDistance::Planar;  // a plane's distance may be negative
    EXPECT_EQ(message(zone), "accepted");
}
