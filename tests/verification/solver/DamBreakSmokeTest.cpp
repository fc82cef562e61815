// Short dam-break runs on the tutorial mesh: boundedness of α and conservation of water.
#include <algorithm>
#include <cstdio>
#include <tuple>

#include <omp.h>
#include <gtest/gtest.h>

#include "solver/algorithms/TwoPhasePimple.h"
#include "solver/simulation/Simulation.h"
#include "tests/support/DamBreakMesh.h"

using namespace keelson;

namespace {

struct DamBreak {
    PolyMesh mesh;
    std::unique_ptr<TwoPhasePimple> model;

    explicit DamBreak(int refinement = 1) : mesh(generateBlockMesh(test::damBreakBlocks(refinement)))
    {
        VolScalarField alpha("alpha", mesh, 0.0);
        VolVectorField U("U", mesh, Vec3::Zero());
        VolScalarField p("p_rgh", mesh, 0.0);
        for (Label c = 0; c < mesh.nCells(); ++c) {
            const Vec3& x = mesh.cellCentres()[c];
            if (x.x() < 0.1461 && x.y() < 0.292) alpha[c] = 1.0;
        }
        for (std::size_t i = 0; i < mesh.patches().size(); ++i) {
            const Patch& patch = mesh.patches()[i];
            const Label pi = static_cast<Label>(i);
            if (patch.type == PatchType::Empty) {
                alpha.setCondition(pi, std::make_unique<EmptyCondition<Scalar>>());
                U.setCondition(pi, std::make_unique<EmptyCondition<Vec3>>());
                p.setCondition(pi, std::make_unique<EmptyCondition<Scalar>>());
            } else if (patch.type == PatchType::Wall) {
                alpha.setCondition(pi, std::make_unique<ZeroGradientCondition<Scalar>>());
                U.setCondition(pi, std::make_unique<FixedValueCondition<Vec3>>(Vec3::Zero()));
                p.setCondition(pi, std::make_unique<FixedGradientCondition>("fixedFluxPressure"));
            } else {
                alpha.setCondition(pi, std::make_unique<InletOutletCondition<Scalar>>(0.0));
                U.setCondition(pi, std::make_unique<PressureInletOutletVelocityCondition>());
                p.setCondition(pi, std::make_unique<TotalPressureCondition>(0.0));
            }
        }
        PimpleSettings settings;
        // The α bound of 1e-6 needs a continuity error below it: with the tutorial's final
        // pressure tolerance of 1e-7 the overshoot measured 1.4e-6 after 0.1 s, with 1e-8
        // it measured 1.3e-7 (the overshoot scales with the tolerance).
        settings.pressureFinal.tolerance = 1e-8;
        model = std::make_unique<TwoPhasePimple>(
            mesh, TwoPhaseMixture({1000, 1e-6}, {1, 1.48e-5}, 0.07), Vec3(0, -9.81, 0), settings,
            std::move(alpha), std::move(U), std::move(p));
    }
};

}  // namespace

TEST(DamBreakSmoke, AlphaBoundedAndWaterConserved)
{
    DamBreak dam;
    const Scalar v0 = dam.model->waterVolume();
    TimeControls controls;
    controls.endTime = 0.1;
    controls.deltaT = 1e-3;
    Simulation sim(*dam.model, controls);
    Scalar aMin = 0, aMax = 1;
    sim.addCallback("check", Schedule::everyStep(), [&](const Simulation& s, const StepReport& r) {
        aMin = std::min(aMin, r.diagnostics.alphaMin);
        aMax = std::max(aMax, r.diagnostics.alphaMax);
        if (r.step % 20 == 0) {
            std::printf("step %ld t=%.4f dt=%.2e Co=%.3f p iters=%d res=%.2e\n", r.step, r.time,
                        r.deltaT, r.courant, r.diagnostics.solves.back().iterations,
                        r.diagnostics.solves.front().initialResidual);
        }
        (void)s;
    });
    ASSERT_TRUE(sim.run());
    // Issue 3: α in [0, 1] within 1e-6 and water volume conserved to 1e-6 relative. No
    // water leaves through the atmosphere this early.
    EXPECT_GE(aMin, -1e-6);
    EXPECT_LE(aMax, 1 + 1e-6);
    std::printf("alpha range [%.3e, 1 + %.3e]\n", aMin, aMax - 1);
    EXPECT_NEAR(dam.model->waterVolume(), v0, 1e-6 * v0);
    std::printf("steps %ld, water %.9g -> %.9g m^3\n", sim.stepCount(), v0, dam.model->waterVolume());
}

TEST(DamBreakSmoke, TheSameToTheBitOnOneAndTwoThreads)
{
    // 9,072 cells: every loop longer than kMinParallelLoop takes its parallel path. The
    // Gauss–Seidel orderings, the cell gathers and the block sums (ParallelLoops.h) make
    // the result independent of the threads and of how the loops are shared among them.
    auto run = [](int threads) {
        const int before = omp_get_max_threads();
        omp_set_num_threads(threads);
        DamBreak dam(2);
        TimeControls controls;
        controls.endTime = 0.01;
        controls.deltaT = 1e-3;
        Simulation sim(*dam.model, controls);
        EXPECT_TRUE(sim.run());
        omp_set_num_threads(before);
        return std::make_tuple(dam.model->alpha().internal(), dam.model->U().internal(),
                               dam.model->pRgh().internal(), sim.stepCount());
    };
    const auto one = run(1);
    const auto two = run(std::min(2, omp_get_num_procs()));
    EXPECT_GT(std::get<3>(one), 5);
    EXPECT_TRUE(one == two);
}
