// Verification of the discrete actuator-disk force (ActuatorDiskDistribution): the cell
// forces of hex meshes must return the prescribed thrust and torque (the torque with the
// cell centres as lever arms, as the finite-volume momentum equation applies them), give
// each cell its share of the annulus, follow the body, and report what the mesh misses.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "solver/mesh/PolyMesh.h"
#include "solver/sources/ActuatorDisk.h"
#include "solver/sources/CellLocator.h"
#include "solver/sources/GaussLegendre.h"

namespace keelson {
namespace {

ScalarList linspace(Scalar lower, Scalar upper, int nCells)
{
    ScalarList x(nCells + 1);
    for (int i = 0; i <= nCells; ++i) x[i] = lower + (upper - lower) * i / nCells;
    return x;
}

// A structured hexahedral mesh on the tensor grid xs x ys x zs, ordered like OpenFOAM
// (internal faces upper-triangular, then one boundary patch), optionally moved rigidly:
// points = rotation * grid + translation.
PolyMesh makeHexMesh(const ScalarList& xs, const ScalarList& ys, const ScalarList& zs,
                     const Tensor3& rotation = Tensor3::Identity(),
                     const Vec3& translation = Vec3::Zero())
{
    const int nx = static_cast<int>(xs.size()) - 1;
    const int ny = static_cast<int>(ys.size()) - 1;
    const int nz = static_cast<int>(zs.size()) - 1;
    auto point = [&](int i, int j, int k) {
        return static_cast<Label>(i + (nx + 1) * (j + (ny + 1) * k));
    };
    auto cell = [&](int i, int j, int k) { return static_cast<Label>(i + nx * (j + ny * k)); };
    VectorList points;
    for (int k = 0; k <= nz; ++k) {
        for (int j = 0; j <= ny; ++j) {
            for (int i = 0; i <= nx; ++i) {
                points.push_back(rotation * Vec3(xs[i], ys[j], zs[k]) + translation);
            }
        }
    }
    // Faces normal to +x, +y, +z at grid index (i, j, k), point loops right-handed about
    // the normal.
    auto faceX = [&](int i, int j, int k) {
        return PolyMesh::Face{point(i, j, k), point(i, j + 1, k), point(i, j + 1, k + 1),
                              point(i, j, k + 1)};
    };
    auto faceY = [&](int i, int j, int k) {
        return PolyMesh::Face{point(i, j, k), point(i, j, k + 1), point(i + 1, j, k + 1),
                              point(i + 1, j, k)};
    };
    auto faceZ = [&](int i, int j, int k) {
        return PolyMesh::Face{point(i, j, k), point(i + 1, j, k), point(i + 1, j + 1, k),
                              point(i, j + 1, k)};
    };
    auto reversed = [](PolyMesh::Face f) { return PolyMesh::Face(f.rbegin(), f.rend()); };
    std::vector<PolyMesh::Face> faces;
    LabelList owner;
    LabelList neighbour;
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < ny; ++j) {
            for (int i = 0; i < nx; ++i) {
                // Neighbours +x, +y, +z have increasing indices: upper-triangular order.
                if (i + 1 < nx) {
                    faces.push_back(faceX(i + 1, j, k));
                    owner.push_back(cell(i, j, k));
                    neighbour.push_back(cell(i + 1, j, k));
                }
                if (j + 1 < ny) {
                    faces.push_back(faceY(i, j + 1, k));
                    owner.push_back(cell(i, j, k));
                    neighbour.push_back(cell(i, j + 1, k));
                }
                if (k + 1 < nz) {
                    faces.push_back(faceZ(i, j, k + 1));
                    owner.push_back(cell(i, j, k));
                    neighbour.push_back(cell(i, j, k + 1));
                }
            }
        }
    }
    const auto nInternal = static_cast<Label>(faces.size());
    for (int k = 0; k < nz; ++k) {
        for (int j = 0; j < ny; ++j) {
            faces.push_back(reversed(faceX(0, j, k)));
            owner.push_back(cell(0, j, k));
            faces.push_back(faceX(nx, j, k));
            owner.push_back(cell(nx - 1, j, k));
        }
    }
    for (int k = 0; k < nz; ++k) {
        for (int i = 0; i < nx; ++i) {
            faces.push_back(reversed(faceY(i, 0, k)));
            owner.push_back(cell(i, 0, k));
            faces.push_back(faceY(i, ny, k));
            owner.push_back(cell(i, ny - 1, k));
        }
    }
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            faces.push_back(reversed(faceZ(i, j, 0)));
            owner.push_back(cell(i, j, 0));
            faces.push_back(faceZ(i, j, nz));
            owner.push_back(cell(i, j, nz - 1));
        }
    }
    const auto nFaces = static_cast<Label>(faces.size());
    std::vector<Patch> patches{{"boundary", PatchType::Patch, nInternal, nFaces - nInternal}};
    return PolyMesh(std::move(points), std::move(faces), std::move(owner),
                    std::move(neighbour), std::move(patches));
}

Tensor3 rotationAbout(const Vec3& axis, Scalar angle)
{
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

struct Totals {
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero();  // about the disk centre, cell centres as lever arms
};

Totals totals(const PolyMesh& mesh, const VectorList& force, const Vec3& centre)
{
    Totals t;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        t.force += force[c];
        t.moment += (mesh.cellCentres()[c] - centre).cross(force[c]);
    }
    return t;
}

// The KP458-like proportions of the reference study at unit tip radius: hub ratio 0.2.
constexpr Scalar tipRadius = 1.0;
constexpr Scalar hubRadius = 0.2;
constexpr Scalar thrust = 1200.0;
constexpr Scalar torque = 310.0;
// Requirement of the task: the discrete sums return T and Q within 0.5 %.
constexpr Scalar sumTolerance = 5e-3;

ActuatorDiskGeometry diskGeometry(Scalar thickness, const Vec3& centre, const Vec3& axis)
{
    ActuatorDiskGeometry g;
    g.centre = centre;
    g.axis = axis;
    g.hubRadius = hubRadius;
    g.tipRadius = tipRadius;
    g.thickness = thickness;
    return g;
}

// A cube mesh of cell size h around the disk; the centre is offset from the grid planes so
// that the disk cuts cells in every direction.
PolyMesh meshAroundDisk(Scalar h)
{
    const int nAcross = static_cast<int>(std::lround(2.6 / h));
    const int nAxial = static_cast<int>(std::lround(0.8 / h));
    return makeHexMesh(linspace(-0.4, 0.4, nAxial), linspace(-1.3, 1.3, nAcross),
                       linspace(-1.3, 1.3, nAcross));
}

const Vec3 offCentre(0.013, 0.021, -0.017);

class ResolvedDisk : public ::testing::TestWithParam<int> {};

TEST_P(ResolvedDisk, CellForcesReturnThrustAndTorque)
{
    const int cellsAcrossBlade = GetParam();
    const Scalar h = (tipRadius - hubRadius) / cellsAcrossBlade;
    const PolyMesh mesh = meshAroundDisk(h);
    const ActuatorDisk disk(diskGeometry(0.2, offCentre, Vec3::UnitX()));

    const VectorList force = disk.distribute(mesh, thrust, torque);
    const Totals t = totals(mesh, force, disk.centre());
    const Scalar thrustError = std::abs(-t.force.x() - thrust) / thrust;
    const Scalar torqueError = std::abs(t.moment.x() - torque) / torque;
    std::printf("cells across R_P - R_H: %2d  thrust error %.2e  torque error %.2e\n",
                cellsAcrossBlade, thrustError, torqueError);
    EXPECT_LT(thrustError, sumTolerance);
    EXPECT_LT(torqueError, sumTolerance);
    // The azimuthal forces cancel and the thrust has no moment: what is left is set by the
    // cell-centre lever arms, small against T R_P.
    EXPECT_LT(t.force.tail<2>().norm(), 1e-9 * thrust);
    EXPECT_LT(t.moment.tail<2>().norm(), sumTolerance * thrust * tipRadius);
}

INSTANTIATE_TEST_SUITE_P(CellsAcrossBlade, ResolvedDisk, ::testing::Values(4, 8, 16));

TEST(ActuatorDiskDistribution, DiskThinnerThanOneCellStillReturnsThrustAndTorque)
{
    const Scalar h = 0.1;
    const PolyMesh mesh = meshAroundDisk(h);
    // Delta = 0.3 h, straddling the grid plane x = 0 unevenly.
    const ActuatorDisk disk(diskGeometry(0.3 * h, Vec3(0.04 * h, 0.021, -0.017), Vec3::UnitX()));
    const ActuatorDiskDistribution distribution = disk.computeDistribution(mesh);
    const VectorList force = distribution.forces(thrust, torque, mesh.nCells());
    const Totals t = totals(mesh, force, disk.centre());
    EXPECT_LT(std::abs(-t.force.x() - thrust) / thrust, sumTolerance);
    EXPECT_LT(std::abs(t.moment.x() - torque) / torque, sumTolerance);

    // The disk straddles the plane x = 0: the cells on the two sides share the thrust in
    // the ratio of the disk's thickness on each side, (0.15 + 0.04) : (0.15 - 0.04) h. The
    // lengths along each line are exact, so the split is exact to round-off.
    Scalar upstream = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        if (mesh.cellCentres()[c].x() > 0) upstream += -force[c].x();
    }
    EXPECT_NEAR(upstream / (-t.force.x()), 0.19 / 0.30, 1e-12);
}

TEST(ActuatorDiskDistribution, TiltedDiskOnGradedMesh)
{
    // Geometric grading in y and z (ratio 1.06) and an axis oblique to every grid line.
    auto graded = [](Scalar lower, Scalar upper, int n, Scalar ratio) {
        ScalarList x(n + 1);
        Scalar sum = 0;
        for (int i = 0; i < n; ++i) sum += std::pow(ratio, i);
        x[0] = lower;
        for (int i = 0; i < n; ++i) x[i + 1] = x[i] + (upper - lower) * std::pow(ratio, i) / sum;
        return x;
    };
    const PolyMesh mesh = makeHexMesh(linspace(-1.0, 1.0, 20), graded(-1.4, 1.4, 24, 1.06),
                                      graded(-1.4, 1.4, 24, 1.06));
    const Vec3 axis = Vec3(1.0, 0.4, -0.3).normalized();
    ActuatorDiskGeometry g = diskGeometry(0.15, offCentre, axis);
    g.rotation = RotationSense::LeftHanded;
    const ActuatorDisk disk(g);
    const VectorList force = disk.distribute(mesh, thrust, torque);
    const Totals t = totals(mesh, force, disk.centre());
    // Thrust on the fluid is -T along the axis; a left-handed disk turns the fluid in the
    // negative sense about the axis.
    EXPECT_LT((t.force + thrust * axis).norm() / thrust, sumTolerance);
    EXPECT_LT(std::abs(-t.moment.dot(axis) - torque) / torque, sumTolerance);
}

// Each cell's force by an independent per-cell integral: for an axis along x on an
// axis-aligned hex mesh the cell integral is (axial overlap of cell and disk) x (integral of
// the density over the cell's y-z rectangle), the latter with m x m Gauss points.
VectorList referenceCellForces(const PolyMesh& mesh, const ActuatorDisk& disk, int m)
{
    const Vec3 c = disk.centre();
    const Scalar halfThickness = 0.5 * disk.geometry().thickness;
    const QuadratureRule rule = gaussLegendre(m, 0.0, 1.0);
    VectorList reference(mesh.nCells(), Vec3::Zero());
    const auto& cellFaces = mesh.cellFaces();
    for (Label cell = 0; cell < mesh.nCells(); ++cell) {
        Vec3 lo = Vec3::Constant(1e30);
        Vec3 hi = Vec3::Constant(-1e30);
        for (Label f : cellFaces[cell]) {
            for (Label p : mesh.faces()[f]) {
                lo = lo.cwiseMin(mesh.points()[p]);
                hi = hi.cwiseMax(mesh.points()[p]);
            }
        }
        const Scalar overlap =
            std::min(hi.x(), c.x() + halfThickness) - std::max(lo.x(), c.x() - halfThickness);
        if (overlap <= 0) continue;
        for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
            for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
                const Vec3 x(c.x(), lo.y() + (hi.y() - lo.y()) * rule.nodes[a],
                             lo.z() + (hi.z() - lo.z()) * rule.nodes[b]);
                const Scalar w =
                    rule.weights[a] * rule.weights[b] * (hi.y() - lo.y()) * (hi.z() - lo.z());
                reference[cell] += overlap * w * disk.forceDensity(x, thrust, torque);
            }
        }
    }
    return reference;
}

Scalar relativeL1Difference(const VectorList& a, const VectorList& reference)
{
    Scalar difference = 0;
    Scalar norm = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        difference += (a[i] - reference[i]).norm();
        norm += reference[i].norm();
    }
    return difference / norm;
}

TEST(ActuatorDiskDistribution, CellSharesConvergeToTheExactCellIntegrals)
{
    const PolyMesh mesh = meshAroundDisk(0.2);
    const ActuatorDisk disk(diskGeometry(0.3, offCentre, Vec3::UnitX()));
    const VectorList reference = referenceCellForces(mesh, disk, 64);
    // The density is continuous (zero at hub and tip), so the reference converges: its own
    // error, from 32 to 64 points, must be far below the differences measured below.
    const Scalar referenceError =
        relativeL1Difference(referenceCellForces(mesh, disk, 32), reference);
    std::printf("reference cell integrals, 32 vs 64 points: %.2e\n", referenceError);

    Scalar previousError = 0;
    for (int linesPerCell : {4, 8, 16}) {
        DiskQuadratureSettings settings;
        settings.linesPerCellWidth = linesPerCell;
        const VectorList force =
            disk.computeDistribution(mesh, settings).forces(thrust, torque, mesh.nCells());
        const Scalar error = relativeL1Difference(force, reference);
        std::printf("lines per cell width %d: relative L1 error of the cell forces %.2e\n",
                    linesPerCell, error);
        EXPECT_GT(error, 10 * referenceError);
        // A line misplaced across a cell edge moves at most its own in-plane share, whose
        // width is the line spacing: at least first-order convergence in the spacing, so
        // each doubling of the lines must at least halve the error (0.6 for irregularity
        // of the cut pattern between resolutions).
        if (previousError > 0) {
            EXPECT_LT(error, 0.6 * previousError);
        }
        previousError = error;
    }
}

TEST(ActuatorDiskDistribution, ForcesRotateExactlyWithABodyAndItsMesh)
{
    const ScalarList xs = linspace(-0.4, 0.4, 4);
    const ScalarList ys = linspace(-1.2, 1.2, 12);
    const ActuatorDisk bodyFixed(diskGeometry(0.2, offCentre, Vec3::UnitX()));
    const PolyMesh restMesh = makeHexMesh(xs, ys, ys);
    const VectorList restForce = bodyFixed.distribute(restMesh, thrust, torque);

    const Tensor3 rotation = rotationAbout(Vec3(0.3, -1.0, 0.5), 0.7);
    const Vec3 translation(5.0, -2.0, 0.75);
    ActuatorDisk moved(bodyFixed.geometry());
    moved.setBodyPose(rotation, translation);
    const PolyMesh movedMesh = makeHexMesh(xs, ys, ys, rotation, translation);
    const VectorList movedForce = moved.distribute(movedMesh, thrust, torque);

    // The quadrature points move with the body and stay in the same cells, so every cell
    // force turns by R, to round-off (1e-12 of the largest cell force).
    Scalar largest = 0;
    for (const Vec3& f : restForce) largest = std::max(largest, f.norm());
    for (Label c = 0; c < restMesh.nCells(); ++c) {
        ASSERT_LT((movedForce[c] - rotation * restForce[c]).norm(), 1e-12 * largest)
            << "cell " << c;
    }
    const Totals rest = totals(restMesh, restForce, bodyFixed.centre());
    const Totals now = totals(movedMesh, movedForce, moved.centre());
    EXPECT_LT((now.force - rotation * rest.force).norm(), 1e-12 * thrust);
    EXPECT_LT((now.moment - rotation * rest.moment).norm(), 1e-12 * torque);
    EXPECT_LT((moved.centre() - (rotation * offCentre + translation)).norm(), 1e-14);
}

TEST(ActuatorDiskDistribution, DiskMovingThroughAFixedMeshKeepsItsLoad)
{
    const PolyMesh mesh = makeHexMesh(linspace(-1.5, 1.5, 30), linspace(-1.5, 1.5, 30),
                                      linspace(-1.5, 1.5, 30));
    ActuatorDisk disk(diskGeometry(0.2, offCentre, Vec3::UnitX()));
    const Tensor3 rotation = rotationAbout(Vec3(0.0, 0.2, 1.0), 0.4);
    disk.setBodyPose(rotation, Vec3(0.05, -0.1, 0.03));
    const VectorList force = disk.distribute(mesh, thrust, torque);
    const Totals t = totals(mesh, force, disk.centre());
    const Vec3 axis = rotation * Vec3::UnitX();
    EXPECT_LT((t.force + thrust * axis).norm() / thrust, sumTolerance);
    EXPECT_LT(std::abs(t.moment.dot(axis) - torque) / torque, sumTolerance);
}

TEST(ActuatorDiskDistribution, ReportsThePartOfTheDiskOutsideTheMesh)
{
    // The mesh covers y > 0 only (as a half-domain with a symmetry plane would).
    const ScalarList xs = linspace(-0.4, 0.4, 8);
    const PolyMesh mesh = makeHexMesh(xs, linspace(0.0, 1.3, 13), linspace(-1.3, 1.3, 26));
    const ActuatorDisk disk(diskGeometry(0.2, Vec3(0.013, 0.0, -0.017), Vec3::UnitX()));
    const ActuatorDiskDistribution d = disk.computeDistribution(mesh);
    // Half of the azimuthal lines (a multiple of 4, offset by half a step) lie in y > 0.
    EXPECT_NEAR(d.capturedThrustFraction, 0.5, 1e-6);
    EXPECT_NEAR(d.capturedTorqueFraction, 0.5, 1e-6);
    const Totals t = totals(mesh, d.forces(thrust, torque, mesh.nCells()), disk.centre());
    EXPECT_NEAR(-t.force.x(), 0.5 * thrust, 1e-6 * thrust);

    // A disk entirely off the mesh gives nothing, and says so.
    const ActuatorDisk away(diskGeometry(0.2, Vec3(10.0, 0.0, 0.0), Vec3::UnitX()));
    const ActuatorDiskDistribution none = away.computeDistribution(mesh);
    EXPECT_TRUE(none.cells.empty());
    EXPECT_EQ(none.capturedThrustFraction, 0.0);
}

TEST(ActuatorDiskDistribution, LineBudgetCoarsensTheQuadratureButKeepsTheLoad)
{
    const PolyMesh mesh = meshAroundDisk(0.1);
    const ActuatorDisk disk(diskGeometry(0.2, offCentre, Vec3::UnitX()));
    DiskQuadratureSettings settings;
    settings.maxLines = 2'000;
    const ActuatorDiskDistribution d = disk.computeDistribution(mesh, settings);
    EXPECT_LE(d.nLines, settings.maxLines);
    EXPECT_GT(d.lineSpacing, 0.1 / 4);
    EXPECT_NEAR(d.capturedThrustFraction, 1.0, 1e-5);
    EXPECT_NEAR(d.capturedTorqueFraction, 1.0, 1e-5);
    settings.linesPerCellWidth = 0;
    EXPECT_THROW(disk.computeDistribution(mesh, settings), std::invalid_argument);
}

TEST(CellLocator, FindsTheCellOfEveryCentreAndNothingOutside)
{
    const PolyMesh mesh = makeHexMesh(linspace(0.0, 1.0, 5), linspace(0.0, 2.0, 7),
                                      linspace(-1.0, 0.0, 3), rotationAbout(Vec3(1, 1, 1), 0.3),
                                      Vec3(0.1, 0.2, 0.3));
    BoundingBox everything{Vec3::Constant(-10), Vec3::Constant(10)};
    const CellLocator locator(mesh, everything);
    for (Label c = 0; c < mesh.nCells(); ++c) {
        EXPECT_EQ(locator.locate(mesh.cellCentres()[c]), c);
    }
    EXPECT_EQ(locator.locate(Vec3(9.0, 9.0, 9.0)), -1);
    EXPECT_EQ(locator.locate(Vec3(50.0, 0.0, 0.0)), -1);  // outside the indexed region

    // A segment through the whole mesh: consecutive pieces meet exactly (shared face planes),
    // each lies in its cell, and together they cover the part of the segment in the mesh,
    // whose length the summed cell volumes fix: here a line through a 1 x 2 x 1 block.
    const Tensor3 R = rotationAbout(Vec3(1, 1, 1), 0.3);
    const Vec3 t(0.1, 0.2, 0.3);
    const Vec3 start = R * Vec3(0.37, -1.0, -0.61) + t;
    const Vec3 end = R * Vec3(0.37, 3.0, -0.61) + t;
    std::vector<SegmentPiece> pieces;
    locator.clipSegment(start, end, pieces);
    ASSERT_EQ(pieces.size(), 7u);  // seven cells along y
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        if (i > 0) {
            EXPECT_EQ(pieces[i].t0, pieces[i - 1].t1);
        }
        const Scalar middle = 0.5 * (pieces[i].t0 + pieces[i].t1);
        EXPECT_EQ(locator.locate(start + middle * (end - start)), pieces[i].cell);
    }
    EXPECT_NEAR(pieces.front().t0, 0.25, 1e-12);  // enters at y = 0 of y in [-1, 3]
    EXPECT_NEAR(pieces.back().t1, 0.75, 1e-12);   // leaves at y = 2
}

TEST(CellLocator, SegmentInASharedFacePlaneIsCountedOnce)
{
    // Grid planes at y = 0, 1, 2; the segment runs along x inside the plane y = 1 that the
    // cells j = 0 and j = 1 share.
    const PolyMesh mesh = makeHexMesh(linspace(0.0, 1.0, 4), linspace(0.0, 2.0, 2),
                                      linspace(0.0, 1.0, 1));
    const CellLocator locator(mesh, BoundingBox{Vec3::Constant(-1), Vec3::Constant(3)});
    std::vector<SegmentPiece> pieces;
    locator.clipSegment(Vec3(-1.0, 1.0, 0.3), Vec3(3.0, 1.0, 0.3), pieces);
    ASSERT_EQ(pieces.size(), 4u);  // one row of four cells, not two
    Scalar covered = 0;
    for (const SegmentPiece& piece : pieces) covered += piece.t1 - piece.t0;
    EXPECT_NEAR(covered, 0.25, 1e-15);  // x in [0, 1] of [-1, 3]
}

}  // namespace
}  // namespace keelson
