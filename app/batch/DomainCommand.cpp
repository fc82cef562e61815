#include "app/batch/DomainCommand.h"

#include <cstdio>
#include <filesystem>
#include <numbers>

#include <nlohmann/json.hpp>

#include "app/batch/BatchCommands.h"
#include "app/batch/HydrostaticsCommand.h"
#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"
#include "io/ship/DomainFromCase.h"

namespace keelson::batch {

namespace {

namespace fs = std::filesystem;
constexpr int kExitSetup = 12;

void printDomain(const HydrostaticHull& hull, const CaseDomain& d)
{
    const TowingTankDomain& t = d.domain;
    const Vec3 size = t.max - t.min;
    std::printf("hull '%s': L_pp %.6g m (x_AP %.6g m, x_FP %.6g m), beam at the waterline "
                "%.6g m, waterline z = %.6g m (draft %.6g m above the keel)\n",
                hull.options().name.c_str(), t.length, d.hull.aftPerpendicular,
                d.hull.forwardPerpendicular, d.hull.beam, d.hull.waterline,
                d.hull.waterline - hull.keelHeight());
    std::printf("speed: U %.6g m/s, Fr %.6g, Re %.6g; drift %.6g deg; inflow (%.6g, %.6g, "
                "%.6g) m/s; Kelvin wavelength %.6g m\n",
                d.speed.velocity, d.speed.froude, d.speed.reynolds,
                d.settings.driftAngle * 180.0 / std::numbers::pi, t.inflowVelocity.x(),
                t.inflowVelocity.y(), t.inflowVelocity.z(), t.wavelength);
    std::printf("box (%s domain): (%.6g, %.6g, %.6g) to (%.6g, %.6g, %.6g) m, "
                "%.6g x %.6g x %.6g m\n",
                d.settings.halfDomain ? "half" : "full", t.min.x(), t.min.y(), t.min.z(),
                t.max.x(), t.max.y(), t.max.z(), size.x(), size.y(), size.z());
    std::printf("patches:\n  %-10s %-9s %-28s %-28s %s\n", "name", "role", "U", "p_rgh",
                "alpha");
    for (const DomainPatch& p : t.patches) {
        std::printf("  %-10s %-9s %-28s %-28s %s\n", p.name.c_str(), p.role.c_str(),
                    p.U.c_str(), p.pRgh.c_str(), p.alpha.c_str());
    }
    std::printf("refinement proposals:\n");
    for (const RefinementRegion& r : t.refinements) {
        std::printf("  %-12s (%.6g, %.6g, %.6g) to (%.6g, %.6g, %.6g) m, cells %.6g m: %s\n",
                    r.name.c_str(), r.min.x(), r.min.y(), r.min.z(), r.max.x(), r.max.y(),
                    r.max.z(), r.cellSize, r.note.c_str());
    }
}

}  // namespace

int domainCommand(const std::vector<std::string>& args)
{
    fs::path caseFile;
    std::string hullName;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--hull") {
            if (i + 1 >= args.size()) throw UsageError("option --hull needs a value");
            hullName = args[++i];
        } else if (!args[i].empty() && args[i][0] == '-') {
            throw UsageError("unknown option " + args[i]);
        } else if (caseFile.empty()) {
            caseFile = args[i];
        } else {
            throw UsageError("more than one case file given");
        }
    }
    if (caseFile.empty()) throw UsageError("no case file given");
    try {
        const nlohmann::json doc = loadCase(caseFile);
        if (!caseHasDomain(doc)) {
            throw CaseSetupError(caseFile.string() + ": /domain: the case has no towing-tank "
                                                     "domain to lay out");
        }
        const std::size_t index = hullSurfaceIndex(doc, hullName, caseFile);
        const ImportedSurface imported = importCaseSurface(doc, index, caseFile);
        const HydrostaticHull hull = hydrostaticHullFromCase(doc, index, imported, caseFile);
        printDomain(hull, towingTankDomainFromCase(doc, hull, caseFile));
        return 0;
    } catch (const CaseError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return e.exitCode();
    } catch (const HullSetupError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return hullSetupExitStatus(e.reason());
    } catch (const CaseSetupError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return kExitSetup;
    }
}

}  // namespace keelson::batch
