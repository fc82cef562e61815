#include "io/setup/InitialWaterCheck.h"

#include <algorithm>
#include <limits>
#include <sstream>

#include "solver/mesh/PolyMesh.h"

namespace keelson {

InitialWaterLevel initialWaterLevel(const PolyMesh& mesh, const ScalarList& alpha,
                                    const Vec3& gravity)
{
    const Vec3 up = -gravity.normalized();
    // Each cell's highest point along `up`, from its faces' points.
    ScalarList cellTop(mesh.nCells(), -std::numeric_limits<Scalar>::infinity());
    for (Label f = 0; f < mesh.nFaces(); ++f) {
        Scalar faceTop = -std::numeric_limits<Scalar>::infinity();
        for (const Label p : mesh.faces()[f]) faceTop = std::max(faceTop, up.dot(mesh.points()[p]));
        cellTop[mesh.owner()[f]] = std::max(cellTop[mesh.owner()[f]], faceTop);
        if (f < mesh.nInternalFaces()) {
            cellTop[mesh.neighbour()[f]] = std::max(cellTop[mesh.neighbour()[f]], faceTop);
        }
    }
    InitialWaterLevel level;
    level.top = -std::numeric_limits<Scalar>::infinity();
    for (Label c = 0; c < mesh.nCells(); ++c) {
        if (alpha[c] >= 0.5) level.top = std::max(level.top, cellTop[c]);
    }
    Scalar dry = 0, volume = 0;
    for (Label c = 0; c < mesh.nCells(); ++c) {
        if (cellTop[c] > level.top) continue;
        dry += (1 - alpha[c]) * mesh.cellVolumes()[c];
        volume += mesh.cellVolumes()[c];
    }
    level.dryFraction = volume > 0 ? dry / volume : 0;
    return level;
}

std::optional<std::string> unlevelInitialWaterWarning(const PolyMesh& mesh,
                                                      const ScalarList& alpha,
                                                      const Vec3& gravity)
{
    const InitialWaterLevel level = initialWaterLevel(mesh, alpha, gravity);
    if (!(level.dryFraction > 0.01)) return std::nullopt;
    std::ostringstream s;
    s.precision(3);
    s << "warning: /initialConditions: the initial water is not level: "
      << 100 * level.dryFraction << " % of the volume below its top (" << level.top
      << " m up) is dry, so it will not start at rest as hydrostaticPressure assumes; if the "
         "tank should be full, make the alpha regions cover it";
    return s.str();
}

}  // namespace keelson
