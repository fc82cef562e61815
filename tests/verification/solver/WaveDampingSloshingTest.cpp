// The wave-damping sink in the two-phase solver (solver/sources/WaveDamping.h): a sloshing
// tank damped everywhere at the rate λ decays as linear theory says.
//
// With −λU in the momentum equation the flow of a small standing wave stays a potential
// flow, and Bernoulli's equation on the free surface becomes ∂φ/∂t + λφ + gη = 0. With the
// kinematic condition ∂η/∂t = ∂φ/∂z the wave η ∝ e^{−iωt} needs ω² + iλω = ω₀², so
//   η(t) = A e^{−λt/2} (cos ω_d t + λ/(2ω_d) sin ω_d t),   ω_d² = ω₀² − λ²/4,
// ω₀² = g k tanh(k h): the amplitude falls by e^{−λt/2} against the undamped wave.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "solver/algorithms/TwoPhasePimple.h"
#include "tests/support/TwoPhaseConditions.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;

namespace {

const double g = 9.81;
const double depth = 0.5;       // h [m], in the 1 m square tank
const double amplitude = 0.02;  // A [m]: kA = 0.06, a small wave
const double k = std::numbers::pi;  // the first mode of a 1 m tank: η = A cos(πx)

// Water above the still level in the tank's left quarter, per metre of span [m²]:
// ∫₀^¼ η dx = A sin(π/4)/π for the initial wave.
double leftQuarterExcess(const TwoPhasePimple& model)
{
    const PolyMesh& mesh = model.mesh();
    double area = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        if (mesh.cellCentres()[c].x() < 0.25) area += model.alpha()[c] * mesh.cellVolumes()[c];
    }
    return area / 0.1 - 0.25 * depth;  // the mesh is 0.1 m thick
}

struct Extremum {
    double time = 0, value = 0;
};

// The wave's first trough and the following crest of the left-quarter excess, over 1.4 s.
std::pair<Extremum, Extremum> firstTroughAndCrest(double rate)
{
    const PolyMesh mesh = test::unitSquareMesh(24);
    VolScalarField alpha("alpha", mesh, 0.0);
    VolVectorField U("U", mesh, Vec3::Zero());
    VolScalarField p("p_rgh", mesh, 0.0);
    // α by the cell's wet fraction of the wave's surface, sampled across the cell.
    const double dy = 1.0 / 24;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.cellCentres()[c];
        const double surface = depth + amplitude * std::cos(k * x.x());
        alpha[c] = std::clamp((surface - (x.y() - 0.5 * dy)) / dy, 0.0, 1.0);
    }
    test::setWallAtRest(alpha, U, p, mesh.findPatch("sides"));
    test::setEmpty(alpha, U, p, mesh.findPatch("frontAndBack"));
    PimpleSettings settings;
    settings.nOuterCorrectors = 2;
    settings.momentumPredictor = true;
    settings.pressureReferenceValue = 0;
    TwoPhasePimple model(mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.0),
                         Vec3(0, -g, 0), settings, std::move(alpha), std::move(U), std::move(p));
    if (rate > 0) {
        // One planar zone whose start lies outside the tank: the full rate everywhere.
        DampingZone zone;
        zone.distance = DampingDistance::Planar;
        zone.origin = Vec3(-1, 0, 0);
        zone.direction = Vec3::UnitX();
        zone.start = 0;
        zone.end = 0.5;
        zone.rate = rate;
        model.setDampingZones({zone});
    }
    model.solveHydrostaticPressure();
    Extremum trough{0, leftQuarterExcess(model)}, crest{0, -1};
    const double dt = 5e-3;
    for (int step = 1; step * dt < 1.4 + 1e-12; ++step) {
        model.advance(dt);
        const double t = step * dt, v = leftQuarterExcess(model);
        if (t < 0.9) {
            if (v < trough.value) trough = {t, v};
        } else if (v > crest.value) {
            crest = {t, v};
        }
    }
    return {trough, crest};
}

}  // namespace

TEST(WaveDampingSloshing, DampedTankDecaysAtHalfTheRateAgainstTheUndampedOne)
{
    const double rate = 1.0;  // λ [1/s], against ω₀ = 5.3 rad/s
    const auto [freeTrough, freeCrest] = firstTroughAndCrest(0.0);
    const auto [dampedTrough, dampedCrest] = firstTroughAndCrest(rate);
    const double omega0 = std::sqrt(g * k * std::tanh(k * depth));
    const double omegaD = std::sqrt(omega0 * omega0 - 0.25 * rate * rate);
    // Linear theory's envelope ratio at the crest and the trough (the sine term is zero at
    // the extrema of the undamped wave to first order in λ/ω).
    const double expectedCrest = std::exp(-0.5 * rate * dampedCrest.time);
    const double expectedTrough = std::exp(-0.5 * rate * dampedTrough.time);
    const double crestRatio = dampedCrest.value / freeCrest.value;
    const double troughRatio = dampedTrough.value / freeTrough.value;
    std::printf("undamped: trough %.5f m² at %.3f s, crest %.5f m² at %.3f s (period %.3f s, "
                "linear theory %.3f s)\n",
                freeTrough.value, freeTrough.time, freeCrest.value, freeCrest.time,
                freeCrest.time, 2 * std::numbers::pi / omega0);
    std::printf("damped at %.1f 1/s: trough ratio %.4f (theory %.4f), crest ratio %.4f "
                "(theory %.4f)\n",
                rate, troughRatio, expectedTrough, crestRatio, expectedCrest);
    // The undamped wave is the reference for the scheme's own damping; what remains is
    // the sink's, against which 2 % allows for the wave's nonlinearity (kA = 0.06) and the
    // time step's phase error (ω Δt = 0.027).
    EXPECT_NEAR(troughRatio, expectedTrough, 0.02);
    EXPECT_NEAR(crestRatio, expectedCrest, 0.02);
    // And the damping zone must not shift the period beyond linear theory's ω₀/ω_d − 1.
    EXPECT_NEAR(dampedCrest.time / freeCrest.time, omega0 / omegaD, 0.02);
}
