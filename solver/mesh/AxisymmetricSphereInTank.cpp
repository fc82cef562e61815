#include "solver/mesh/AxisymmetricSphereInTank.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace keelson {

namespace {

[[noreturn]] void fail(const std::string& parameter, const std::string& reason)
{
    throw std::invalid_argument("axisymmetric sphere-in-tank mesh: " + parameter + " " + reason);
}

// The checks whose parameters have other names in the meridian section's settings.
void validate(const AxisymmetricSphereInTankSettings& s)
{
    const auto finite = [](const char* name, Scalar v) {
        if (!std::isfinite(v)) fail(name, "must be finite");
    };
    finite("radius", s.radius);
    finite("squareHalfWidth", s.squareHalfWidth);
    finite("tankRadius", s.tankRadius);
    finite("centreHeight", s.centreHeight);
    finite("tankBottom", s.tankBottom);
    finite("tankTop", s.tankTop);
    if (!(s.tankRadius >= s.squareHalfWidth)) {
        std::ostringstream m;
        m << "must be at least squareHalfWidth (" << s.squareHalfWidth << "), got "
          << s.tankRadius;
        fail("tankRadius", m.str());
    }
    if (s.centreHeight - s.squareHalfWidth < s.tankBottom ||
        s.centreHeight + s.squareHalfWidth > s.tankTop) {
        std::ostringstream m;
        m << "must lie between tankBottom and tankTop: the square about the sphere spans z = ["
          << s.centreHeight - s.squareHalfWidth << ", " << s.centreHeight + s.squareHalfWidth
          << "], the tank [" << s.tankBottom << ", " << s.tankTop << "]";
        fail("centreHeight (with squareHalfWidth)", m.str());
    }
    if (s.nTangential < 2 || s.nTangential % 2 != 0) {
        fail("nTangential", "must be even and at least 2, got " + std::to_string(s.nTangential));
    }
}

}  // namespace

CylinderInTankSettings meridianSection(const AxisymmetricSphereInTankSettings& s)
{
    using W = AxisymmetricSphereInTankSettings;
    CylinderInTankSettings c;
    c.radius = s.radius;
    c.centre = Eigen::Vector2d(0, s.centreHeight);
    c.squareHalfWidth = s.squareHalfWidth;
    c.tankMin = Eigen::Vector2d(-s.tankRadius, s.tankBottom);
    c.tankMax = Eigen::Vector2d(s.tankRadius, s.tankTop);
    // The thickness does not enter the wedge (only the layers do).
    c.thickness = s.radius;
    c.nTheta = 4 * s.nTangential;
    c.nRadial = s.nRadial;
    c.radialExpansion = s.radialExpansion;
    c.shellRounding = s.shellRounding;
    c.map = s.map;
    c.halfDomain = true;
    c.bodyPatchName = s.bodyPatchName;
    // x-min lies beyond the symmetry plane (cut away; it only has to pass the name checks).
    c.walls = {s.walls[W::Side], s.walls[W::Side], s.walls[W::Bottom], s.walls[W::Top]};
    return c;
}

PolyMesh generateAxisymmetricSphereInTankMesh(const AxisymmetricSphereInTankSettings& s)
{
    validate(s);
    WedgeSettings wedge = s.wedge;
    wedge.radialAxis = 0;  // the section's x is r, its y the height
    wedge.axialAxis = 1;
    PolyMesh section;
    try {
        section = generateCylinderInTankMesh(meridianSection(s));
    } catch (const std::invalid_argument& e) {
        // The section's parameter names: walls[x-max] is the side, y-min the bottom, y-max
        // the top, nTheta = 4 nTangential.
        throw std::invalid_argument(std::string("axisymmetric sphere-in-tank mesh, meridian "
                                                "section (walls x-max = side, y-min = bottom, "
                                                "y-max = top): ") +
                                    e.what());
    }
    return revolveToWedge(section, wedge);
}

}  // namespace keelson
