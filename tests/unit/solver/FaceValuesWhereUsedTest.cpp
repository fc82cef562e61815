// Operators that form their face values where they use them (linearFaceValue,
// convectedFaceValue) instead of reading a list of face values made first: the Gauss
// gradient is bit for bit the one of the linear face values, the convection term with a
// gradient at hand the one that forms the gradient itself, the interface normal flux with
// α's gradient passed in the one that forms it, and a kept matrix set to the time
// derivative the new matrix of ddtEuler / ddtBackward.

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "solver/finiteVolume/ConvectedFaceValue.h"
#include "solver/finiteVolume/FaceInterpolation.h"
#include "solver/finiteVolume/Gradient.h"
#include "solver/finiteVolume/ImplicitOperators.h"
#include "solver/twoPhase/AlphaTransport.h"
#include "tests/support/UnitSquareMesh.h"

namespace keelson {
namespace {

// A smooth scalar with a fixed value on the sides, on a skewed mesh (non-uniform weights).
VolScalarField waveField(const PolyMesh& mesh)
{
    VolScalarField phi("phi", mesh, 0.0);
    phi.setCondition(mesh.findPatch("sides"), std::make_unique<FixedValueCondition<Scalar>>(0.3));
    phi.setCondition(mesh.findPatch("frontAndBack"), std::make_unique<EmptyCondition<Scalar>>());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.cellCentres()[c];
        phi[c] = std::sin(3 * x.x()) * std::cos(2 * x.y());
    }
    phi.correctBoundaryConditions();
    return phi;
}

VolVectorField swirlField(const PolyMesh& mesh)
{
    VolVectorField U("U", mesh, Vec3::Zero());
    U.setCondition(mesh.findPatch("sides"), std::make_unique<ZeroGradientCondition<Vec3>>());
    U.setCondition(mesh.findPatch("frontAndBack"), std::make_unique<EmptyCondition<Vec3>>());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        const Vec3& x = mesh.cellCentres()[c];
        U[c] = Vec3(std::sin(2 * x.y()), -std::sin(2 * x.x()) + 0.3, 0.0);
    }
    U.correctBoundaryConditions();
    return U;
}

// Σ_f ±φ_f S_f / V from interpolateLinear's face list, by a serial face loop in ascending
// face order (the order the gradient's gathers add in), empty faces left out.
VectorList gradientFromFaceList(const VolScalarField& field)
{
    const PolyMesh& mesh = field.mesh();
    const ScalarList faces = interpolateLinear(field);
    const std::vector<char> empty = emptyFaceMask(mesh);
    VectorList sum(mesh.nCells(), Vec3::Zero());
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        if (empty[f]) continue;
        const Vec3 term = faces[f] * mesh.faceAreas()[f];
        sum[mesh.owner()[f]] += term;
        if (f < mesh.nInternalFaces()) sum[mesh.neighbour()[f]] -= term;
    }
    for (Label c = 0; c < mesh.nCells(); ++c) {
        sum[c] = (sum[c] / mesh.cellVolumes()[c]).cwiseProduct(mesh.solutionDirections());
    }
    return sum;
}

ScalarList uniformFlux(const PolyMesh& mesh, const Vec3& velocity)
{
    ScalarList flux(mesh.nFaces());
    for (Label f = 0; f < mesh.nFaces(); ++f) flux[f] = velocity.dot(mesh.faceAreas()[f]);
    return flux;
}

template <class T>
void expectSameMatrix(const FvMatrix<T>& a, const FvMatrix<T>& b)
{
    EXPECT_EQ(a.diag(), b.diag());
    EXPECT_EQ(a.upper(), b.upper());
    EXPECT_EQ(a.lower(), b.lower());
    EXPECT_TRUE(a.source() == b.source());
    EXPECT_TRUE(a.internalCoeffs() == b.internalCoeffs());
    EXPECT_TRUE(a.boundaryCoeffs() == b.boundaryCoeffs());
    EXPECT_EQ(a.symmetric(), b.symmetric());
}

TEST(FaceValuesWhereUsed, GaussGradientIsThatOfTheLinearFaceValues)
{
    const PolyMesh mesh = test::unitSquareMesh(12, 0.3);
    const VolScalarField phi = waveField(mesh);
    const VectorList expected = gradientFromFaceList(phi);
    const VectorList gradient = keelson::gradient(phi);
    ASSERT_EQ(gradient.size(), expected.size());
    for (Label c = 0; c < mesh.nCells(); ++c) EXPECT_EQ(gradient[c], expected[c]) << "cell " << c;
}

// The least-squares gradient of some cells (what the Laplacian correction asks for on a
// nearly orthogonal mesh) is, in those cells, the gradient of all cells to the bit.
TEST(FaceValuesWhereUsed, LeastSquaresGradientOfSomeCellsIsThatOfAllInThem)
{
    const PolyMesh mesh = test::unitSquareMesh(12, 0.3);
    const VolScalarField phi = waveField(mesh);
    const VolVectorField U = swirlField(mesh);
    std::vector<char> some(mesh.nCells(), 0);
    for (Label c = 0; c < mesh.nCells(); c += 7) some[c] = 1;
    const VectorList all = keelson::gradient(phi, GradientScheme::LeastSquares);
    const VectorList part = leastSquaresGradientOfCells(phi, some);
    const std::vector<Tensor3> allU = keelson::gradient(U, GradientScheme::LeastSquares);
    const std::vector<Tensor3> partU = leastSquaresGradientOfCells(U, some);
    ASSERT_EQ(part.size(), all.size());
    ASSERT_EQ(partU.size(), allU.size());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        EXPECT_EQ(part[c], some[c] ? all[c] : Vec3::Zero()) << "cell " << c;
        EXPECT_EQ(partU[c], some[c] ? allU[c] : Tensor3::Zero()) << "cell " << c;
    }
}

TEST(FaceValuesWhereUsed, LinearFaceValueIsInterpolateCells)
{
    const PolyMesh mesh = test::unitSquareMesh(12, 0.3);
    const VolVectorField U = swirlField(mesh);
    const VectorList faces = interpolateCells(mesh, U.internal());
    for (Label f = 0; f < mesh.nInternalFaces(); ++f) {
        EXPECT_EQ(linearFaceValue(mesh, U.internal(), f), faces[f]) << "face " << f;
    }
}

TEST(FaceValuesWhereUsed, ConvectionWithTheGradientAtHandIsTheSame)
{
    const PolyMesh mesh = test::unitSquareMesh(12, 0.3);
    const ScalarList flux = uniformFlux(mesh, Vec3(0.7, -0.4, 0.0));
    for (ConvectionScheme scheme :
         {ConvectionScheme::LinearUpwind, ConvectionScheme::VanLeer,
          ConvectionScheme::LimitedLinear, ConvectionScheme::Linear, ConvectionScheme::Upwind}) {
        VolVectorField U = swirlField(mesh);
        FvVectorMatrix formed(U), given(U);
        addConvection(formed, flux, scheme, GradientScheme::GaussLinear);
        addConvection(given, flux, scheme, gradient(U));
        expectSameMatrix(formed, given);

        VolScalarField phi = waveField(mesh);
        FvScalarMatrix scalarFormed(phi), scalarGiven(phi);
        addConvection(scalarFormed, flux, scheme, GradientScheme::LeastSquares);
        addConvection(scalarGiven, flux, scheme, gradient(phi, GradientScheme::LeastSquares));
        expectSameMatrix(scalarFormed, scalarGiven);
    }
}

TEST(FaceValuesWhereUsed, ConvectionRefusesAGradientOfTheWrongSize)
{
    const PolyMesh mesh = test::unitSquareMesh(6);
    VolVectorField U = swirlField(mesh);
    FvVectorMatrix m(U);
    const ScalarList flux = uniformFlux(mesh, Vec3(1, 0, 0));
    const std::vector<Tensor3> tooShort(static_cast<std::size_t>(mesh.nCells() - 1),
                                        Tensor3::Zero());
    EXPECT_THROW(addConvection(m, flux, ConvectionScheme::LinearUpwind, tooShort),
                 std::invalid_argument);
    // Upwind and linear read no gradient: an empty one is fine.
    EXPECT_NO_THROW(addConvection(m, flux, ConvectionScheme::Upwind, std::vector<Tensor3>()));
}

TEST(FaceValuesWhereUsed, InterfaceNormalFluxWithTheGradientPassedInIsTheSame)
{
    const PolyMesh mesh = test::unitSquareMesh(12, 0.3);
    VolScalarField alpha("alpha", mesh, 0.0);
    alpha.setCondition(mesh.findPatch("sides"), std::make_unique<ZeroGradientCondition<Scalar>>());
    alpha.setCondition(mesh.findPatch("frontAndBack"), std::make_unique<EmptyCondition<Scalar>>());
    for (Label c = 0; c < mesh.nCells(); ++c) {
        alpha[c] = mesh.cellCentres()[c].y() < 0.4 + 0.2 * mesh.cellCentres()[c].x() ? 1.0 : 0.0;
    }
    alpha.correctBoundaryConditions();
    EXPECT_EQ(interfaceNormalFlux(alpha, gradient(alpha)), interfaceNormalFlux(alpha));
}

TEST(FaceValuesWhereUsed, AKeptMatrixSetToTheTimeDerivativeIsANewOne)
{
    const PolyMesh mesh = test::unitSquareMesh(8, 0.2);
    VolVectorField U = swirlField(mesh);
    const VectorList old = U.internal();
    VectorList oldOld = old;
    for (Vec3& u : oldOld) u *= 0.9;
    const ScalarList rho(static_cast<std::size_t>(mesh.nCells()), 998.0);
    const ScalarList rhoOld(static_cast<std::size_t>(mesh.nCells()), 997.0);
    ScalarList oldVolumes = mesh.cellVolumes();
    for (Scalar& v : oldVolumes) v *= 1.01;

    // A matrix used before: convection made it asymmetric and filled every list.
    FvVectorMatrix kept(U);
    addConvection(kept, uniformFlux(mesh, Vec3(0.5, 0.2, 0)), ConvectionScheme::LinearUpwind);
    setDdtEuler(kept, old, rho, rhoOld, 1e-3, &oldVolumes);
    expectSameMatrix(kept, ddtEuler(U, old, rho, rhoOld, 1e-3, &oldVolumes));

    addConvection(kept, uniformFlux(mesh, Vec3(0.5, 0.2, 0)), ConvectionScheme::VanLeer);
    setDdtBackward(kept, old, oldOld, rho, rhoOld, rhoOld, 1e-3, 1.2e-3);
    expectSameMatrix(kept, ddtBackward(U, old, oldOld, rho, rhoOld, rhoOld, 1e-3, 1.2e-3));
}

}  // namespace
}  // namespace keelson
