#include "solver/mesh/BodyInTankMesh.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "solver/mesh/BodyInTankBlocks.h"

namespace keelson {

namespace {

constexpr const char* axisNames = "xyz";
constexpr const char* wallNames[6] = {"x-min", "x-max", "y-min", "y-max", "z-min", "z-max"};

class SettingsCheck {
public:
    explicit SettingsCheck(std::string what) : what_(std::move(what)) {}

    [[noreturn]] void fail(const std::string& parameter, const std::string& reason) const
    {
        throw std::invalid_argument(what_ + ": " + parameter + " " + reason);
    }

    void positive(const std::string& parameter, Scalar value) const
    {
        // isfinite first: an ordered comparison with NaN raises FE_INVALID.
        if (!std::isfinite(value) || !(value > 0)) {
            std::ostringstream s;
            s << "must be positive and finite, got " << value;
            fail(parameter, s.str());
        }
    }

    void atLeastOne(const std::string& parameter, Label value) const
    {
        if (value < 1) fail(parameter, "must be at least 1, got " + std::to_string(value));
    }

    void atLeast(const std::string& parameter, Scalar value, Scalar minimum) const
    {
        if (!std::isfinite(value) || value < minimum) {
            std::ostringstream s;
            s << "must be finite and at least " << minimum << ", got " << value;
            fail(parameter, s.str());
        }
    }

    void finite(const std::string& parameter, Scalar value) const
    {
        if (!std::isfinite(value)) fail(parameter, "must be finite");
    }

    // The box [centre - h, centre + h] on `axis` inside the tank range [low, high].
    void boxInside(const std::string& box, int axis, Scalar centre, Scalar h, Scalar low,
                   Scalar high) const
    {
        const std::string a(1, axisNames[axis]);
        finite("tankMin." + a, low);
        finite("tankMax." + a, high);
        finite("centre." + a, centre);
        if (centre - h < low || centre + h > high) {
            std::ostringstream s;
            s << "must lie inside the tank: the " << box << " spans [" << centre - h << ", "
              << centre + h << "] in " << a << ", the tank [" << low << ", " << high << "]";
            fail("the " + box + " (centre, " + box + "HalfWidth)", s.str());
        }
    }

    // Patch names: non-empty, one type per name, and the body, symmetry and empty patch
    // names are not used by the walls.
    void patches(const std::string& bodyName, const std::vector<TankWall>& walls,
                 const std::vector<std::string>& reserved) const
    {
        if (bodyName.empty()) fail("bodyPatchName", "must not be empty");
        for (const std::string& name : reserved) {
            if (name == bodyName) fail("bodyPatchName", "\"" + bodyName + "\" is reserved");
        }
        for (std::size_t w = 0; w < walls.size(); ++w) {
            const std::string parameter = std::string("walls[") + wallNames[w] + "].patchName";
            const std::string& name = walls[w].patchName;
            if (name.empty()) fail(parameter, "must not be empty");
            if (name == bodyName) fail(parameter, "\"" + name + "\" is the body's patch");
            for (const std::string& r : reserved) {
                if (name == r) fail(parameter, "\"" + name + "\" is reserved");
            }
            const PatchType type = walls[w].patchType;
            if (type == PatchType::Empty || type == PatchType::Wedge) {
                fail(std::string("walls[") + wallNames[w] + "].patchType",
                     std::string("must be wall, patch or symmetry, got ") + toString(type));
            }
            for (std::size_t v = 0; v < w; ++v) {
                if (walls[v].patchName == name && walls[v].patchType != type) {
                    fail(parameter, "\"" + name + "\" is also the " + wallNames[v] +
                                        " wall's patch, with another type");
                }
            }
        }
    }

    // A wall's layer needs cells unless the wall is flush with the box.
    void wall(int side, const TankWall& wall, Scalar gap) const
    {
        if (gap <= 0) return;
        const std::string w = std::string("walls[") + wallNames[side] + "]";
        atLeastOne(w + ".cells", wall.cells);
        positive(w + ".expansion", wall.expansion);
    }

private:
    std::string what_;
};

std::vector<std::string> reservedNames(int nBodyAxes)
{
    std::vector<std::string> names;
    for (int a = 0; a < nBodyAxes; ++a) names.push_back(bodyInTank::symmetryPatchName(a));
    if (nBodyAxes == 2) names.push_back(bodyInTank::Layout{}.emptyPatchName);
    return names;
}

}  // namespace

void validateCylinderInTankSettings(const CylinderInTankSettings& s)
{
    const SettingsCheck check("cylinder-in-tank mesh");
    check.positive("radius", s.radius);
    check.positive("squareHalfWidth", s.squareHalfWidth);
    if (!(s.squareHalfWidth > s.radius)) {
        check.fail("squareHalfWidth", "must exceed the radius " + std::to_string(s.radius));
    }
    check.positive("thickness", s.thickness);
    for (int a = 0; a < 2; ++a) {
        check.boxInside("square", a, s.centre[a], s.squareHalfWidth, s.tankMin[a], s.tankMax[a]);
    }
    check.atLeastOne("nTheta", s.nTheta);
    if (s.nTheta % 8 != 0) {
        check.fail("nTheta", "must be a multiple of 8 (two blocks per side of the square), got " +
                                 std::to_string(s.nTheta));
    }
    check.atLeastOne("nRadial", s.nRadial);
    check.positive("radialExpansion", s.radialExpansion);
    check.atLeast("shellRounding", s.shellRounding, 1.0);
    for (int side = 0; side < 4; ++side) {
        const int a = side / 2;
        if (side == TankWall::XMin && s.halfDomain) continue;
        const Scalar gap = side % 2 == 0 ? s.centre[a] - s.squareHalfWidth - s.tankMin[a]
                                         : s.tankMax[a] - s.centre[a] - s.squareHalfWidth;
        check.wall(side, s.walls[side], gap);
    }
    std::vector<TankWall> walls(s.walls.begin(), s.walls.end());
    if (s.halfDomain) walls.erase(walls.begin());
    check.patches(s.bodyPatchName, walls, reservedNames(2));
}

void validateSphereInTankSettings(const SphereInTankSettings& s)
{
    const SettingsCheck check("sphere-in-tank mesh");
    check.positive("radius", s.radius);
    check.positive("cubeHalfWidth", s.cubeHalfWidth);
    if (!(s.cubeHalfWidth > s.radius)) {
        check.fail("cubeHalfWidth", "must exceed the radius " + std::to_string(s.radius));
    }
    for (int a = 0; a < 3; ++a) {
        check.boxInside("cube", a, s.centre[a], s.cubeHalfWidth, s.tankMin[a], s.tankMax[a]);
    }
    check.atLeastOne("nTangential", s.nTangential);
    if (s.nTangential % 2 != 0) {
        check.fail("nTangential", "must be even (each cube face is split in four blocks), got " +
                                      std::to_string(s.nTangential));
    }
    check.atLeastOne("nRadial", s.nRadial);
    check.positive("radialExpansion", s.radialExpansion);
    check.atLeast("shellRounding", s.shellRounding, 1.0);
    using Domain = SphereInTankSettings::Domain;
    const bool cutX = s.domain == Domain::Quarter;
    const bool cutY = s.domain != Domain::Full;
    std::vector<TankWall> walls;
    for (int side = 0; side < 6; ++side) {
        const int a = side / 2;
        if ((side == TankWall::XMin && cutX) || (side == TankWall::YMin && cutY)) continue;
        const Scalar gap = side % 2 == 0 ? s.centre[a] - s.cubeHalfWidth - s.tankMin[a]
                                         : s.tankMax[a] - s.centre[a] - s.cubeHalfWidth;
        check.wall(side, s.walls[side], gap);
        walls.push_back(s.walls[side]);
    }
    check.patches(s.bodyPatchName, walls, reservedNames(3));
}

PolyMesh generateCylinderInTankMesh(const CylinderInTankSettings& s)
{
    validateCylinderInTankSettings(s);
    bodyInTank::Layout l;
    l.nBodyAxes = 2;
    l.centre = Vec3(s.centre.x(), s.centre.y(), 0);
    l.radius = s.radius;
    l.boxHalfWidth = s.squareHalfWidth;
    l.tankMin = Vec3(s.tankMin.x(), s.tankMin.y(), 0);
    l.tankMax = Vec3(s.tankMax.x(), s.tankMax.y(), s.thickness);
    l.halfEdgeCells = s.nTheta / 8;
    l.radialCells = s.nRadial;
    l.radialExpansion = s.radialExpansion;
    l.shellRounding = s.shellRounding;
    l.map = s.map;
    l.cut = {s.halfDomain, false, false};
    for (int side = 0; side < 4; ++side) l.walls[side] = s.walls[side];
    l.bodyPatchName = s.bodyPatchName;
    return bodyInTank::generateBodyInTankMesh(l);
}

PolyMesh generateSphereInTankMesh(const SphereInTankSettings& s)
{
    validateSphereInTankSettings(s);
    using Domain = SphereInTankSettings::Domain;
    bodyInTank::Layout l;
    l.nBodyAxes = 3;
    l.centre = s.centre;
    l.radius = s.radius;
    l.boxHalfWidth = s.cubeHalfWidth;
    l.tankMin = s.tankMin;
    l.tankMax = s.tankMax;
    l.halfEdgeCells = s.nTangential / 2;
    l.radialCells = s.nRadial;
    l.radialExpansion = s.radialExpansion;
    l.shellRounding = s.shellRounding;
    l.map = s.map;
    l.cut = {s.domain == Domain::Quarter, s.domain != Domain::Full, false};
    l.walls = s.walls;
    l.bodyPatchName = s.bodyPatchName;
    return bodyInTank::generateBodyInTankMesh(l);
}

}  // namespace keelson
