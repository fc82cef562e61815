#include "app/batch/HydrostaticsCommand.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/batch/BatchCommands.h"
#include "app/batch/CommandOptions.h"
#include "io/case/CaseFile.h"
#include "io/ship/HullFromCase.h"
#include "io/ship/HydrostaticsTable.h"
#include "solver/geometry/FloatingEquilibrium.h"
#include "solver/geometry/HydrostaticHull.h"

namespace keelson::batch {

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr int kExitOutOfRange = static_cast<int>(CaseErrorKind::OutOfRange);
constexpr int kExitInvalidValue = static_cast<int>(CaseErrorKind::InvalidValue);
constexpr int kExitImport = 15;
constexpr int kExitNotClosed = 16;
constexpr int kExitNoEquilibrium = 17;
constexpr Scalar kDegree = std::numbers::pi / 180.0;

// A failure with its exit status; the message names the file, the place and the reason.
struct CommandFailure : std::runtime_error {
    CommandFailure(int status, const std::string& message)
        : std::runtime_error(message), exitStatus(status)
    {
    }
    int exitStatus;
};

struct Options {
    fs::path caseFile;
    fs::path output;
    std::string drafts;  // FROM:TO:STEP as given; empty: the case's (hydrostaticDrafts)
    std::string hull;
    std::optional<Scalar> trim, heel;  // deg
    std::optional<Scalar> mass, lcg, kg;
};

Options parseOptions(const std::vector<std::string>& args)
{
    Options o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--drafts") o.drafts = takeValue(args, i);
        else if (a == "--output") o.output = takeValue(args, i);
        else if (a == "--hull") o.hull = takeValue(args, i);
        else if (a == "--trim") o.trim = parseNumber(a, takeValue(args, i));
        else if (a == "--heel") o.heel = parseNumber(a, takeValue(args, i));
        else if (a == "--mass") o.mass = parseNumber(a, takeValue(args, i));
        else if (a == "--lcg") o.lcg = parseNumber(a, takeValue(args, i));
        else if (a == "--kg") o.kg = parseNumber(a, takeValue(args, i));
        else if (!a.empty() && a[0] == '-') throw UsageError("unknown option " + a);
        else if (o.caseFile.empty()) o.caseFile = a;
        else throw UsageError("more than one case file given");
    }
    if (o.caseFile.empty()) throw UsageError("no case file given");
    if ((o.trim && !(std::abs(*o.trim) < 90.0)) || (o.heel && !(std::abs(*o.heel) < 90.0))) {
        throw UsageError("--trim and --heel must lie between -90 and 90 degrees");
    }
    return o;
}

// --drafts FROM:TO:STEP; without it the case's range or the default ten drafts
// (hydrostaticDrafts). Drafts outside (0, depth] end with exit status 8.
ScalarList draftsToTabulate(const Options& o, const Json& doc, const HydrostaticHull& hull)
{
    const std::string where = o.caseFile.string();
    if (o.drafts.empty()) {
        try {
            return hydrostaticDrafts(doc, hull);
        } catch (const std::invalid_argument& e) {
            throw CommandFailure(kExitOutOfRange, where + ": " + e.what());
        }
    }
    std::stringstream in(o.drafts);
    std::string part[3];
    if (!std::getline(in, part[0], ':') || !std::getline(in, part[1], ':') ||
        !std::getline(in, part[2]) || part[2].find(':') != std::string::npos) {
        throw UsageError("--drafts '" + o.drafts + "' is not FROM:TO:STEP");
    }
    const Scalar from = parseNumber("--drafts FROM", part[0]);
    const Scalar to = parseNumber("--drafts TO", part[1]);
    const Scalar step = parseNumber("--drafts STEP", part[2]);
    if (!(step > 0.0) || to < from) {
        throw UsageError("--drafts '" + o.drafts + "': STEP must be positive and TO not below FROM");
    }
    const Scalar depth = hull.boundingBox().max.z() - hull.keelHeight();
    try {
        return hydrostaticDraftRange(from, to, step, depth);
    } catch (const std::invalid_argument& e) {
        throw CommandFailure(kExitOutOfRange, where + ": --drafts " + o.drafts + ": " + e.what());
    }
}

void printTable(const std::vector<HydrostaticProperties>& rows, Scalar scale)
{
    for (const HydrostaticsColumn& c : hydrostaticsColumns()) {
        if (*c.label) std::printf(" %11s", c.label);
    }
    std::printf("\n");
    for (const HydrostaticProperties& row : rows) {
        for (const HydrostaticsColumn& c : hydrostaticsColumns()) {
            if (*c.label) std::printf(" %11.6g", tableValue(c.value(row), scale));
        }
        std::printf("\n");
    }
}

}  // namespace

int hullSetupExitStatus(HullSetupError::Reason reason)
{
    switch (reason) {
    case HullSetupError::Reason::NoGeometry: return static_cast<int>(CaseErrorKind::MissingKey);
    case HullSetupError::Reason::NoSuchSurface: return kExitInvalidValue;
    case HullSetupError::Reason::MissingFile: return static_cast<int>(CaseErrorKind::FileAccess);
    case HullSetupError::Reason::ImportFailed: return kExitImport;
    case HullSetupError::Reason::NotClosed: return kExitNotClosed;
    }
    return static_cast<int>(CaseErrorKind::Other);
}

namespace {

HydrostaticHull buildHull(const Options& o, const Json& doc)
{
    try {
        const std::size_t index = hullSurfaceIndex(doc, o.hull, o.caseFile);
        const ImportedSurface imported = importCaseSurface(doc, index, o.caseFile);
        std::fprintf(stderr, "%s\n", imported.report.summary().c_str());
        return hydrostaticHullFromCase(doc, index, imported, o.caseFile);
    } catch (const HullSetupError& e) {
        throw CommandFailure(hullSetupExitStatus(e.reason()), e.what());
    }
}

// Options the command line leaves out, from the case's /hydrostatics.
Options withCaseDefaults(Options o, const Json& doc)
{
    const Json h = doc.value("hydrostatics", Json::object());
    auto fill = [&](std::optional<Scalar>& option, const char* key) {
        if (!option && h.contains(key)) option = h[key].get<Scalar>();
    };
    fill(o.trim, "trim");
    fill(o.heel, "heel");
    fill(o.kg, "kg");
    fill(o.mass, "mass");
    fill(o.lcg, "lcg");
    if (o.mass.has_value() != o.lcg.has_value() || (o.mass && !o.kg)) {
        throw UsageError("the free-floating equilibrium needs mass, LCG and KG together "
                         "(--mass, --lcg, --kg or /hydrostatics/mass, lcg, kg)");
    }
    return o;
}

void printEquilibrium(const Options& o, const HydrostaticHull& hull)
{
    const Vec3 g(*o.lcg, 0.0, hull.keelHeight() + *o.kg);
    FloatingEquilibriumOptions options;
    options.heel = o.heel.value_or(0.0) * kDegree;
    FloatingEquilibrium eq;
    try {
        eq = findFloatingEquilibrium(hull, *o.mass, g, options);
    } catch (const std::exception& e) {
        throw CommandFailure(kExitNoEquilibrium, o.caseFile.string() + ": free-floating "
                                                     "equilibrium: " + std::string(e.what()));
    }
    // The equilibrium's properties again, with KG, for GM.
    const HydrostaticProperties p = hull.evaluate(eq.position, *o.kg);
    std::printf("equilibrium for mass %.6g kg, LCG %.6g m, KG %.6g m, heel %.6g deg: draft %.6g m "
                "at x = %.6g m, trim %.6g deg (bow down +); LCB %.6g m, GM_T %.6g m, GM_L %.6g m "
                "(%d iterations)\n",
                *o.mass, *o.lcg, *o.kg, o.heel.value_or(0.0), eq.position.draft, hull.referenceX(),
                eq.position.trim / kDegree, p.centreOfBuoyancy.x(),
                p.metacentricHeightTransverse.value_or(NAN),
                p.metacentricHeightLongitudinal.value_or(NAN), eq.iterations);
}

int run(const Options& given)
{
    Json doc;
    try {
        doc = loadCase(given.caseFile);
    } catch (const CaseError& e) {
        throw CommandFailure(e.exitCode(), e.what());
    }
    const Options o = withCaseDefaults(given, doc);
    const Scalar trim = o.trim.value_or(0.0), heel = o.heel.value_or(0.0);
    const HydrostaticHull hull = buildHull(o, doc);
    const Scalar density = hull.options().waterDensity;
    const Scalar depth = hull.boundingBox().max.z() - hull.keelHeight();
    const ScalarList drafts = draftsToTabulate(o, doc, hull);
    const Scalar scale = hull.boundingBox().diagonal();
    std::vector<HydrostaticProperties> rows;
    try {
        rows = hull.curves(drafts, trim * kDegree, heel * kDegree, o.kg);
    } catch (const std::exception& e) {
        throw CommandFailure(kExitOutOfRange, o.caseFile.string() + ": hydrostatics of '" +
                                                  hull.options().name + "': " + e.what());
    }
    const fs::path output =
        o.output.empty() ? o.caseFile.parent_path() /
                               (doc.at("name").get<std::string>() + "-hydrostatics.csv")
                         : o.output;
    try {
        writeHydrostaticsCsv(output, rows, o.kg.has_value(), scale);
    } catch (const std::runtime_error& e) {
        throw CommandFailure(static_cast<int>(CaseErrorKind::FileAccess), e.what());
    }

    std::printf("hull '%s'%s: keel at z = %.6g m, depth %.6g m, draft station x = %.6g m, "
                "water density %.6g kg/m^3, trim %.6g deg, heel %.6g deg\n",
                hull.options().name.c_str(),
                hull.mirroredHalfModel() ? " (half model, mirrored)" : "",
                hull.keelHeight(), depth, hull.referenceX(), density, trim, heel);
    printTable(rows, scale);
    if (o.mass) printEquilibrium(o, hull);
    std::printf("hydrostatics: %s\n", fs::absolute(output).string().c_str());
    return 0;
}

}  // namespace

int hydrostaticsCommand(const std::vector<std::string>& args)
{
    const Options options = parseOptions(args);
    try {
        return run(options);
    } catch (const CommandFailure& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return e.exitStatus;
    }
}

}  // namespace keelson::batch
