#include "solver/meshMotion/PointDisplacementLaplacian.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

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
    for (const PolyMesh::Face& face : mesh.faces()) {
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

    SparseMatrix matrix;    // A: couplings of the unknowns
    SparseMatrix coupling;  // B: right-hand side b = B d_moving
    Eigen::ConjugateGradient<SparseMatrix, Eigen::Lower, Eigen::DiagonalPreconditioner<Scalar>>
        solver;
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
            const PolyMesh::Face& face = mesh.faces()[f];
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
        s.solver.setTolerance(tolerance);
        s.solver.setMaxIterations(maxIterations);
        s.solver.compute(s.matrix);
        if (s.solver.info() != Eigen::Success) {
            throw std::runtime_error(
                "point displacement Laplacian: the incomplete-Cholesky "
                "factorisation of the displacement matrix failed");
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
    Eigen::VectorXd prescribed(3 * static_cast<Eigen::Index>(s.movingNodePoint.size()));
    for (std::size_t m = 0; m < s.movingNodePoint.size(); ++m) {
        prescribed.segment<3>(3 * static_cast<Eigen::Index>(m)) =
            pose.displacement(s.referencePoints[s.movingNodePoint[m]]);
    }
    Eigen::VectorXd unknowns = Eigen::VectorXd::Zero(s.nUnknowns);
    report = {};
    if (s.nUnknowns > 0) {
        const Eigen::VectorXd rhs = s.coupling * prescribed;
        // A zero right-hand side (the start pose) gives zero displacements exactly.
        unknowns = s.solver.solve(rhs);
        report.iterations = static_cast<int>(s.solver.iterations());
        report.relativeResidual = s.solver.error();
        if (s.solver.info() != Eigen::Success) {
            std::ostringstream message;
            message << "point displacement Laplacian: the conjugate-gradient solve of "
                    << s.nUnknowns << " unknowns stopped after " << report.iterations
                    << " iterations at the relative residual " << report.relativeResidual
                    << " (tolerance " << s.solver.tolerance()
                    << "); a region without a fixed or moving boundary makes the system "
                       "singular";
            throw std::runtime_error(message.str());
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
