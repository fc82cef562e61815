#include "io/ship/HydrostaticsTable.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace keelson {

namespace {
constexpr Scalar kDegree = std::numbers::pi / 180.0;
}

ScalarList hydrostaticDraftRange(Scalar from, Scalar to, Scalar step, Scalar depth)
{
    if (!(step > 0.0) || !(to >= from)) {
        std::ostringstream reason;
        reason << "from " << from << " m to " << to << " m in steps of " << step
               << " m: the step must be positive and the last draft not below the first";
        throw std::invalid_argument(reason.str());
    }
    // The relative tolerance lets a range typed to the printed depth reach it.
    if (!(from > 0.0) || to > depth * (1.0 + 1e-12)) {
        std::ostringstream reason;
        reason << "the drafts must lie above the keel (> 0 m) and within the hull's depth "
               << depth << " m";
        throw std::invalid_argument(reason.str());
    }
    // The tolerance keeps the last draft when (to - from)/step is an integer up to round-off.
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > static_cast<double>(maxHydrostaticDrafts)) {
        std::ostringstream reason;
        reason << "from " << from << " m to " << to << " m in steps of " << step << " m gives "
               << count << " drafts; at most " << maxHydrostaticDrafts << " are tabulated";
        throw std::invalid_argument(reason.str());
    }
    ScalarList drafts;
    for (long k = 0; k < static_cast<long>(count); ++k) {
        drafts.push_back(std::min(from + static_cast<Scalar>(k) * step, depth));
    }
    return drafts;
}

ScalarList hydrostaticDrafts(const nlohmann::json& caseDocument, const HydrostaticHull& hull)
{
    const Scalar depth = hull.boundingBox().max.z() - hull.keelHeight();
    Scalar from = 0.1 * depth, to = depth, step = 0.1 * depth;
    try {
        if (caseDocument.is_object() && caseDocument.contains("hydrostatics") &&
            caseDocument["hydrostatics"].is_object() &&
            caseDocument["hydrostatics"].contains("drafts")) {
            const nlohmann::json& d = caseDocument["hydrostatics"]["drafts"];
            from = d.at("from").get<Scalar>();
            to = d.at("to").get<Scalar>();
            step = d.at("step").get<Scalar>();
        }
        return hydrostaticDraftRange(from, to, step, depth);
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument("/hydrostatics/drafts: expected numbers from, to and step (" +
                                    std::string(e.what()) + ")");
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("/hydrostatics/drafts: " + std::string(e.what()));
    }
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
