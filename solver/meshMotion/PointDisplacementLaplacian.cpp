#include "solver/meshMotion/PointDisplacementLaplacian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/SparseCore>

#include "solver/linearSolvers/LinearSolver.h"

namespace keelson {

namespace {

using SparseMatrix = Eigen::SparseMatrix<Scalar>;
using Triplet = Eigen::Triplet<Scalar>;

// Points joined by an edge along the empty direction of a 2D mesh, merged into one node
// (union-find; the smallest point label names the group, so the numbering is reproducible).
LabelList thicknessGroups(const PolyMesh& mesh)
{
    LabelList parent(mesh.nPoints());
    std::iota(parent.begin(), parent.end(), 0);
    if (mesh.nSolvedDimensions() != 2) return parent;
    auto find = [&](Label p) {
        while (parent[p] != p) p = parent[p] = parent[parent[p]];
        return p;
    };
    const Vec3 emptyDirection = Vec3::Ones() - mesh.solutionDirections();
    const VectorList& x = mesh.points();
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        const PolyMesh::FaceRef face = mesh.faces()[f];
        for (std::size_t i = 0; i < face.size(); ++i) {
            const Label a = face[i];
            const Label b = face[(i + 1) % face.size()];
            const Vec3 edge = x[b] - x[a];
            const Scalar length = edge.norm();
            if (!(length > 0) || std::abs(edge.dot(emptyDirection)) < (1 - 1e-9) * length) {
                continue;
            }
            const Label ra = find(a), rb = find(b);
            if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
    }
    for (Label p = 0; p < mesh.nPoints(); ++p) parent[p] = find(p);
    return parent;
}

}  // namespace

struct PointDisplacementLaplacian::System {
    VectorList referencePoints;
    std::vector<PointMotionRole> pointRole;
    LabelList pointNode;  // node of each point
    std::vector<PointMotionRole> nodeRole;
    LabelList nodeDofStart;          // first unknown of each node
    std::vector<int> nodeDofCount;   // 3 free, 1-2 slip, 0 prescribed
    std::vector<Tensor3> nodeBasis;  // first nodeDofCount columns: tangent basis T
    LabelList nodeMovingIndex;       // index among the moving nodes, or -1
    LabelList movingNodePoint;       // a point of each moving node
    Label nUnknowns = 0;

    SparseMatrix matrix;    // A: couplings of the unknowns (lower triangle)
    SparseMatrix coupling;  // B: right-hand side b = B d_moving
    CsrMatrix csr;          // A in full, for the solver
    LinearSolverSettings settings;
    // The solutions for the twelve affine boundary motions d = e_a (y0)_b and d = e_a,
    // y0 = x_ref - basisCentre: any pose's solution is their combination (see displacements).
    Vec3 basisCentre = Vec3::Zero();
    std::array<Eigen::VectorXd, 12> basis;
    int basisIterations = 0;
    Scalar basisResidual = 0;
};

PointDisplacementLaplacian::PointDisplacementLaplacian(const PolyMesh& referenceMesh,
                                                       const MotionBoundary& boundary,
                                                       const ScalarList& cellDiffusivity,
                                                       Scalar tolerance, int maxIterations)
    : system_(std::make_unique<System>())
{
    const PolyMesh& mesh = referenceMesh;
    System& s = *system_;
    if (static_cast<Label>(cellDiffusivity.size()) != mesh.nCells()) {
        throw std::invalid_argument(
            "point displacement Laplacian: " + std::to_string(cellDiffusivity.size()) +
            " diffusivities for " + std::to_string(mesh.nCells()) + " cells");
    }
    for (Label c = 0; c < mesh.nCells(); ++c) {
        if (!(cellDiffusivity[c] > 0) || !std::isfinite(cellDiffusivity[c])) {
            throw std::invalid_argument("point displacement Laplacian: the diffusivity of cell " +
                                        std::to_string(c) + " is not positive and finite");
        }
    }
    s.referencePoints = mesh.points();
    s.pointRole = boundary.role;

    // Nodes: one per point, or per group of points through the thickness of a 2D mesh.
    const LabelList group = thicknessGroups(mesh);
    s.pointNode.assign(mesh.nPoints(), -1);
    Label nNodes = 0;
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        s.pointNode[p] = group[p] == p ? nNodes++ : s.pointNode[group[p]];
    }
    s.nodeRole.assign(nNodes, PointMotionRole::Free);
    std::vector<VectorList> nodeNormals(nNodes);
    s.nodeMovingIndex.assign(nNodes, -1);
    for (Label p = 0; p < mesh.nPoints(); ++p) {
        const Label node = s.pointNode[p];
        s.nodeRole[node] = std::max(s.nodeRole[node], boundary.role[p]);
        for (const Vec3& n : boundary.slipNormals[p]) addConstraintNormal(nodeNormals[node], n);
        if (boundary.role[p] == PointMotionRole::Moving && s.nodeMovingIndex[node] < 0) {
            s.nodeMovingIndex[node] = static_cast<Label>(s.movingNodePoint.size());
            s.movingNodePoint.push_back(p);
        }
    }
    s.nodeDofStart.assign(nNodes, 0);
    s.nodeDofCount.assign(nNodes, 0);
    s.nodeBasis.assign(nNodes, Tensor3::Identity());
    for (Label node = 0; node < nNodes; ++node) {
        if (s.nodeRole[node] == PointMotionRole::Slip && nodeNormals[node].size() == 3) {
            s.nodeRole[node] = PointMotionRole::Fixed;
        }
        int k = 0;
        if (s.nodeRole[node] == PointMotionRole::Free) {
            k = 3;
        } else if (s.nodeRole[node] == PointMotionRole::Slip) {
            const auto basis = tangentBasis(nodeNormals[node]);
            k = static_cast<int>(basis.cols());
            s.nodeBasis[node].setZero();
            s.nodeBasis[node].leftCols(k) = basis;
        }
        s.nodeDofStart[node] = s.nUnknowns;
        s.nodeDofCount[node] = k;
        s.nUnknowns += k;
    }

    // Edge weights of eq. 14's edge-graph discretisation, node to node.
    std::vector<Triplet> weightEntries;
    std::vector<std::pair<Label, Label>> edges;
    const auto& cellFaces = mesh.cellFaces();
    for (Label c = 0; c < mesh.nCells(); ++c) {
        edges.clear();
        for (Label f : cellFaces[c]) {
            const PolyMesh::FaceRef face = mesh.faces()[f];
            for (std::size_t i = 0; i < face.size(); ++i) {
                const Label a = face[i], b = face[(i + 1) % face.size()];
                edges.emplace_back(std::min(a, b), std::max(a, b));
            }
        }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
        const Scalar cellWeight =
            cellDiffusivity[c] * mesh.cellVolumes()[c] * 3.0 / static_cast<Scalar>(edges.size());
        for (const auto& [a, b] : edges) {
            const Label na = s.pointNode[a], nb = s.pointNode[b];
            if (na == nb) continue;
            const Scalar w =
                cellWeight / (s.referencePoints[b] - s.referencePoints[a]).squaredNorm();
            weightEntries.emplace_back(na, nb, w);
            weightEntries.emplace_back(nb, na, w);
        }
    }
    SparseMatrix weights(nNodes, nNodes);
    weights.setFromTriplets(weightEntries.begin(), weightEntries.end());
    weightEntries.clear();
    weightEntries.shrink_to_fit();

    // A = T_i^T (L (x) I_3) T_j over the unknowns, B the part coupling them to the moving
    // nodes' prescribed displacements (fixed nodes add only to the diagonal).
    std::vector<Triplet> a, b;
    a.reserve(static_cast<std::size_t>(3 * weights.nonZeros() + s.nUnknowns));
    for (Label i = 0; i < nNodes; ++i) {
        const int ki = s.nodeDofCount[i];
        if (ki == 0) continue;
        // Columns beyond ki (and kj) of the bases are not used, so the fixed-size products
        // below are only read in their leading ki x kj corner.
        const Tensor3 TiT = s.nodeBasis[i].transpose();
        const Label ri = s.nodeDofStart[i];
        Scalar diagonal = 0;
        for (SparseMatrix::InnerIterator it(weights, i); it; ++it) {
            const auto j = static_cast<Label>(it.row());
            const Scalar w = it.value();
            diagonal += w;
            const int kj = s.nodeDofCount[j];
            if (kj > 0) {
                const Tensor3 block = -w * TiT * s.nodeBasis[j];
                for (int r = 0; r < ki; ++r) {
                    for (int q = 0; q < kj; ++q) {
                        if (block(r, q) != 0) {
                            a.emplace_back(ri + r, s.nodeDofStart[j] + q, block(r, q));
                        }
                    }
                }
            } else if (s.nodeMovingIndex[j] >= 0) {
                const Tensor3 block = w * TiT;
                for (int r = 0; r < ki; ++r) {
                    for (int q = 0; q < 3; ++q) {
                        if (block(r, q) != 0) {
                            b.emplace_back(ri + r, 3 * s.nodeMovingIndex[j] + q, block(r, q));
                        }
                    }
                }
            }
        }
        for (int r = 0; r < ki; ++r) a.emplace_back(ri + r, ri + r, diagonal);
    }
    s.matrix.resize(s.nUnknowns, s.nUnknowns);
    s.matrix.setFromTriplets(a.begin(), a.end());
    s.coupling.resize(s.nUnknowns, 3 * static_cast<Label>(s.movingNodePoint.size()));
    s.coupling.setFromTriplets(b.begin(), b.end());

    if (s.nUnknowns > 0) {
        // Both triangles, row by row (a symmetric matrix's columns are its rows).
        const SparseMatrix full = SparseMatrix(s.matrix.selfadjointView<Eigen::Lower>());
        s.csr.n = s.nUnknowns;
        s.csr.diagonal.assign(s.nUnknowns, 0.0);
        s.csr.rowStart.assign(s.nUnknowns + 1, 0);
        for (Label i = 0; i < s.nUnknowns; ++i) {
            for (SparseMatrix::InnerIterator it(full, i); it; ++it) {
                if (it.row() == i) {
                    s.csr.diagonal[i] = it.value();
                } else if (it.value() != 0) {
                    s.csr.column.push_back(static_cast<Label>(it.row()));
                    s.csr.value.push_back(it.value());
                }
            }
            s.csr.rowStart[i + 1] = static_cast<Label>(s.csr.column.size());
        }
        // Relative reduction of the residual from the zero start; the report gives the
        // 2-norm ratio |b - A x| / |b| as before.
        s.settings.method = "PCG";
        s.settings.preconditioner = "GAMG";
        s.settings.tolerance = 0.0;
        s.settings.relTol = tolerance;
        s.settings.maxIterations = maxIterations;
        solveBasis(s);
    }
}

void PointDisplacementLaplacian::solveBasis(System& s)
{
    // The solution of A u = B d_moving for prescribed moving-node displacements (3 per
    // node); throws std::runtime_error naming the residual if CG does not converge.
    const auto solveFor = [&s](const Eigen::VectorXd& moving, int& iterations,
                               Scalar& relativeResidual) -> Eigen::VectorXd {
        const Eigen::VectorXd rhs = s.coupling * moving;
        const Scalar rhsNorm = rhs.norm();
        if (rhsNorm == 0) return Eigen::VectorXd::Zero(s.nUnknowns);
        ScalarList x(s.nUnknowns, 0.0), b(rhs.data(), rhs.data() + rhs.size()), ax;
        const SolverPerformance perf = solveLinearSystem(s.csr, x, b, s.settings);
        s.csr.multiply(x, ax);
        Scalar residual = 0;
        for (Label i = 0; i < s.nUnknowns; ++i) residual += (b[i] - ax[i]) * (b[i] - ax[i]);
        iterations += perf.iterations;
        relativeResidual = std::max(relativeResidual, std::sqrt(residual) / rhsNorm);
        if (!perf.converged) {
            std::ostringstream message;
            message << "point displacement Laplacian: the conjugate-gradient solve of "
                    << s.nUnknowns << " unknowns stopped after " << perf.iterations
                    << " iterations at the relative residual " << std::sqrt(residual) / rhsNorm
                    << " (tolerance " << s.settings.relTol
                    << "); a region without a fixed or moving boundary makes the system "
                       "singular";
            throw std::runtime_error(message.str());
        }
        return Eigen::Map<const Eigen::VectorXd>(x.data(), s.nUnknowns);
    };
    // The boundary motion of a rigid body is affine in the reference position,
    // d = M y0 + v (M = R - I), and the system is linear in it, so twelve solves made once
    // give every later pose by superposition, to the solver's tolerance, at the cost of
    // twelve vector updates. y0 is taken from the moving points' centroid to keep the
    // basis solutions of similar size.
    const std::size_t nMoving = s.movingNodePoint.size();
    Vec3 centroid = Vec3::Zero();
    for (const Label p : s.movingNodePoint) centroid += s.referencePoints[p];
    if (nMoving > 0) centroid /= static_cast<Scalar>(nMoving);
    s.basisCentre = centroid;
    Eigen::VectorXd moving(3 * static_cast<Eigen::Index>(nMoving));
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b <= 3; ++b) {  // b = 3: the translation e_a
            for (std::size_t m = 0; m < nMoving; ++m) {
                const Vec3 y = s.referencePoints[s.movingNodePoint[m]] - centroid;
                Vec3 d = Vec3::Zero();
                d[a] = b < 3 ? y[b] : 1.0;
                moving.segment<3>(3 * static_cast<Eigen::Index>(m)) = d;
            }
            s.basis[static_cast<std::size_t>(b < 3 ? 3 * a + b : 9 + a)] =
                solveFor(moving, s.basisIterations, s.basisResidual);
        }
    }
}

PointDisplacementLaplacian::~PointDisplacementLaplacian() = default;

Label PointDisplacementLaplacian::nUnknowns() const
{
    return system_->nUnknowns;
}

VectorList PointDisplacementLaplacian::displacements(const BodyPose& pose,
                                                     DisplacementSolveReport& report) const
{
    const System& s = *system_;
    // d = (R - I)(x_ref - c_ref) + (c - c_ref) = M y0 + v with y0 = x_ref - basisCentre.
    const Tensor3 M = pose.rotation - Tensor3::Identity();
    const Vec3 v = M * (s.basisCentre - pose.referenceCentre) + (pose.centre - pose.referenceCentre);
    Eigen::VectorXd unknowns = Eigen::VectorXd::Zero(s.nUnknowns);
    report = {};
    if (s.nUnknowns > 0) {
        for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) {
                if (M(i, j) != 0) unknowns += M(i, j) * s.basis[static_cast<std::size_t>(3 * i + j)];
            }
            if (v[i] != 0) unknowns += v[i] * s.basis[static_cast<std::size_t>(9 + i)];
        }
        if (!M.isZero(0) || !v.isZero(0)) {  // the start pose combines nothing
            report.iterations = s.basisIterations;
            report.relativeResidual = s.basisResidual;
        }
    }

    const auto nPoints = s.referencePoints.size();
    VectorList d(nPoints, Vec3::Zero());
    for (std::size_t p = 0; p < nPoints; ++p) {
        const Label node = s.pointNode[p];
        if (s.pointRole[p] == PointMotionRole::Moving) {
            d[p] = pose.displacement(s.referencePoints[p]);
        } else if (s.nodeDofCount[node] > 0) {
            const int k = s.nodeDofCount[node];
            d[p] = s.nodeBasis[node].leftCols(k) * unknowns.segment(s.nodeDofStart[node], k);
        }
    }
    return d;
}

}  // namespace keelson
