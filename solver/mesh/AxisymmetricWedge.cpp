#include "solver/mesh/AxisymmetricWedge.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "solver/mesh/MeshCheck.h"

namespace keelson {

namespace {

[[noreturn]] void fail(const std::string& what)
{
    throw std::invalid_argument("axisymmetric wedge: " + what);
}

void validate(const PolyMesh& meridian, const WedgeSettings& s)
{
    if (!(s.angleDegrees > 0 && s.angleDegrees <= 45)) {
        std::ostringstream m;
        m << "angleDegrees must lie in (0, 45], got " << s.angleDegrees
          << " (the wedge conditions find the centre plane from the sides' normals)";
        fail(m.str());
    }
    const auto isAxis = [](int a) { return a >= 0 && a <= 2; };
    if (!isAxis(s.radialAxis) || !isAxis(s.axialAxis) || s.radialAxis == s.axialAxis) {
        fail("radialAxis and axialAxis must be two different coordinates of 0, 1, 2, got " +
             std::to_string(s.radialAxis) + " and " + std::to_string(s.axialAxis));
    }
    if (s.frontPatchName.empty() || s.backPatchName.empty()) fail("patch names must not be empty");
    if (s.frontPatchName == s.backPatchName) {
        fail("front and back patches need different names, both are '" + s.frontPatchName + "'");
    }
    const int emptyAxis = 3 - s.radialAxis - s.axialAxis;
    if (meridian.nSolvedDimensions() != 2 || meridian.solutionDirections()[emptyAxis] != 0) {
        fail(std::string("the meridian mesh must be 2D (one cell thick, empty front and back) "
                         "with its empty direction along ") +
             "xyz"[emptyAxis] + "; it solves " + std::to_string(meridian.nSolvedDimensions()) +
             " dimensions");
    }
    for (const Patch& patch : meridian.patches()) {
        if (patch.name == s.frontPatchName || patch.name == s.backPatchName) {
            if (patch.type != PatchType::Empty) {
                fail("the meridian mesh already has a patch '" + patch.name +
                     "'; choose other names for the wedge sides");
            }
        }
    }
}

// True when (radialAxis, axialAxis, emptyAxis) is an even permutation of (0, 1, 2), i.e.
// (r, axial, thickness) is a right-handed frame.
bool evenPermutation(int radialAxis, int axialAxis)
{
    return (axialAxis - radialAxis + 3) % 3 == 1;
}

}  // namespace

PolyMesh revolveToWedge(const PolyMesh& meridian, const WedgeSettings& s)
{
    validate(meridian, s);
    const int ra = s.radialAxis, aa = s.axialAxis, ea = 3 - ra - aa;
    const VectorList& points = meridian.points();
    const Label nPoints = meridian.nPoints();

    Scalar eMin = points[0][ea], eMax = points[0][ea], rMax = 0;
    for (const Vec3& p : points) {
        eMin = std::min(eMin, p[ea]);
        eMax = std::max(eMax, p[ea]);
        rMax = std::max(rMax, std::abs(p[ra]));
    }
    const Scalar thickness = eMax - eMin;
    const Scalar layerTolerance = 1e-9 * thickness;
    const Scalar axisTolerance = 1e-9 * rMax;
    std::vector<char> upperLayer(nPoints), onAxis(nPoints);
    for (Label i = 0; i < nPoints; ++i) {
        const Vec3& p = points[i];
        const bool lower = std::abs(p[ea] - eMin) <= layerTolerance;
        const bool upper = std::abs(p[ea] - eMax) <= layerTolerance;
        if (lower == upper) {
            std::ostringstream m;
            m << "point " << i << " at (" << p.x() << ", " << p.y() << ", " << p.z()
              << ") lies on neither side of the mesh's thickness " << eMin << " .. " << eMax;
            fail(m.str());
        }
        if (p[ra] < -axisTolerance) {
            std::ostringstream m;
            m << "point " << i << " has r = " << p[ra] << " < 0 ('" << "xyz"[ra]
              << "' is the radius; the meridian mesh must lie at r >= 0)";
            fail(m.str());
        }
        upperLayer[i] = upper;
        onAxis[i] = std::abs(p[ra]) <= axisTolerance;
    }

    // An axis point of the upper layer merges into its partner of the lower layer: the
    // other end of its edge across the thickness.
    LabelList partner(nPoints, -1);
    for (Label f = 0; f < meridian.nFaces(); ++f) {
        const PolyMesh::FaceRef face = meridian.faces()[f];
        for (std::size_t k = 0; k < face.size(); ++k) {
            const Label a = face[k], b = face[(k + 1) % face.size()];
            if (onAxis[a] && onAxis[b] && upperLayer[a] != upperLayer[b]) {
                partner[upperLayer[a] ? a : b] = upperLayer[a] ? b : a;
            }
        }
    }
    // Orientation: the map (r, axial, e) -> (r cos θ, r sin θ, axial) has the Jacobian
    // columns e_r, e_z, r θ'(e) e_θ, and det(e_r, e_z, e_θ) = −1; θ must therefore fall
    // with e when (r, axial, e) is right-handed, and rise otherwise.
    const Scalar half = 0.5 * s.angleDegrees * std::numbers::pi / 180.0;
    const Scalar lowerAngle = evenPermutation(ra, aa) ? half : -half;
    LabelList newLabel(nPoints, -1);
    VectorList newPoints;
    newPoints.reserve(nPoints);
    for (Label i = 0; i < nPoints; ++i) {
        if (onAxis[i] && upperLayer[i] && partner[i] >= 0) continue;
        newLabel[i] = static_cast<Label>(newPoints.size());
        const Scalar r = onAxis[i] ? 0.0 : points[i][ra];
        const Scalar theta = upperLayer[i] ? -lowerAngle : lowerAngle;
        newPoints.emplace_back(r * std::cos(theta), r * std::sin(theta), points[i][aa]);
    }
    for (Label i = 0; i < nPoints; ++i) {
        if (newLabel[i] < 0) newLabel[i] = newLabel[partner[i]];
    }

    // Faces with the merged points, consecutive repeats removed; fewer than 3 left means
    // the face lay on the axis.
    const auto mapFace = [&](PolyMesh::FaceRef face) {
        PolyMesh::Face mapped;
        for (Label p : face) {
            const Label q = newLabel[p];
            if (mapped.empty() || mapped.back() != q) mapped.push_back(q);
        }
        while (mapped.size() > 1 && mapped.front() == mapped.back()) mapped.pop_back();
        return mapped;
    };

    std::vector<PolyMesh::Face> faces;
    LabelList owner, neighbour;
    faces.reserve(meridian.nFaces());
    for (Label f = 0; f < meridian.nInternalFaces(); ++f) {
        PolyMesh::Face face = mapFace(meridian.faces()[f]);
        if (face.size() < 3) {
            const Vec3& c = meridian.faceCentres()[f];
            std::ostringstream m;
            m << "internal face " << f << " at (" << c.x() << ", " << c.y() << ", " << c.z()
              << ") lies on the axis r = 0; the meridian mesh must end at the axis";
            fail(m.str());
        }
        faces.push_back(std::move(face));
        owner.push_back(meridian.owner()[f]);
        neighbour.push_back(meridian.neighbour()[f]);
    }

    std::vector<Patch> patches;
    bool sidesAdded = false;
    const auto addFace = [&](Label f, PolyMesh::Face face) {
        faces.push_back(std::move(face));
        owner.push_back(meridian.owner()[f]);
    };
    for (const Patch& patch : meridian.patches()) {
        const Label start = static_cast<Label>(faces.size());
        if (patch.type == PatchType::Empty) {
            if (sidesAdded) continue;  // every empty face went to the sides already
            sidesAdded = true;
            // The front (θ = +angle/2) is the layer whose angle is positive.
            for (const bool front : {true, false}) {
                const Label sideStart = static_cast<Label>(faces.size());
                for (const Patch& empty : meridian.patches()) {
                    if (empty.type != PatchType::Empty) continue;
                    for (Label f = empty.start; f < empty.start + empty.size; ++f) {
                        const bool upper = upperLayer[meridian.faces()[f][0]];
                        const bool positive = (upper ? -lowerAngle : lowerAngle) > 0;
                        if (positive == front) addFace(f, mapFace(meridian.faces()[f]));
                    }
                }
                patches.push_back({front ? s.frontPatchName : s.backPatchName, PatchType::Wedge,
                                   sideStart, static_cast<Label>(faces.size()) - sideStart});
            }
            continue;
        }
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            PolyMesh::Face face = mapFace(meridian.faces()[f]);
            if (face.size() >= 3) addFace(f, std::move(face));
        }
        const Label size = static_cast<Label>(faces.size()) - start;
        if (size > 0) patches.push_back({patch.name, patch.type, start, size});
    }

    PolyMesh wedge(std::move(newPoints), std::move(faces), std::move(owner), std::move(neighbour),
                   std::move(patches));
    requireValidMesh(wedge, "axisymmetric wedge mesh");
    return wedge;
}

}  // namespace keelson
