// Coarse actuator disk in a slip-wall channel (issue 7): the CI version of the momentum-theory
// validation (tests/validation/solver/ActuatorDiskMomentumTheoryTest.cpp, same case and
// definitions, tests/support/ActuatorDiskChannel.h). 2 cells across R_P - R_H (h = R_P/2.5),
// a 6 R_P square channel (blockage 8.7 %, in the theory), C_T = 1, Q = 0.2 T R_P; about 1 s.
#include <cmath>
#include <cstdio>
#include <utility>

#include <gtest/gtest.h>

#include "tests/support/ActuatorDiskChannel.h"

using namespace keelson;
using namespace keelson::test;

TEST(ActuatorDiskChannel, CoarseDiskConservesMomentumAndMeetsMomentumTheory)
{
    ActuatorDiskChannelSpec spec;
    spec.cellsAcrossBlade = 2;  // h = R_P / 2.5
    spec.thicknessCells = 1;
    spec.growth = 1.4;
    spec.halfWidth = 3;
    spec.upstream = 3;
    spec.coreDownstream = 1;
    spec.downstream = 6;
    spec.thrustCoefficient = 1.0;
    spec.courantNumber = 2.0;
    spec.steadyTolerance = 1e-4;
    spec.maxSteps = 100;
    ActuatorDiskChannel c(spec);
    const SteadyRun run = c.runToSteadyState(false);
    const Scalar R = spec.tipRadius;
    const DiskFlowFigures f = measureDiskFlow(c, {2 * R, 4 * R});
    printDiskFlowFigures(c, run, f);
    std::printf(
        "  tolerances: boundary momentum 0.1 %% of T, deposited T 1e-5, u_d and angular "
        "momentum 5 %%, u_w 8 %%\n");
    ASSERT_TRUE(run.converged) << run.steps << " steps, last change " << run.finalChange;

    // Conservation, so it holds on any mesh: the channel's axial momentum outflow plus the
    // pressure force equals the force of the disk. Tighter than the 2 %: what remains
    // is the momentum still changing at the stop tolerance (printed, 2.5e-5 T here) and the
    // pressure tolerance; measured -1.7e-5 T.
    EXPECT_NEAR(f.boundaryMomentumOutflow / f.thrust, 1.0, 1e-3);
    // The discrete force is the prescribed thrust to the quadrature error (< 1e-5,
    // ActuatorDiskDistribution.h).
    EXPECT_NEAR(f.depositedAxialForce / f.thrust, 1.0, 1e-5);

    // The disk speed is the flux through the disk, set by the pressure field of the whole
    // channel: within the 5 % already here (measured -1.4 %; -0.7 % with 8 cells
    // across the blade in the validation case).
    EXPECT_NEAR(f.diskVelocity / f.theory.diskVelocity, 1.0, 0.05);
    // Angular momentum is conserved by the equations but not exactly by the scheme
    // (numerical diffusion of the swirl on 2 cells across the blade); 2 R_P behind the disk
    // it is within the 5 % (measured -2.2 %; -0.14 % with 8 cells across the blade).
    const WakeStation& nearWake = f.wake[0];
    EXPECT_NEAR(nearWake.angularMomentumFlux / (std::copysign(1.0, f.depositedTorque) * f.torque),
                1.0, 0.05);
    // The far-wake speed needs resolution: its deficit falls with the cell size (measured
    // -5.1 % here, -0.9 % with 6 and -0.5 % with 8 cells across the blade in an 8 R_P
    // channel), so this mesh gets a looser 8 %, which still catches a doubled error.
    const WakeStation& farWake = f.wake[1];
    EXPECT_NEAR(farWake.velocity / f.theory.wakeVelocity, 1.0, 0.08);
}

TEST(ActuatorDiskChannel, ConfinedMomentumTheoryTendsToTheUnboundedOne)
{
    // analytic-checks.md: u_w/U = 1.2247 at C_T = 0.5, 1.4142 at C_T = 1; the blockage
    // correction vanishes like A/A_c.
    for (const auto& [thrustCoefficient, wake] : {std::pair{0.5, 1.2247}, std::pair{1.0, 1.4142}}) {
        const ConfinedMomentumTheory free = unconfinedMomentumTheory(thrustCoefficient, 1.0);
        EXPECT_NEAR(free.wakeVelocity, wake, 5e-5);
        EXPECT_NEAR(free.diskVelocity, 0.5 * (1 + free.wakeVelocity), 1e-14);
        const ConfinedMomentumTheory nearlyFree =
            confinedMomentumTheory(thrustCoefficient, 1e-6, 1);
        EXPECT_NEAR(nearlyFree.wakeVelocity, free.wakeVelocity, 1e-5);
        EXPECT_NEAR(nearlyFree.diskVelocity, free.diskVelocity, 1e-5);
        // In a channel the slipstream is slower and the bypass decelerates (continuity),
        // and the correction grows with the blockage.
        const ConfinedMomentumTheory channel = confinedMomentumTheory(thrustCoefficient, 0.05, 1);
        const ConfinedMomentumTheory narrow = confinedMomentumTheory(thrustCoefficient, 0.1, 1);
        EXPECT_LT(channel.bypassVelocity, 1.0);
        EXPECT_LT(channel.wakeVelocity, free.wakeVelocity);
        EXPECT_LT(narrow.wakeVelocity, channel.wakeVelocity);
        EXPECT_LT(narrow.diskVelocity, channel.diskVelocity);
    }
}
