// Hough-Ordway actuator disk in uniform inflow through a long slip-wall channel, water,
// nu = 1e-6 m^2/s, no gravity, run to a steady state (issue 7, verification and validation,
// second bullet), against one-dimensional momentum theory
// (../shared/validation/analytic-checks.md) with the channel's blockage accounted for
// (tests/support/ActuatorDiskChannel.h gives the confined theory and the definitions of the
// means). Resolved: 8 cells across R_P - R_H (R_H = 0.2 R_P), Delta = 2 cells, channel
// 8 R_P square (blockage A/A_c = 4.9 %), inlet 4 R_P upstream, outlet 8 R_P downstream,
// growth 1.2 per cell outside the core. Q = 0.2 T R_P, i.e. K_Q/K_T = 0.1, a propeller's.
//
// Run (99,452 cells; 3 to 4 min per case on one core):
//   ninja -C BUILD validation_solver_ActuatorDiskMomentumTheoryTest &&
//   OMP_NUM_THREADS=1 BUILD/tests/validation_solver_ActuatorDiskMomentumTheoryTest
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/support/ActuatorDiskChannel.h"

using namespace keelson;
using namespace keelson::test;

namespace {

void checkAgainstMomentumTheory(Scalar thrustCoefficient)
{
    ActuatorDiskChannelSpec spec;
    spec.thrustCoefficient = thrustCoefficient;
    spec.cellsAcrossBlade = 8;
    spec.thicknessCells = 2;
    // Co 4 diverges; Co 1 and 2 gave the same steady state to 1e-4 on a coarse mesh.
    spec.courantNumber = 2.0;
    spec.maxSteps = 800;
    spec.steadyTolerance = 1e-5;
    ActuatorDiskChannel c(spec);
    const SteadyRun run = c.runToSteadyState(true);
    const Scalar R = spec.tipRadius;
    // Far wake at 4 R_P: the slipstream pressure is back to the bypass pressure to 0.2 % of
    // 1/2 rho U^2 there (printed), and the mass-weighted speed changes by < 0.1 % from 4 to
    // 6 R_P. Nearer stations are printed to show the contraction.
    const DiskFlowFigures f = measureDiskFlow(c, {1 * R, 2 * R, 4 * R, 6 * R});
    printDiskFlowFigures(c, run, f);
    std::printf(
        "  tolerances (issue 7): momentum balances 2 %% of T, u_d and u_w 5 %%, angular "
        "momentum 5 %% of Q\n");
    ASSERT_TRUE(run.converged) << run.steps << " steps, last change " << run.finalChange;

    // 1. Axial momentum over the whole channel (inlet to outlet; slip walls) reproduces T
    //    within 2 % (the tolerance), and so does the box from the first internal face
    //    plane to the far-wake plane.
    EXPECT_NEAR(f.boundaryMomentumOutflow / f.thrust, 1.0, 0.02);
    const CrossSection inlet(c.model(), -spec.upstream * R);
    const WakeStation& farWake = f.wake[2];
    EXPECT_NEAR((farWake.axialMomentum - inlet.momentumFlux(spec.density)) / f.thrust, 1.0, 0.02);

    // 2. Disk and far-wake speeds against momentum theory within 5 % (the tolerance),
    //    the theory corrected for the blockage (the unconfined values are 0.4 to 0.9 % higher).
    EXPECT_NEAR(f.diskVelocity / f.theory.diskVelocity, 1.0, 0.05);
    EXPECT_NEAR(farWake.velocity / f.theory.wakeVelocity, 1.0, 0.05);

    // 3. Angular momentum flux behind the disk equals Q within 5 % (the tolerance), in
    //    the sense of the deposited torque (right-handed about -x: the swirl is about -x).
    for (const WakeStation& w : f.wake) {
        EXPECT_NEAR(w.angularMomentumFlux / (std::copysign(1.0, f.depositedTorque) * f.torque), 1.0,
                    0.05)
            << "at x = " << w.x;
    }
}

}  // namespace

TEST(ActuatorDiskMomentumTheory, ThrustCoefficientHalf)
{
    checkAgainstMomentumTheory(0.5);
}

TEST(ActuatorDiskMomentumTheory, ThrustCoefficientOne)
{
    checkAgainstMomentumTheory(1.0);
}
