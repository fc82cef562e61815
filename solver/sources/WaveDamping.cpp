#include "solver/sources/WaveDamping.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "solver/mesh/CellFaceGather.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

void checkDampingZone(const DampingZone& zone, const std::string& name)
{
    auto fail = [&](const std::string& field, const std::string& why) {
        throw std::invalid_argument("damping zone " + name + ": " + field + " " + why);
    };
    if (!(zone.direction.norm() > 0) || !zone.direction.allFinite()) {
        fail("direction", "must be a non-zero finite vector");
    }
    if (!zone.origin.allFinite()) fail("origin", "must be finite");
    if (!std::isfinite(zone.start) || !std::isfinite(zone.end) || !(zone.end > zone.start)) {
        std::ostringstream s;
        s << "must lie beyond start (" << zone.start << " m), got " << zone.end << " m";
        fail("end", s.str());
    }
    if (zone.distance == DampingDistance::Radial && zone.start < 0) {
        fail("start", "is a distance from the axis and cannot be negative");
    }
    if (!std::isfinite(zone.rate) || zone.rate < 0) fail("rate", "must be finite and >= 0 1/s");
    if (!zone.referenceVelocity.allFinite()) fail("referenceVelocity", "must be finite");
}

Scalar dampingRate(const DampingZone& zone, const Vec3& x)
{
    const Vec3 n = zone.direction.normalized();
    const Vec3 d = x - zone.origin;
    const Scalar distance = zone.distance == DampingDistance::Radial ? (d - n * n.dot(d)).norm()
                                                                     : n.dot(d);
    const Scalar s = std::clamp((distance - zone.start) / (zone.end - zone.start), 0.0, 1.0);
    return zone.rate * 0.5 * (1.0 - std::cos(std::numbers::pi * s));
}

DampingCoefficients dampingCoefficients(const PolyMesh& mesh,
                                        const std::vector<DampingZone>& zones)
{
    DampingCoefficients k;
    if (zones.empty()) return k;
    k.implicitRate.assign(mesh.nCells(), 0.0);
    k.explicitVelocityRate.assign(mesh.nCells(), Vec3::Zero());
    parallelFor(mesh.nCells(), [&](Label c) {
        for (const DampingZone& zone : zones) {
            const Scalar lambda = dampingRate(zone, mesh.cellCentres()[c]);
            k.implicitRate[c] += lambda;
            k.explicitVelocityRate[c] += lambda * zone.referenceVelocity;
        }
    });
    return k;
}

}  // namespace keelson
