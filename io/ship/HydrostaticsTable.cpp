#include "io/ship/HydrostaticsTable.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <stdexcept>

namespace keelson {

namespace {
constexpr Scalar kDegree = std::numbers::pi / 180.0;
}

const std::vector<HydrostaticsColumn>& hydrostaticsColumns()
{
    using P = HydrostaticProperties;
    static const std::vector<HydrostaticsColumn> c = {
        {"draft [m]", "T [m]", [](const P& p) { return p.position.draft; }, false},
        {"trim [deg]", "", [](const P& p) { return p.position.trim / kDegree; }, false},
        {"heel [deg]", "", [](const P& p) { return p.position.heel / kDegree; }, false},
        {"volume [m^3]", "V [m^3]", [](const P& p) { return p.volume; }, false},
        {"mass [kg]", "mass [kg]", [](const P& p) { return p.displacement; }, false},
        {"LCB [m]", "LCB [m]", [](const P& p) { return p.centreOfBuoyancy.x(); }, false},
        {"TCB [m]", "", [](const P& p) { return p.centreOfBuoyancy.y(); }, false},
        {"VCB [m]", "VCB [m]", [](const P& p) { return p.centreOfBuoyancy.z(); }, false},
        {"KB [m]", "", [](const P& p) { return p.keelToBuoyancy; }, false},
        {"waterplane area [m^2]", "A_wp [m^2]", [](const P& p) { return p.waterplaneArea; },
         false},
        {"LCF [m]", "LCF [m]", [](const P& p) { return p.centreOfFlotation.x(); }, false},
        {"wetted surface [m^2]", "S [m^2]", [](const P& p) { return p.wettedSurface; }, false},
        {"L_wl [m]", "", [](const P& p) { return p.waterlineLength; }, false},
        {"B_wl [m]", "", [](const P& p) { return p.waterlineBeam; }, false},
        {"T_max [m]", "", [](const P& p) { return p.maximumDraft; }, false},
        {"midship area [m^2]", "", [](const P& p) { return p.midshipSectionArea; }, false},
        {"C_b [-]", "C_b", [](const P& p) { return p.blockCoefficient; }, false},
        {"C_p [-]", "C_p", [](const P& p) { return p.prismaticCoefficient; }, false},
        {"C_m [-]", "C_m", [](const P& p) { return p.midshipCoefficient; }, false},
        {"C_wp [-]", "C_wp", [](const P& p) { return p.waterplaneCoefficient; }, false},
        {"BM_T [m]", "BM_T [m]", [](const P& p) { return p.metacentricRadiusTransverse; }, false},
        {"BM_L [m]", "BM_L [m]", [](const P& p) { return p.metacentricRadiusLongitudinal; },
         false},
        {"KM_T [m]", "KM_T [m]", [](const P& p) { return p.keelToMetacentreTransverse; }, false},
        {"KM_L [m]", "", [](const P& p) { return p.keelToMetacentreLongitudinal; }, false},
        {"GM_T [m]", "",
         [](const P& p) { return p.metacentricHeightTransverse.value_or(NAN); }, true},
        {"GM_L [m]", "",
         [](const P& p) { return p.metacentricHeightLongitudinal.value_or(NAN); }, true},
    };
    return c;
}

Scalar tableValue(Scalar value, Scalar scale)
{
    return std::abs(value) < 1e-12 * scale ? 0.0 : value;
}

void writeHydrostaticsCsv(const std::filesystem::path& file,
                          const std::vector<HydrostaticProperties>& rows, bool withKg,
                          Scalar scale)
{
    std::ofstream out(file);
    if (!out) throw std::runtime_error(file.string() + ": cannot be written");
    bool first = true;
    for (const HydrostaticsColumn& c : hydrostaticsColumns()) {
        if (c.needsKg && !withKg) continue;
        out << (first ? "" : ",") << c.header;
        first = false;
    }
    out << '\n';
    char buffer[32];
    for (const HydrostaticProperties& row : rows) {
        first = true;
        for (const HydrostaticsColumn& c : hydrostaticsColumns()) {
            if (c.needsKg && !withKg) continue;
            std::snprintf(buffer, sizeof buffer, "%.12g", tableValue(c.value(row), scale));
            out << (first ? "" : ",") << buffer;
            first = false;
        }
        out << '\n';
    }
    if (!out.flush()) throw std::runtime_error(file.string() + ": cannot be written");
}

}  // namespace keelson
