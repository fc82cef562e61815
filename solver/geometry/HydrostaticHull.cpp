#include "solver/geometry/HydrostaticHull.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "solver/geometry/HalfModel.h"
#include "solver/geometry/PlaneClipping.h"
#include "solver/geometry/SurfaceOrientation.h"
#include "solver/geometry/TriSurfaceTopology.h"

namespace keelson {

namespace {

std::string formatPoint(const Vec3& p)
{
    std::ostringstream out;
    out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
    return out.str();
}

std::string describeOpenSurface(const std::string& name, const TriSurface& surface,
                                const TriSurfaceTopology& topology, bool afterMirroring)
{
    std::ostringstream message;
    message << "hydrostatics of '" << name << "' need a closed surface (a volume), but "
            << (afterMirroring ? "after mirroring the half model it still has " : "it has ")
            << topology.openEdges().size() << " open edges";
    if (!topology.openEdges().empty()) {
        message << " (the first at "
                << formatPoint(topology.edgeMidpoint(surface, topology.openEdges().front())) << ")";
    }
    message << " and " << topology.nonManifoldEdges().size() << " non-manifold edges";
    if (!topology.nonManifoldEdges().empty()) {
        message << " (the first at "
                << formatPoint(topology.edgeMidpoint(surface, topology.nonManifoldEdges().front()))
                << ")";
    }
    message << ". Close the surface; a half model may be open along the centre plane y = 0 "
               "only (it is then mirrored).";
    return message.str();
}

// Green's-theorem sums over oriented segments in waterplane coordinates (s, t).
struct WaterplaneSums {
    Scalar area = 0.0;
    Scalar firstS = 0.0;
    Scalar firstT = 0.0;
    Scalar secondSS = 0.0;
    Scalar secondTT = 0.0;
    Scalar secondST = 0.0;
    Scalar minS = std::numeric_limits<Scalar>::max();
    Scalar maxS = std::numeric_limits<Scalar>::lowest();
    Scalar minT = std::numeric_limits<Scalar>::max();
    Scalar maxT = std::numeric_limits<Scalar>::lowest();

    void addSegment(Scalar s0, Scalar t0, Scalar s1, Scalar t1)
    {
        const Scalar c = s0 * t1 - s1 * t0;
        area += 0.5 * c;
        firstS += (s0 + s1) * c / 6.0;
        firstT += (t0 + t1) * c / 6.0;
        secondSS += (s0 * s0 + s0 * s1 + s1 * s1) * c / 12.0;
        secondTT += (t0 * t0 + t0 * t1 + t1 * t1) * c / 12.0;
        secondST += (s0 * t1 + 2.0 * s0 * t0 + 2.0 * s1 * t1 + s1 * t0) * c / 24.0;
        minS = std::min({minS, s0, s1});
        maxS = std::max({maxS, s0, s1});
        minT = std::min({minT, t0, t1});
        maxT = std::max({maxT, t0, t1});
    }
};

ClipPolygon trianglePolygon(const TriSurface& surface, Label t)
{
    ClipPolygon polygon;
    for (const Label p : surface.triangles()[t]) {
        polygon.add(surface.points()[p], false);
    }
    return polygon;
}

// Part of triangle t below the waterplane (n, p0); size 0 when it is dry or lies in the
// plane.
ClipPolygon wettedPart(const TriSurface& surface, Label t, const Vec3& normal, const Vec3& origin)
{
    const ClipPolygon triangle = trianglePolygon(surface, t);
    std::array<Scalar, ClipPolygon::kCapacity> distance{};
    bool anyBelow = false;
    bool allOn = true;
    for (int k = 0; k < 3; ++k) {
        distance[k] = normal.dot(triangle.points[k] - origin);
        anyBelow = anyBelow || distance[k] < 0.0;
        allOn = allOn && distance[k] == 0.0;
    }
    if (!anyBelow || allOn) {
        return {};
    }
    return clipBelowPlane(triangle, distance);
}

void requireValidPosition(const std::string& name, const FloatingPosition& position)
{
    const Scalar limit = 0.5 * std::numbers::pi;
    if (!std::isfinite(position.draft) || !std::isfinite(position.trim) ||
        !std::isfinite(position.heel) || !(std::abs(position.trim) < limit) ||
        !(std::abs(position.heel) < limit)) {
        std::ostringstream message;
        message << "hydrostatics of '" << name << "': invalid floating position (draft "
                << position.draft << " m, trim " << position.trim << " rad, heel " << position.heel
                << " rad); the draft must be finite and |trim|, |heel| below 90 degrees";
        throw std::invalid_argument(message.str());
    }
}

}  // namespace

Vec3 waterplaneNormal(Scalar trim, Scalar heel)
{
    return {-std::sin(trim), std::sin(heel) * std::cos(trim), std::cos(heel) * std::cos(trim)};
}

HydrostaticHull::HydrostaticHull(const TriSurface& surface, HydrostaticHullOptions options)
    : surface_(surface), options_(std::move(options))
{
    if (surface_.empty()) {
        throw std::invalid_argument("hydrostatics of '" + options_.name +
                                    "': the surface has no triangles");
    }
    for (const Vec3& p : surface_.points()) {
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) {
            throw std::invalid_argument("hydrostatics of '" + options_.name +
                                        "': the surface has a NaN or infinite coordinate "
                                        "(clean it with cleanSurface first)");
        }
    }
    box_ = surface_.boundingBox();
    const Scalar tolerance = options_.centrePlaneTolerance.value_or(1e-6 * box_.diagonal());
    {
        const TriSurfaceTopology topology(surface_);
        if (!topology.isClosed()) {
            if (!isCentrePlaneHalfModel(surface_, topology, tolerance)) {
                throw std::invalid_argument(
                    describeOpenSurface(options_.name, surface_, topology, false));
            }
            surface_ = mirrorHalfModel(surface_, tolerance);
            mirrored_ = true;
        }
    }
    const TriSurfaceTopology topology(surface_);
    if (!topology.isClosed()) {
        throw std::invalid_argument(describeOpenSurface(options_.name, surface_, topology, true));
    }
    if (!topology.inconsistentEdges().empty() || surface_.volume() < 0.0) {
        reoriented_ = orientOutward(surface_, topology).flippedTriangles;
    }
    box_ = surface_.boundingBox();
    keelHeight_ = options_.keelHeight.value_or(box_.min.z());
    referenceX_ = options_.referenceX.value_or(box_.centre().x());
    totalVolume_ = surface_.volume();
    if (!(totalVolume_ > 0.0)) {
        throw std::invalid_argument("hydrostatics of '" + options_.name +
                                    "': the closed surface encloses no volume");
    }
    if (!(options_.waterDensity > 0.0)) {
        throw std::invalid_argument("hydrostatics of '" + options_.name +
                                    "': the water density must be positive");
    }
}

HydrostaticProperties HydrostaticHull::evaluate(const FloatingPosition& position,
                                                std::optional<Scalar> keelToGravity) const
{
    requireValidPosition(options_.name, position);
    HydrostaticProperties h;
    h.position = position;
    const Vec3 n = waterplaneNormal(position.trim, position.heel);
    const Vec3 origin(referenceX_, 0.0, keelHeight_ + position.draft);
    const Vec3 u = (Vec3::UnitX() - n.x() * n).normalized();
    const Vec3 v = n.cross(u);
    h.waterplanePoint = origin;
    h.waterplaneNormal = n;
    h.waterplaneAxisU = u;
    h.waterplaneAxisV = v;

    Scalar sixVolume = 0.0;
    Vec3 moment = Vec3::Zero();
    Scalar wetted = 0.0;
    Scalar deepest = 0.0;
    WaterplaneSums plane;
    for (Label t = 0; t < surface_.nTriangles(); ++t) {
        const ClipPolygon part = wettedPart(surface_, t, n, origin);
        if (part.size < 3) {
            continue;
        }
        std::array<Vec3, ClipPolygon::kCapacity> q;
        for (int k = 0; k < part.size; ++k) {
            q[k] = part.points[k] - origin;
            deepest = std::min(deepest, n.dot(q[k]));
        }
        for (int k = 1; k + 1 < part.size; ++k) {
            const Scalar v6 = q[0].dot(q[k].cross(q[k + 1]));
            sixVolume += v6;
            moment += v6 * (q[0] + q[k] + q[k + 1]);
            wetted += 0.5 * (q[k] - q[0]).cross(q[k + 1] - q[0]).norm();
        }
        for (int k = 0; k < part.size; ++k) {
            const int next = (k + 1) % part.size;
            if (part.onPlane[k] && part.onPlane[next]) {
                // The waterplane polygon runs opposite to the wetted triangle's cut.
                plane.addSegment(q[next].dot(u), q[next].dot(v), q[k].dot(u), q[k].dot(v));
            }
        }
    }
    h.volume = sixVolume / 6.0;
    if (!(h.volume > 0.0)) {
        std::ostringstream message;
        message << "hydrostatics of '" << options_.name << "': nothing is submerged at draft "
                << position.draft << " m (trim " << position.trim << " rad, heel " << position.heel
                << " rad); the keel is at z = " << keelHeight_;
        throw std::domain_error(message.str());
    }
    h.displacement = options_.waterDensity * h.volume;
    h.centreOfBuoyancy = origin + moment / (4.0 * sixVolume);
    h.wettedSurface = wetted;
    h.maximumDraft = -deepest;
    h.keelToBuoyancy = h.centreOfBuoyancy.z() - keelHeight_;
    h.keelToMetacentreTransverse = h.keelToBuoyancy;
    h.keelToMetacentreLongitudinal = h.keelToBuoyancy;

    if (plane.area > 0.0) {
        const Scalar sF = plane.firstS / plane.area;
        const Scalar tF = plane.firstT / plane.area;
        h.waterplaneArea = plane.area;
        h.centreOfFlotation = origin + sF * u + tF * v;
        h.waterplaneInertiaLongitudinal = plane.secondSS - plane.area * sF * sF;
        h.waterplaneInertiaTransverse = plane.secondTT - plane.area * tF * tF;
        h.waterplaneProductOfInertia = plane.secondST - plane.area * sF * tF;
        h.metacentricRadiusTransverse = h.waterplaneInertiaTransverse / h.volume;
        h.metacentricRadiusLongitudinal = h.waterplaneInertiaLongitudinal / h.volume;
        h.keelToMetacentreTransverse += h.metacentricRadiusTransverse;
        h.keelToMetacentreLongitudinal += h.metacentricRadiusLongitudinal;
        h.waterlineLength = plane.maxS - plane.minS;
        h.waterlineBeam = plane.maxT - plane.minT;

        // Midship section x = x_M, Green's theorem about +x with its origin on the
        // waterline, where the section's waterline segments contribute nothing.
        const Vec3 sectionOrigin = origin + 0.5 * (plane.minS + plane.maxS) * u;
        h.midshipX = sectionOrigin.x();
        Scalar sectionArea = 0.0;
        for (Label t = 0; t < surface_.nTriangles(); ++t) {
            const auto& tri = surface_.triangles()[t];
            const Scalar x0 = surface_.points()[tri[0]].x();
            const Scalar x1 = surface_.points()[tri[1]].x();
            const Scalar x2 = surface_.points()[tri[2]].x();
            if (std::min({x0, x1, x2}) > h.midshipX || std::max({x0, x1, x2}) < h.midshipX) {
                continue;
            }
            const ClipPolygon part = wettedPart(surface_, t, n, origin);
            if (part.size < 3) {
                continue;
            }
            std::array<Scalar, ClipPolygon::kCapacity> e{};
            for (int k = 0; k < part.size; ++k) {
                e[k] = part.points[k].x() - h.midshipX;
            }
            const ClipPolygon aft = clipBelowPlane(part, e);
            for (int k = 0; k < aft.size; ++k) {
                const int next = (k + 1) % aft.size;
                if (aft.size >= 3 && aft.onPlane[k] && aft.onPlane[next]) {
                    const Vec3 a = aft.points[next] - sectionOrigin;
                    const Vec3 b = aft.points[k] - sectionOrigin;
                    sectionArea += 0.5 * a.cross(b).x();
                }
            }
        }
        h.midshipSectionArea = sectionArea;

        if (h.waterlineLength > 0.0 && h.waterlineBeam > 0.0 && h.maximumDraft > 0.0) {
            const Scalar box = h.waterlineLength * h.waterlineBeam;
            h.blockCoefficient = h.volume / (box * h.maximumDraft);
            h.waterplaneCoefficient = h.waterplaneArea / box;
            h.midshipCoefficient = sectionArea / (h.waterlineBeam * h.maximumDraft);
            if (sectionArea > 0.0) {
                h.prismaticCoefficient = h.volume / (sectionArea * h.waterlineLength);
            }
        }
    }
    if (keelToGravity) {
        h.metacentricHeightTransverse = h.keelToMetacentreTransverse - *keelToGravity;
        h.metacentricHeightLongitudinal = h.keelToMetacentreLongitudinal - *keelToGravity;
    }
    return h;
}

std::vector<HydrostaticProperties> HydrostaticHull::curves(
    const ScalarList& drafts, Scalar trim, Scalar heel, std::optional<Scalar> keelToGravity) const
{
    std::vector<HydrostaticProperties> table;
    table.reserve(drafts.size());
    for (const Scalar draft : drafts) {
        table.push_back(evaluate({draft, trim, heel}, keelToGravity));
    }
    return table;
}

}  // namespace keelson
