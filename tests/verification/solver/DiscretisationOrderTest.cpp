// Orders of convergence of the Laplacian and the convection schemes with manufactured
// solutions on uniform and on skewed meshes (issue 3, verification).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "solver/finiteVolume/ImplicitOperators.h"
#include "solver/linearSolvers/LinearSolver.h"
#include "tests/support/UnitCubeMesh.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;

namespace {

const double pi = std::acos(-1.0);

// φ = sin(πx) sin(πy) + x y: not zero on the boundary, so boundary values matter.
double exact(const Vec3& x) { return std::sin(pi * x.x()) * std::sin(pi * x.y()) + x.x() * x.y(); }
Vec3 exactGradient(const Vec3& x)
{
    return Vec3(pi * std::cos(pi * x.x()) * std::sin(pi * x.y()) + x.y(),
                pi * std::sin(pi * x.x()) * std::cos(pi * x.y()) + x.x(), 0);
}
double exactLaplacian(const Vec3& x) { return -2 * pi * pi * std::sin(pi * x.x()) * std::sin(pi * x.y()); }

struct Problem {
    double gamma = 1.0;   // diffusivity
    Vec3 velocity = Vec3::Zero();
    ConvectionScheme scheme = ConvectionScheme::Upwind;
};

// Solves ∇·(uφ) − Γ∇²φ = f with Dirichlet values of the exact solution; returns the
// volume-weighted L2 error.
double solveError(const PolyMesh& mesh, const Problem& problem)
{
    VolScalarField phi("phi", mesh, 0.0);
    for (std::size_t i = 0; i < mesh.patches().size(); ++i) {
        const Patch& patch = mesh.patches()[i];
        if (patch.type == PatchType::Empty) {
            phi.setCondition(static_cast<Label>(i), std::make_unique<EmptyCondition<Scalar>>());
        } else {
            phi.setCondition(static_cast<Label>(i), std::make_unique<FixedValueCondition<Scalar>>(0.0));
        }
    }
    // Face-by-face Dirichlet values: one fixedValue condition per patch holds one value,
    // so put the exact boundary values in through a per-face condition.
    class ExactBoundary final : public BoundaryCondition<Scalar> {
    public:
        std::string type() const override { return "exact"; }
        void update(const PolyMesh& m, const Patch& p, const ScalarList&, const BoundaryContext&,
                    BoundaryCoefficients<Scalar>& c) override
        {
            c.internal.assign(p.size, 0.0);
            c.boundary.resize(p.size);
            for (Label i = 0; i < p.size; ++i) c.boundary[i] = exact(m.faceCentres()[p.start + i]);
        }
        bool fixesValue() const override { return true; }
        std::unique_ptr<BoundaryCondition<Scalar>> clone() const override
        {
            return std::make_unique<ExactBoundary>(*this);
        }
    };
    phi.setCondition(mesh.findPatch("sides"), std::make_unique<ExactBoundary>());
    phi.correctBoundaryConditions();

    const ScalarList gamma(mesh.nFaces(), problem.gamma);
    ScalarList flux(mesh.nFaces());
    for (Label f = 0; f < mesh.nFaces(); ++f) flux[f] = problem.velocity.dot(mesh.faceAreas()[f]);

    LinearSolverSettings settings{"PBiCGStab", 1e-13, 0.0, 2000, 0};
    // Deferred corrections (non-orthogonal Laplacian part, higher-order convection) are
    // iterated to convergence.
    for (int iteration = 0; iteration < 40; ++iteration) {
        FvScalarMatrix eqn = negativeLaplacian(phi, gamma, true);
        if (problem.velocity.norm() > 0) eqn += convection(phi, flux, problem.scheme);
        ScalarList source(mesh.nCells());
        for (Label c = 0; c < mesh.nCells(); ++c) {
            const Vec3& x = mesh.cellCentres()[c];
            const double f = problem.velocity.dot(exactGradient(x)) - problem.gamma * exactLaplacian(x);
            source[c] = f * mesh.cellVolumes()[c];
        }
        eqn.addSource(source);
        eqn.solve(settings);
        phi.correctBoundaryConditions();
    }
    double sum = 0, volume = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const double e = phi[c] - exact(mesh.cellCentres()[c]);
        sum += e * e * mesh.cellVolumes()[c];
        volume += mesh.cellVolumes()[c];
    }
    return std::sqrt(sum / volume);
}

double observedOrder(const Problem& problem, double skew, int n0,
                     PolyMesh (*meshOf)(int, double) = test::unitSquareMesh)
{
    const double e1 = solveError(meshOf(n0, skew), problem);
    const double e2 = solveError(meshOf(2 * n0, skew), problem);
    const double e3 = solveError(meshOf(4 * n0, skew), problem);
    const double order = std::log(e2 / e3) / std::log(2.0);
    std::printf("errors %.3e %.3e %.3e, observed order %.2f (previous pair %.2f)\n", e1, e2, e3,
                order, std::log(e1 / e2) / std::log(2.0));
    return order;
}

}  // namespace

// Second order is the formal order of the central Laplacian; 1.8 leaves room for the
// pre-asymptotic range at these resolutions.
TEST(DiscretisationOrder, LaplacianSecondOrderOnUniformMesh)
{
    EXPECT_GT(observedOrder(Problem{}, 0.0, 8), 1.8);
}

TEST(DiscretisationOrder, LaplacianSecondOrderOnSkewedMeshWithCorrection)
{
    // Non-orthogonality up to ~25° and skewness that do not vanish under refinement. The
    // correction (LaplacianCorrection.h) shifts the two-point difference to the face
    // centre by the skewness vector and takes the tangential part from point values.
    // Measured: errors 8.25e-3, 2.39e-3, 6.36e-4 on 8/16/32 cells, orders 1.79 then 1.91
    // (1.97 to 64 cells). With the interpolated least-squares cell gradient in the
    // tangential part instead it was 7.0e-3, 2.9e-3, 1.0e-3: orders 1.27 then 1.52,
    // second order only from 64 cells on (1.82, 1.94, 1.98 up to 256). 1.8 leaves the
    // same room for the pre-asymptotic range as on the uniform mesh.
    EXPECT_GT(observedOrder(Problem{}, 0.5, 8), 1.8);
}

TEST(DiscretisationOrder, LaplacianSecondOrderOnDistortedCube)
{
    // The same solution (constant in z) on hexahedra distorted in all three directions,
    // with non-planar faces. Measured: errors 1.64e-2, 4.19e-3, 1.12e-3 on 4/8/16 cells,
    // orders 1.97 then 1.90 (the cell-gradient correction: 1.85e-2, 4.82e-3, 1.38e-3,
    // orders 1.94 then 1.80).
    EXPECT_GT(observedOrder(Problem{}, 0.5, 4, test::unitCubeMesh), 1.8);
}

TEST(DiscretisationOrder, UpwindConvectionIsFirstOrder)
{
    Problem p{1e-3, Vec3(1.0, 0.6, 0), ConvectionScheme::Upwind};
    const double order = observedOrder(p, 0.0, 8);
    EXPECT_GT(order, 0.8);
    EXPECT_LT(order, 1.3);
}

TEST(DiscretisationOrder, LinearUpwindConvectionIsSecondOrder)
{
    Problem p{1e-3, Vec3(1.0, 0.6, 0), ConvectionScheme::LinearUpwind};
    EXPECT_GT(observedOrder(p, 0.0, 8), 1.7);
}

TEST(DiscretisationOrder, LinearUpwindSecondOrderOnSkewedMesh)
{
    // Measured: errors 6.66e-2, 1.74e-2, 3.72e-3, orders 1.93 then 2.23 (6.68e-2,
    // 1.76e-2, 3.78e-3 with the earlier Laplacian correction): convection dominates
    // at Γ = 1e-3, and linearUpwind's gradient extrapolation from the cell centre to the
    // face centre has no skewness error. 1.8 as for the Laplacian.
    Problem p{1e-3, Vec3(1.0, 0.6, 0), ConvectionScheme::LinearUpwind};
    EXPECT_GT(observedOrder(p, 0.5, 8), 1.8);
}

TEST(DiscretisationOrder, VanLeerConvergesFasterThanUpwind)
{
    // A TVD scheme falls to first order at extrema, so between one and two.
    Problem p{1e-3, Vec3(1.0, 0.6, 0), ConvectionScheme::VanLeer};
    EXPECT_GT(observedOrder(p, 0.0, 8), 1.2);
}
