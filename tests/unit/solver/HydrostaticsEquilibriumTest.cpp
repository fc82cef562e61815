// Free-floating equilibrium (heave and pitch) of closed bodies.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/geometry/ClosedFormBodies.h"
#include "solver/geometry/FloatingEquilibrium.h"

using namespace keelson;

namespace {

HydrostaticHullOptions freshWater()
{
    HydrostaticHullOptions options;
    options.waterDensity = 1000.0;
    return options;
}

// Box x ∈ [−2, 3], y ∈ [−0.6, 0.6], z ∈ [0.1, 1.1].
const Vec3 kLo(-2.0, -0.6, 0.1);
const Vec3 kHi(3.0, 0.6, 1.1);

}  // namespace

TEST(FloatingEquilibrium, LevelBoxFloatsAtItsDraft)
{
    const HydrostaticHull hull(makeBox(kLo, kHi, 4, 2, 2), freshWater());
    const Scalar mass = 1000.0 * 5.0 * 1.2 * 0.4;
    const FloatingEquilibrium e = findFloatingEquilibrium(hull, mass, Vec3(0.5, 0.0, 0.5));
    // Converged residuals are below 1e-12 relative; the draft is then exact to ~1e-12 m.
    EXPECT_NEAR(e.position.draft, 0.4, 1e-11);
    EXPECT_NEAR(e.position.trim, 0.0, 1e-11);
    EXPECT_LE(std::abs(e.massResidual), 1e-12 * mass);
}

TEST(FloatingEquilibrium, TrimmedBoxSatisfiesTheClosedForm)
{
    // With G forward of the box's middle the box trims by the head. For a trimmed box,
    // the immersion h(x) = a + b x (b = tan θ) gives, per unit breadth,
    //   ∇/B = ∫h, ∇ x_B / B = ∫x h, ∇ (z_B − z_0)/B = ∫h²/2,
    // and equilibrium needs ρ∇ = m and (B − G) × n = 0 along y.
    const HydrostaticHull hull(makeBox(kLo, kHi, 4, 2, 2), freshWater());
    const Scalar mass = 2500.0;
    const Vec3 g(0.75, 0.0, 0.6);
    const FloatingEquilibrium e = findFloatingEquilibrium(hull, mass, g);
    EXPECT_GT(e.position.trim, 0.0);
    EXPECT_LE(e.iterations, 6);  // Newton with the exact Jacobian converges quadratically

    const Scalar slope = std::tan(e.position.trim);
    const Scalar a = e.position.draft - slope * 0.5;  // immersion at x = 0
    const auto integral = [](Scalar c0, Scalar c1, Scalar c2, Scalar x0, Scalar x1) {
        // ∫ (c0 + c1 x + c2 x²) dx
        return c0 * (x1 - x0) + c1 * (x1 * x1 - x0 * x0) / 2.0 +
               c2 * (x1 * x1 * x1 - x0 * x0 * x0) / 3.0;
    };
    const Scalar breadth = 1.2;
    const Scalar volume = breadth * integral(a, slope, 0.0, kLo.x(), kHi.x());
    const Scalar xB = breadth * integral(0.0, a, slope, kLo.x(), kHi.x()) / volume;
    const Scalar zB =
        kLo.z() +
        breadth * integral(a * a / 2.0, a * slope, slope * slope / 2.0, kLo.x(), kHi.x()) / volume;
    const Vec3 n = waterplaneNormal(e.position.trim, 0.0);
    const Vec3 lever = (Vec3(xB, 0.0, zB) - g).cross(n);
    EXPECT_NEAR(1000.0 * volume, mass, 1e-9 * mass);
    EXPECT_NEAR(lever.y(), 0.0, 1e-10);
    EXPECT_NEAR(e.properties.centreOfBuoyancy.x(), xB, 1e-10);
}

TEST(FloatingEquilibrium, SphereOfQuarterDensityFloatsAtTheAnalyticDraft)
{
    // Submerged fraction h²(3R − h)/(4R³) = ρ_s/ρ_w (../shared/validation/
    // analytic-checks.md: h/R = 0.6527 for 0.25). The polyhedron's volume error, below
    // Δθ² relative (HydrostaticsSphereCylinderTest), moves the draft by at most
    // Δθ² ∇ / A_wp.
    const Scalar radius = 0.5;
    const int n = 64;
    const HydrostaticHull hull(makeSphere(Vec3(0.0, 0.0, radius), radius, n, 2 * n), freshWater());
    const Scalar sphereVolume = 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
    const Scalar mass = 0.25 * 1000.0 * sphereVolume;
    const FloatingEquilibrium e = findFloatingEquilibrium(hull, mass, Vec3(0.0, 0.0, 0.4));

    Scalar low = 0.0;
    Scalar high = 2.0 * radius;
    for (int i = 0; i < 100; ++i) {
        const Scalar h = 0.5 * (low + high);
        (h * h * (3.0 * radius - h) / (4.0 * std::pow(radius, 3)) > 0.25 ? high : low) = h;
    }
    EXPECT_NEAR(low / radius, 0.6527, 5e-5);
    const Scalar dTheta = std::numbers::pi / n;
    const Scalar bound = dTheta * dTheta * (0.25 * sphereVolume) / e.properties.waterplaneArea;
    EXPECT_NEAR(e.position.draft, low, bound);
    EXPECT_NEAR(e.position.trim, 0.0, 1e-9);
}

TEST(FloatingEquilibrium, WigleyHullReturnsToTheDraftOfItsDisplacement)
{
    WigleyHullParameters p;
    p.length = 4.0;
    p.beam = 0.4;
    p.draft = 0.25;
    p.depth = 0.4;
    const HydrostaticHull hull(makeWigleyHull(p), freshWater());
    const HydrostaticProperties design = hull.evaluate({0.25, 0.0, 0.0});
    const FloatingEquilibrium e =
        findFloatingEquilibrium(hull, design.displacement, design.centreOfBuoyancy);
    EXPECT_NEAR(e.position.draft, 0.25, 1e-10);
    EXPECT_NEAR(e.position.trim, 0.0, 1e-10);
}

TEST(FloatingEquilibrium, ExplainsWhyThereIsNoEquilibrium)
{
    const HydrostaticHull hull(makeBox(kLo, kHi), freshWater());
    EXPECT_THROW(findFloatingEquilibrium(hull, 6001.0, Vec3(0.5, 0.0, 0.5)), std::domain_error);
    EXPECT_THROW(findFloatingEquilibrium(hull, -1.0, Vec3(0.5, 0.0, 0.5)), std::invalid_argument);
    FloatingEquilibriumOptions options;
    options.maxIterations = 1;
    try {
        findFloatingEquilibrium(hull, 2500.0, Vec3(1.5, 0.0, 0.6), options);
        FAIL() << "one Newton step cannot balance a far-forward G";
    } catch (const std::runtime_error& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("did not converge in 1 Newton iterations"), std::string::npos)
            << message;
        EXPECT_NE(message.find("'hull'"), std::string::npos) << message;
    }
}
