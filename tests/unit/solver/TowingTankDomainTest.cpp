// The towing-tank domain from the hull (issue 8, item 4): sizes in ship lengths, the
// study's boundary-condition preset, refinement regions and the speed in three forms.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/geometry/TowingTankDomain.h"

using namespace keelson;

namespace {

// A KCS-like model: L_pp 7.2786 m (x from 0 to L), beam 1.0190 m, waterline at z = 0.
HullExtent kcs() { return {0.0, 7.2786, 1.0190, 0.0}; }
constexpr Scalar g = 9.81, nu = 1.27e-6;

const DomainPatch& patch(const TowingTankDomain& d, const std::string& name)
{
    for (const DomainPatch& p : d.patches) {
        if (p.name == name) return p;
    }
    throw std::runtime_error("no patch " + name);
}

}  // namespace

TEST(ShipSpeed, TheThreeFormsAgree)
{
    // KCS at Fr 0.26: U = 0.26 √(9.81 × 7.2786) = 2.19696 m/s, Re = U L / ν = 1.2591e7.
    const ShipSpeed fr = shipSpeedFromFroude(0.26, 7.2786, g, nu);
    EXPECT_NEAR(fr.velocity, 0.26 * std::sqrt(g * 7.2786), 1e-12);
    EXPECT_NEAR(fr.reynolds, fr.velocity * 7.2786 / nu, 1e-3);
    const ShipSpeed u = shipSpeedFromVelocity(fr.velocity, 7.2786, g, nu);
    const ShipSpeed re = shipSpeedFromReynolds(fr.reynolds, 7.2786, g, nu);
    EXPECT_NEAR(u.froude, 0.26, 1e-14);
    EXPECT_NEAR(re.froude, 0.26, 1e-14);
    EXPECT_NEAR(re.velocity, fr.velocity, 1e-12);
    EXPECT_THROW(shipSpeedFromFroude(-0.1, 7.2786, g, nu), std::invalid_argument);
    try {
        shipSpeedFromVelocity(1.0, 0.0, g, nu);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("ship length L [m]"), std::string::npos);
    }
}

TEST(TowingTankDomain, DefaultHalfDomainIsSizedInShipLengths)
{
    const ShipSpeed speed = shipSpeedFromFroude(0.26, 7.2786, g, nu);
    const TowingTankDomain d = towingTankDomain(kcs(), speed);
    const Scalar L = 7.2786;
    EXPECT_NEAR(d.length, L, 1e-15);
    EXPECT_NEAR(d.max.x(), L + 1.5 * L, 1e-12);   // 1.5 L ahead of the FP
    EXPECT_NEAR(d.min.x(), -3.0 * L, 1e-12);      // 3 L behind the AP
    EXPECT_EQ(d.min.y(), 0.0);                    // half: the centre plane
    EXPECT_NEAR(d.max.y(), 1.5 * L, 1e-12);
    EXPECT_NEAR(d.min.z(), -1.5 * L, 1e-12);
    EXPECT_NEAR(d.max.z(), 0.5 * L, 1e-12);
    EXPECT_NEAR(d.inflowVelocity.x(), -speed.velocity, 1e-15);
    EXPECT_EQ(d.inflowVelocity.y(), 0.0);
    // λ = 2π Fr² L = 3.0916 m for KCS at Fr 0.26.
    EXPECT_NEAR(d.wavelength, 2 * std::numbers::pi * 0.26 * 0.26 * L, 1e-12);

    // The study's Table 2.
    const DomainPatch& inlet = patch(d, "inlet");
    EXPECT_EQ(inlet.U, "fixedValue");
    EXPECT_EQ(inlet.pRgh, "fixedFluxPressure");
    EXPECT_EQ(inlet.alpha, "fixedValue");
    EXPECT_EQ(patch(d, "outlet").U, "inletOutlet");
    EXPECT_EQ(patch(d, "outlet").pRgh, "zeroGradient");
    EXPECT_EQ(patch(d, "top").U, "pressureInletOutletVelocity");
    EXPECT_EQ(patch(d, "top").pRgh, "totalPressure");
    for (const char* name : {"bottom", "side", "midPlane"}) EXPECT_EQ(patch(d, name).U, "symmetry");
    EXPECT_EQ(d.patches.size(), 6u);

    // Refinements inside the box, the band ±0.1 λ about the waterline, λ/20 cells.
    ASSERT_EQ(d.refinements.size(), 2u);
    for (const RefinementRegion& r : d.refinements) {
        EXPECT_TRUE((r.min.array() >= d.min.array() - 1e-12).all()) << r.name;
        EXPECT_TRUE((r.max.array() <= d.max.array() + 1e-12).all()) << r.name;
        EXPECT_NEAR(r.max.z() - r.min.z(), 0.2 * d.wavelength, 1e-12) << r.name;
        EXPECT_NEAR(r.cellSize, d.wavelength / 20, 1e-12) << r.name;
    }
    // The wake: from the bow to the outlet, spreading at tan(19.47°) = 1/√8 from the bow.
    const RefinementRegion& wake = d.refinements[1];
    EXPECT_NEAR(wake.max.x(), L, 1e-12);
    EXPECT_NEAR(wake.min.x(), d.min.x(), 1e-12);
    EXPECT_NEAR(wake.max.y(), std::min(d.max.y(), 0.5 * 1.0190 + (L - d.min.x()) / std::sqrt(8.0)),
                1e-12);
}

TEST(TowingTankDomain, DriftTurnsTheInflowAndMakesTheWindwardSideAnInlet)
{
    const ShipSpeed speed = shipSpeedFromVelocity(2.0, 7.2786, g, nu);
    TowingTankSettings s;
    s.halfDomain = false;
    s.driftAngle = 10 * std::numbers::pi / 180;
    const TowingTankDomain d = towingTankDomain(kcs(), speed, s);
    EXPECT_NEAR(d.min.y(), -1.5 * 7.2786, 1e-12);
    EXPECT_NEAR(d.inflowVelocity.norm(), 2.0, 1e-14);
    EXPECT_NEAR(std::atan2(-d.inflowVelocity.y(), -d.inflowVelocity.x()), s.driftAngle, 1e-14);
    // β > 0: the water comes from port (+y).
    EXPECT_EQ(patch(d, "portSide").role, "inlet");
    EXPECT_EQ(patch(d, "portSide").side, 1);
    EXPECT_EQ(patch(d, "portSide").U, "fixedValue");
    EXPECT_EQ(patch(d, "starboardSide").U, "inletOutlet");
    s.driftAngle = -s.driftAngle;
    EXPECT_EQ(patch(towingTankDomain(kcs(), speed, s), "starboardSide").role, "inlet");
}

TEST(TowingTankDomain, InconsistentSettingsAreRefusedWithTheReason)
{
    const ShipSpeed speed = shipSpeedFromVelocity(2.0, 7.2786, g, nu);
    TowingTankSettings s;
    s.driftAngle = 0.1;  // with the half domain
    try {
        towingTankDomain(kcs(), speed, s);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("needs the full domain"), std::string::npos);
    }
    HullExtent backwards = kcs();
    std::swap(backwards.aftPerpendicular, backwards.forwardPerpendicular);
    EXPECT_THROW(towingTankDomain(backwards, speed), std::invalid_argument);
    TowingTankSettings narrow;
    narrow.side = 0.01;  // 0.07 m: inside the hull's half beam
    EXPECT_THROW(towingTankDomain(kcs(), speed, narrow), std::invalid_argument);
    TowingTankSettings zero;
    zero.upstream = 0;
    EXPECT_THROW(towingTankDomain(kcs(), speed, zero), std::invalid_argument);
}
