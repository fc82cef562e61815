#include "solver/meshMotion/MotionBoundary.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace keelson {

namespace {

std::string patchNames(const PolyMesh& mesh)
{
    std::string names;
    for (const Patch& patch : mesh.patches()) {
        names += (names.empty() ? "'" : ", '") + patch.name + "'";
    }
    return names;
}

LabelList patchIndices(const PolyMesh& mesh, const std::vector<std::string>& names,
                       const char* listName)
{
    LabelList indices;
    for (const std::string& name : names) {
        const Label index = mesh.findPatch(name);
        if (index < 0) {
            throw std::invalid_argument("mesh motion: " + std::string(listName) + " patch '" +
                                        name + "' is not a patch of the mesh; its patches are " +
                                        patchNames(mesh));
        }
        if (std::find(indices.begin(), indices.end(), index) == indices.end()) {
            indices.push_back(index);
        }
    }
    return indices;
}

bool contains(const LabelList& list, Label value)
{
    return std::find(list.begin(), list.end(), value) != list.end();
}

}  // namespace

void addConstraintNormal(VectorList& normals, const Vec3& normal)
{
    const Scalar length = normal.norm();
    if (!(length > 0) || normals.size() >= 3) return;
    Vec3 residual = normal / length;
    for (const Vec3& n : normals) residual -= n.dot(residual) * n;
    const Scalar residualLength = residual.norm();
    if (residualLength > 0.1) normals.push_back(residual / residualLength);
}

Eigen::Matrix<Scalar, 3, Eigen::Dynamic> tangentBasis(const VectorList& normals)
{
    const auto k = static_cast<Eigen::Index>(3 - normals.size());
    Eigen::Matrix<Scalar, 3, Eigen::Dynamic> basis(3, k);
    if (k == 3) {
        basis.setIdentity();
    } else if (k == 2) {
        const Vec3& n = normals[0];
        // The coordinate axis least aligned with n gives a well-conditioned first tangent.
        Eigen::Index axis = 0;
        n.cwiseAbs().minCoeff(&axis);
        const Vec3 t1 = n.cross(Vec3::Unit(axis)).normalized();
        basis.col(0) = t1;
        basis.col(1) = n.cross(t1);
    } else if (k == 1) {
        basis.col(0) = normals[0].cross(normals[1]).normalized();
    }
    return basis;
}

Vec3 MotionBoundary::projectOntoSlipPlanes(Label point, const Vec3& d) const
{
    Vec3 projected = d;
    for (const Vec3& n : slipNormals[point]) projected -= n.dot(projected) * n;
    return projected;
}

MotionBoundary classifyMotionBoundary(const PolyMesh& mesh, const MeshMotionSettings& settings)
{
    MotionBoundary boundary;
    boundary.movingPatches = patchIndices(mesh, settings.movingPatches, "moving");
    const LabelList namedSlip = patchIndices(mesh, settings.slipPatches, "slip");
    if (boundary.movingPatches.empty()) {
        throw std::invalid_argument(
            "mesh motion: no moving patch is given; the mesh's patches "
            "are " +
            patchNames(mesh));
    }
    for (Label p : namedSlip) {
        if (contains(boundary.movingPatches, p)) {
            throw std::invalid_argument("mesh motion: patch '" + mesh.patches()[p].name +
                                        "' is named both moving and slip");
        }
    }
    for (Label p = 0; p < static_cast<Label>(mesh.patches().size()); ++p) {
        if (contains(boundary.movingPatches, p)) continue;
        const PatchType type = mesh.patches()[p].type;
        const bool slip =
            contains(namedSlip, p) || type == PatchType::Empty || type == PatchType::Wedge;
        (slip ? boundary.slipPatches : boundary.fixedPatches).push_back(p);
    }

    const auto nPoints = static_cast<std::size_t>(mesh.nPoints());
    boundary.role.assign(nPoints, PointMotionRole::Free);
    boundary.slipNormals.assign(nPoints, {});
    auto raise = [&](Label point, PointMotionRole role) {
        if (role > boundary.role[point]) boundary.role[point] = role;
    };
    for (Label p : boundary.movingPatches) {
        const Patch& patch = mesh.patches()[p];
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            for (Label point : mesh.faces()[f]) raise(point, PointMotionRole::Moving);
        }
    }
    for (Label p : boundary.fixedPatches) {
        const Patch& patch = mesh.patches()[p];
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            for (Label point : mesh.faces()[f]) raise(point, PointMotionRole::Fixed);
        }
    }
    for (Label p : boundary.slipPatches) {
        const Patch& patch = mesh.patches()[p];
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            for (Label point : mesh.faces()[f]) {
                raise(point, PointMotionRole::Slip);
                if (boundary.role[point] == PointMotionRole::Slip) {
                    addConstraintNormal(boundary.slipNormals[point], mesh.faceAreas()[f]);
                }
            }
        }
    }
    // The two sides of a wedge meet on its axis at the wedge angle, a few degrees, which
    // the tolerance of addConstraintNormal would take for one plane: an axis point keeps
    // both side normals (exactly orthonormalised), so it can only slide along the axis.
    std::vector<Vec3> firstWedgeNormal(nPoints, Vec3::Zero());
    std::vector<char> onBothSides(nPoints, 0);
    for (Label p : boundary.slipPatches) {
        const Patch& patch = mesh.patches()[p];
        if (patch.type != PatchType::Wedge) continue;
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            const Vec3 n = mesh.faceAreas()[f].normalized();
            for (Label point : mesh.faces()[f]) {
                if (boundary.role[point] != PointMotionRole::Slip) continue;
                Vec3& first = firstWedgeNormal[point];
                if (first.isZero()) {
                    first = n;
                    continue;
                }
                const Vec3 across = n - n.dot(first) * first;
                if (!onBothSides[point] && across.norm() > 1e-3) {  // the other side
                    onBothSides[point] = 1;
                    VectorList normals{first, across.normalized()};
                    for (const Vec3& other : boundary.slipNormals[point]) {
                        addConstraintNormal(normals, other);
                    }
                    boundary.slipNormals[point] = normals;
                }
            }
        }
    }
    for (std::size_t point = 0; point < nPoints; ++point) {
        if (boundary.role[point] != PointMotionRole::Slip) {
            boundary.slipNormals[point].clear();
        } else if (boundary.slipNormals[point].size() == 3) {
            // Three independent planes leave no direction to slide in.
            boundary.role[point] = PointMotionRole::Fixed;
            boundary.slipNormals[point].clear();
        }
    }
    return boundary;
}

}  // namespace keelson
