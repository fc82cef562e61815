// The explicit non-orthogonal and skewness part of the Laplacian flux
// (solver/finiteVolume/LaplacianCorrection.h) and the linear-exact point interpolation it
// takes the tangential face gradient from (PointInterpolation.h).
#include <cmath>
#include <functional>
#include <memory>

#include <gtest/gtest.h>

#include "solver/finiteVolume/ImplicitOperators.h"
#include "solver/finiteVolume/LaplacianCorrection.h"
#include "solver/finiteVolume/PointInterpolation.h"
#include "solver/mesh/AxisymmetricWedge.h"
#include "solver/mesh/BlockMesher.h"
#include "tests/support/UnitCubeMesh.h"
#include "tests/support/UnitSquareMesh.h"

using namespace keelson;

namespace {

const double pi = std::acos(-1.0);

// A value condition that takes its face values from a function of position.
template <class T>
class FunctionValue final : public BoundaryCondition<T> {
public:
    explicit FunctionValue(std::function<T(const Vec3&)> f) : f_(std::move(f)) {}
    std::string type() const override { return "functionValue"; }
    void update(const PolyMesh& mesh, const Patch& patch, const std::vector<T>&,
                const BoundaryContext&, BoundaryCoefficients<T>& c) override
    {
        if constexpr (std::is_same_v<T, Scalar>) {
            c.internal.assign(patch.size, 0.0);
        } else {
            c.internal.assign(patch.size, Vec3::Zero());
        }
        c.boundary.resize(patch.size);
        for (Label i = 0; i < patch.size; ++i)
            c.boundary[i] = f_(mesh.faceCentres()[patch.start + i]);
    }
    bool fixesValue() const override { return true; }
    std::unique_ptr<BoundaryCondition<T>> clone() const override
    {
        return std::make_unique<FunctionValue>(*this);
    }

private:
    std::function<T(const Vec3&)> f_;
};

// A distorted unit cube (non-orthogonal, skewed hexahedra with non-planar faces).
PolyMesh distortedCube(int n) { return test::unitCubeMesh(n, 0.5); }

// The function's values in the cells and on every non-empty patch but
// `zeroGradientPatch`, which is zeroGradient (its values then not the function's).
template <class T>
VolField<T> fieldOf(const PolyMesh& mesh, const std::function<T(const Vec3&)>& f,
                    const std::string& zeroGradientPatch = "")
{
    VolField<T> field("field", mesh, f(Vec3::Zero()));
    for (std::size_t i = 0; i < mesh.patches().size(); ++i) {
        const Patch& patch = mesh.patches()[i];
        const auto pi = static_cast<Label>(i);
        if (patch.type == PatchType::Empty) {
            field.setCondition(pi, std::make_unique<EmptyCondition<T>>());
        } else if (patch.name == zeroGradientPatch) {
            field.setCondition(pi, std::make_unique<ZeroGradientCondition<T>>());
        } else {
            field.setCondition(pi, std::make_unique<FunctionValue<T>>(f));
        }
    }
    for (Label c = 0; c < mesh.nCells(); ++c) field[c] = f(mesh.cellCentres()[c]);
    field.correctBoundaryConditions();
    return field;
}

Scalar linear2D(const Vec3& x)
{
    return 1.0 + 2.0 * x.x() - 3.0 * x.y();
}
Scalar linear3D(const Vec3& x)
{
    return 1.0 + 2.0 * x.x() - 3.0 * x.y() + 0.5 * x.z();
}
const Vec3 gradient3D(2.0, -3.0, 0.5);

// Largest |S| over the mesh's faces, the scale of a flux of a unit gradient.
Scalar largestFaceArea(const PolyMesh& mesh)
{
    Scalar largest = 0;
    for (Scalar a : mesh.faceAreaMagnitudes()) largest = std::max(largest, a);
    return largest;
}

}  // namespace

TEST(PointInterpolation, LinearFieldsAreExactOnDistortedMeshes)
{
    // Exact for linear fields, so only round-off: 1e-12 of values of order one.
    const PolyMesh square = test::unitSquareMesh(8, 0.5);
    const ScalarList p2 = interpolateToPoints(fieldOf<Scalar>(square, linear2D));
    for (Label p = 0; p < square.nPoints(); ++p) {
        EXPECT_NEAR(p2[p], linear2D(square.points()[p]), 1e-12) << "point " << p;
    }
    const PolyMesh cube = distortedCube(5);
    const ScalarList p3 = interpolateToPoints(fieldOf<Scalar>(cube, linear3D));
    for (Label p = 0; p < cube.nPoints(); ++p) {
        EXPECT_NEAR(p3[p], linear3D(cube.points()[p]), 1e-12) << "point " << p;
    }
    const auto linearVector = [](const Vec3& x) {
        return Vec3(linear3D(x), 2 * x.y(), x.z() - x.x());
    };
    const VectorList pv = interpolateToPoints(fieldOf<Vec3>(cube, linearVector));
    for (Label p = 0; p < cube.nPoints(); ++p) {
        EXPECT_LT((pv[p] - linearVector(cube.points()[p])).norm(), 1e-12) << "point " << p;
    }
}

TEST(PointInterpolation, MaskedPointsOnlyAndWedgeStencilsThatSpanAPlane)
{
    // The cell centres of a wedge lie in its mid-plane, so its points' stencils span no
    // volume; a field that does not vary across the wedge is still reproduced exactly.
    BlockMeshDescription d;
    d.vertices = {Vec3(0, 0, 0),   Vec3(1, 0, 0),   Vec3(1, 2, 0),   Vec3(0, 2, 0),
                  Vec3(0, 0, 0.1), Vec3(1, 0, 0.1), Vec3(1, 2, 0.1), Vec3(0, 2, 0.1)};
    d.blocks = {{{0, 1, 2, 3, 4, 5, 6, 7}, {4, 6, 1}, {1, 1, 1}}};
    d.patches = {{"axis", PatchType::Symmetry, {{0, 4, 7, 3}}},
                 {"wall", PatchType::Wall, {{1, 2, 6, 5}, {0, 1, 5, 4}, {3, 7, 6, 2}}}};
    d.defaultPatchName = "frontAndBack";
    const PolyMesh wedge = revolveToWedge(generateBlockMesh(d), WedgeSettings{});
    const auto radialAxial = [](const Vec3& x) {
        return 1.0 + std::hypot(x.x(), x.y()) - 2 * x.z();
    };
    // The fit is constant across the wedge, so a point on a side (at ±2.5°) gets the
    // value at x = r cos 2.5°: off by r (1 − cos 2.5°) ≤ 9.5e-4 for r ≤ 1. Unmasked
    // points stay zero.
    const std::vector<char> mask = [&] {
        std::vector<char> m(wedge.nPoints(), 0);
        for (Label p = 0; p < wedge.nPoints(); p += 2) m[p] = 1;
        return m;
    }();
    const ScalarList values = interpolateToPoints(fieldOf<Scalar>(wedge, radialAxial), &mask);
    for (Label p = 0; p < wedge.nPoints(); ++p) {
        const double expected = mask[p] ? radialAxial(wedge.points()[p]) : 0.0;
        EXPECT_NEAR(values[p], expected, 1.5e-3) << "point " << p;
    }
}

TEST(LaplacianCorrection, FluxOfALinearFieldIsExactOnSkewedMeshes)
{
    // With either correction the flux Γ S·∇φ of a linear field is exact on every face
    // (all boundary faces fix the value); without it the non-orthogonal part is missing
    // (a check that the test can fail).
    for (const PolyMesh& mesh : {test::unitSquareMesh(8, 0.5), distortedCube(4)}) {
        const bool twoD = mesh.nSolvedDimensions() == 2;
        const VolScalarField phi =
            twoD ? fieldOf<Scalar>(mesh, linear2D) : fieldOf<Scalar>(mesh, linear3D);
        const Vec3 g = twoD ? Vec3(2.0, -3.0, 0.0) : gradient3D;
        const ScalarList gamma(mesh.nFaces(), 0.7);
        const ScalarList plain = laplacianFlux(phi, gamma, LaplacianCorrectionScheme::Uncorrected);
        const std::vector<char> empty = emptyFaceMask(mesh);
        const double scale = 0.7 * g.norm() * largestFaceArea(mesh);
        for (const auto scheme :
             {LaplacianCorrectionScheme::SkewCorrected, LaplacianCorrectionScheme::CellGradient}) {
            const ScalarList corrected = laplacianFlux(phi, gamma, scheme);
            double largestPlainError = 0;
            for (Label f = 0; f < mesh.nFaces(); ++f) {
                if (empty[f]) continue;
                const double exact = 0.7 * mesh.faceAreas()[f].dot(g);
                EXPECT_NEAR(corrected[f], exact, 1e-12 * scale) << "face " << f;
                largestPlainError = std::max(largestPlainError, std::abs(plain[f] - exact));
            }
            EXPECT_GT(largestPlainError, 0.05 * scale);
        }
    }
}

TEST(LaplacianCorrection, SchemesByName)
{
    EXPECT_EQ(laplacianCorrectionSchemeFromString("corrected"),
              LaplacianCorrectionScheme::SkewCorrected);
    EXPECT_EQ(laplacianCorrectionSchemeFromString("cellGradient"),
              LaplacianCorrectionScheme::CellGradient);
    EXPECT_EQ(laplacianCorrectionSchemeFromString("uncorrected"),
              LaplacianCorrectionScheme::Uncorrected);
    EXPECT_THROW(laplacianCorrectionSchemeFromString("limited"), std::invalid_argument);
}

TEST(LaplacianCorrection, VectorFluxOfALinearFieldIsExact)
{
    // For U = A x + b the flux is Γ (S·∇)U = Γ A S; the two-point part plus the
    // correction must give it on every face of the distorted cube (all value-fixing).
    Tensor3 A;
    A << 1.0, -2.0, 0.5, 0.3, 1.5, -1.0, 2.0, 0.0, -0.7;
    const auto U = [&](const Vec3& x) { return Vec3(A * x + Vec3(1, 2, 3)); };
    const PolyMesh mesh = distortedCube(4);
    const VolVectorField field = fieldOf<Vec3>(mesh, U);
    const ScalarList gamma(mesh.nFaces(), 1.0);
    const VectorList correction = laplacianCorrectionFlux(field, gamma);
    const double scale = A.norm() * largestFaceArea(mesh);
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        const Label P = mesh.owner()[f];
        const Vec3 twoPoint = f < mesh.nInternalFaces()
                                  ? Vec3(field[mesh.neighbour()[f]] - field[P])
                                  : Vec3(field.boundaryValue(f) - field[P]);
        const Vec3 flux =
            mesh.faceAreaMagnitudes()[f] * mesh.deltaCoeffs()[f] * twoPoint + correction[f];
        EXPECT_LT((flux - A * mesh.faceAreas()[f]).norm(), 1e-12 * scale) << "face " << f;
    }
}

TEST(LaplacianCorrection, VanishesOnUniformMeshesAndSkewnessLiesInTheFace)
{
    // Uniform meshes are orthogonal and unskewed: the correction is exactly zero, so
    // their results do not change with it.
    const PolyMesh uniform = test::unitSquareMesh(6, 0.0);
    const VolScalarField phi = fieldOf<Scalar>(uniform, linear2D, "sides");
    for (Scalar c : laplacianCorrectionFlux(phi, ScalarList(uniform.nFaces(), 1.0)))
        EXPECT_EQ(c, 0.0);
    for (const Vec3& s : skewnessVectors(uniform)) EXPECT_LT(s.norm(), 1e-15);
    // On the skewed mesh s = x_f − x_i joins two points of the face plane.
    const PolyMesh skewed = test::unitSquareMesh(8, 0.5);
    const VectorList s = skewnessVectors(skewed);
    double largest = 0;
    for (Label f = 0; f < skewed.nInternalFaces(); ++f) {
        EXPECT_LT(std::abs(s[f].dot(skewed.faceAreas()[f])),
                  1e-15 * skewed.faceAreaMagnitudes()[f]);
        largest = std::max(largest, s[f].norm());
    }
    EXPECT_GT(largest, 1e-3);
}
