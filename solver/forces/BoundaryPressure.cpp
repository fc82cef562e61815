#include "solver/forces/BoundaryPressure.h"

#include "solver/forces/PatchSelection.h"

namespace keelson {

ScalarList boundaryStaticPressure(const PolyMesh& mesh, std::span<const Scalar> pRghBoundary,
                                  std::span<const Scalar> densityBoundary, const Vec3& gravity)
{
    const Label nBoundary = mesh.nBoundaryFacesWithValues();
    checkListSize(pRghBoundary.size(), nBoundary, "boundaryStaticPressure", "the boundary p_rgh",
                  "boundary face");
    checkListSize(densityBoundary.size(), nBoundary, "boundaryStaticPressure",
                  "the boundary density", "boundary face");
    ScalarList p(static_cast<std::size_t>(nBoundary));
    for (Label b = 0; b < nBoundary; ++b) {
        const Vec3& x = mesh.faceCentres()[mesh.nInternalFaces() + b];
        p[b] = pRghBoundary[b] + densityBoundary[b] * gravity.dot(x);
    }
    return p;
}

}  // namespace keelson
