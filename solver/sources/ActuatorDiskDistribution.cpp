#include "solver/sources/ActuatorDiskDistribution.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "solver/mesh/PolyMesh.h"
#include "solver/sources/ActuatorDisk.h"
#include "solver/sources/CellLocator.h"
#include "solver/sources/GaussLegendre.h"

namespace keelson {

namespace {

// Radial rule over R_H <= r <= R_P with weights for dr (the cylindrical r comes later).
// Composite two-point Gauss in r on the inner three quarters of r*, where r* sqrt(1 - r*)
// is smooth; on the outer quarter r* = 1 - u^2, u in [0, 1/2], so the integrand becomes a
// polynomial in u and the nodes are no farther apart than in r (dr/du = 2 L u <= L).
// At least 8 + 4 panels, whatever the spacing: the error of the integrals of f_bx r and
// r f_btheta r is then below 1e-5 relative (8.1e-6 at R_H / R_P = 0.2, falling as
// spacing^4 once the spacing sets the panels).
QuadratureRule radialRule(Scalar hubRadius, Scalar tipRadius, Scalar spacing)
{
    const Scalar length = tipRadius - hubRadius;
    constexpr int nodesPerPanel = 2;
    const auto panels = [&](Scalar extent, int minimum) {
        return std::max(minimum,
                        static_cast<int>(std::ceil(extent / (nodesPerPanel * spacing))));
    };
    QuadratureRule rule = compositeGaussLegendre(panels(0.75 * length, 8), nodesPerPanel,
                                                 hubRadius, hubRadius + 0.75 * length);
    const QuadratureRule outer =
        compositeGaussLegendre(panels(0.5 * length, 4), nodesPerPanel, 0.0, 0.5);
    for (std::size_t i = outer.nodes.size(); i-- > 0;) {
        const Scalar u = outer.nodes[i];
        rule.nodes.push_back(tipRadius - length * u * u);
        rule.weights.push_back(outer.weights[i] * 2.0 * length * u);
    }
    return rule;
}

// A multiple of 4 with half-step offsets keeps the lines off the disk's own coordinate
// planes, where they would lie on the faces of a mesh aligned with the disk.
int azimuthalLines(Scalar tipRadius, Scalar spacing)
{
    const Scalar circumference = 2.0 * std::numbers::pi * tipRadius;
    return 4 * std::max(1, static_cast<int>(std::ceil(circumference / spacing / 4.0)));
}

// A unit vector normal to `axis`.
Vec3 perpendicular(const Vec3& axis)
{
    Eigen::Index smallest = 0;
    axis.cwiseAbs().minCoeff(&smallest);
    return axis.cross(Vec3::Unit(smallest)).normalized();
}

}  // namespace

VectorList ActuatorDiskDistribution::forces(Scalar thrust, Scalar torque, Label nCells) const
{
    VectorList result(static_cast<std::size_t>(nCells), Vec3::Zero());
    addForces(thrust, torque, result);
    return result;
}

void ActuatorDiskDistribution::addForces(Scalar thrust, Scalar torque,
                                         VectorList& forcePerCell) const
{
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const auto cell = static_cast<std::size_t>(cells[i]);
        if (cell >= forcePerCell.size()) {
            throw std::invalid_argument(
                "ActuatorDiskDistribution::addForces: the force list has " +
                std::to_string(forcePerCell.size()) +
                " entries but the distribution refers to cell " + std::to_string(cell) +
                "; it was built on a different mesh");
        }
        forcePerCell[cell] += thrust * forcePerThrust[i] + torque * forcePerTorque[i];
    }
}

ActuatorDiskDistribution buildActuatorDiskDistribution(const ActuatorDisk& disk,
                                                       const PolyMesh& mesh,
                                                       const DiskQuadratureSettings& settings)
{
    if (settings.linesPerCellWidth < 1 || settings.maxLines < 1) {
        throw std::invalid_argument(
            "ActuatorDisk quadrature: linesPerCellWidth and maxLines must be at least 1, got " +
            std::to_string(settings.linesPerCellWidth) + " and " +
            std::to_string(settings.maxLines));
    }
    const ActuatorDiskGeometry& g = disk.geometry();
    const Vec3 centre = disk.centre();
    const Vec3 axis = disk.axis();
    const Scalar halfThickness = 0.5 * g.thickness;

    // Axis-aligned box around the closed cylinder.
    BoundingBox region;
    for (int d = 0; d < 3; ++d) {
        const Scalar a = std::abs(axis[d]);
        const Scalar halfExtent =
            halfThickness * a + g.tipRadius * std::sqrt(std::max(0.0, 1.0 - a * a));
        region.min[d] = centre[d] - halfExtent;
        region.max[d] = centre[d] + halfExtent;
    }
    const CellLocator locator(mesh, region);

    // Cell size: the smallest cube root of the volume among the cells that may touch the
    // annulus (bounding-box centre within half a box diagonal of it).
    Scalar cellSize = std::numeric_limits<Scalar>::max();
    for (std::size_t i = 0; i < locator.cells().size(); ++i) {
        const BoundingBox& box = locator.cellBoxes()[i];
        const Vec3 d = 0.5 * (box.min + box.max) - centre;
        const Scalar halfDiagonal = 0.5 * (box.max - box.min).norm();
        const Scalar s = d.dot(axis);
        const Scalar r = (d - s * axis).norm();
        if (std::abs(s) > halfThickness + halfDiagonal || r > g.tipRadius + halfDiagonal ||
            r < g.hubRadius - halfDiagonal) {
            continue;
        }
        const Scalar volume = mesh.cellVolumes()[locator.cells()[i]];
        if (volume > 0) cellSize = std::min(cellSize, std::cbrt(volume));
    }
    ActuatorDiskDistribution result;
    if (cellSize == std::numeric_limits<Scalar>::max()) return result;  // disk off the mesh

    Scalar spacing = cellSize / settings.linesPerCellWidth;
    QuadratureRule radial = radialRule(g.hubRadius, g.tipRadius, spacing);
    int nAzimuth = azimuthalLines(g.tipRadius, spacing);
    while (radial.nodes.size() * static_cast<std::size_t>(nAzimuth) > settings.maxLines) {
        const std::size_t lines = radial.nodes.size() * static_cast<std::size_t>(nAzimuth);
        // Both directions alike; the 5 % margin ends the loop in a few passes.
        const Scalar wider = spacing * 1.05 * std::sqrt(static_cast<Scalar>(lines) /
                                                        static_cast<Scalar>(settings.maxLines));
        QuadratureRule coarser = radialRule(g.hubRadius, g.tipRadius, wider);
        const int coarserAzimuth = azimuthalLines(g.tipRadius, wider);
        if (coarser.nodes.size() * static_cast<std::size_t>(coarserAzimuth) == lines) {
            break;  // the smallest rule: 24 radial x 4 azimuthal lines
        }
        radial = std::move(coarser);
        nAzimuth = coarserAzimuth;
        spacing = wider;
    }
    result.lineSpacing = spacing;
    result.nLines = radial.nodes.size() * static_cast<std::size_t>(nAzimuth);

    const Scalar axialPerThrust = disk.axialCoefficient(1.0);
    const Scalar tangentialPerTorque = disk.tangentialCoefficient(1.0);
    const Scalar sense = disk.rotationSign();
    // The azimuthal origin is fixed in body axes, so the lines move with the body.
    const Vec3 bodyAxis = disk.geometry().axis.normalized();
    const Vec3 e1 = disk.bodyRotation() * perpendicular(bodyAxis);
    const Vec3 e2 = axis.cross(e1);
    const Scalar azimuthWeight = 2.0 * std::numbers::pi / nAzimuth;

    std::vector<Label> slot(static_cast<std::size_t>(mesh.nCells()), -1);
    std::vector<SegmentPiece> pieces;
    Scalar capturedThrust = 0;
    Scalar capturedTorque = 0;
    for (int j = 0; j < nAzimuth; ++j) {
        const Scalar theta = (j + 0.5) * azimuthWeight;
        const Vec3 radialDirection = std::cos(theta) * e1 + std::sin(theta) * e2;
        const Vec3 tangentialDirection = sense * axis.cross(radialDirection);
        for (std::size_t i = 0; i < radial.nodes.size(); ++i) {
            const Scalar r = radial.nodes[i];
            const Scalar rStar =
                std::clamp((r - g.hubRadius) / (g.tipRadius - g.hubRadius), 0.0, 1.0);
            const Scalar shape = rStar * std::sqrt(1.0 - rStar);                 // (15)-(16)
            const Scalar fx = axialPerThrust * shape;                             // per unit T
            const Scalar ftheta = tangentialPerTorque * shape * g.tipRadius / r;  // per unit Q
            // In-plane weight times the full thickness; each piece takes its share of it.
            const Scalar lineWeight = radial.weights[i] * r * azimuthWeight * g.thickness;
            const Vec3 foot = centre + r * radialDirection;
            locator.clipSegment(foot - halfThickness * axis, foot + halfThickness * axis, pieces);
            for (const SegmentPiece& piece : pieces) {
                const Scalar w = lineWeight * (piece.t1 - piece.t0);
                Label& index = slot[static_cast<std::size_t>(piece.cell)];
                if (index < 0) {
                    index = static_cast<Label>(result.cells.size());
                    result.cells.push_back(piece.cell);
                    result.forcePerThrust.push_back(Vec3::Zero());
                    result.forcePerTorque.push_back(Vec3::Zero());
                }
                result.forcePerThrust[index] -= (w * fx) * axis;
                result.forcePerTorque[index] += (w * ftheta) * tangentialDirection;
                capturedThrust += w * fx;
                capturedTorque += w * ftheta * r;
            }
        }
    }
    result.capturedThrustFraction = capturedThrust;
    result.capturedTorqueFraction = capturedTorque;
    return result;
}

}  // namespace keelson
