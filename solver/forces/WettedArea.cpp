#include "solver/forces/WettedArea.h"

#include "solver/forces/PatchSelection.h"

namespace keelson {

Scalar patchArea(const PolyMesh& mesh, std::span<const Label> patches)
{
    checkPatchIndices(mesh, patches, "patchArea");
    Scalar area = 0;
    for (Label p : patches) {
        const Patch& patch = mesh.patches()[p];
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            area += mesh.faceAreaMagnitudes()[f];
        }
    }
    return area;
}

Scalar wettedArea(const PolyMesh& mesh, std::span<const Label> patches,
                  std::span<const Scalar> boundaryAlpha)
{
    checkPatchIndices(mesh, patches, "wettedArea");
    checkListSize(boundaryAlpha.size(), mesh.nBoundaryFacesWithValues(), "wettedArea",
                  "the boundary volume fraction", "boundary face");
    Scalar area = 0;
    for (Label p : patches) {
        const Patch& patch = mesh.patches()[p];
        for (Label f = patch.start; f < patch.start + patch.size; ++f) {
            area += boundaryAlpha[f - mesh.nInternalFaces()] * mesh.faceAreaMagnitudes()[f];
        }
    }
    return area;
}

}  // namespace keelson
