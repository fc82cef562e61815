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
#include "io/case/CaseFile.h"
#include "io/geometry/GeometryImport.h"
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
    std::string drafts;  // FROM:TO:STEP as given
    std::string hull;
    Scalar trim = 0.0;  // deg
    Scalar heel = 0.0;  // deg
    std::optional<Scalar> mass, lcg, kg;
};

std::string takeValue(const std::vector<std::string>& args, std::size_t& i)
{
    if (i + 1 >= args.size()) throw UsageError("option " + args[i] + " needs a value");
    return args[++i];
}

Scalar parseNumber(const std::string& option, const std::string& text)
{
    std::size_t used = 0;
    Scalar value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value)) {
        throw UsageError(option + " '" + text + "' is not a number");
    }
    return value;
}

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
    if (o.mass.has_value() != o.lcg.has_value() || (o.mass && !o.kg)) {
        throw UsageError("the free-floating equilibrium needs --mass, --lcg and --kg together");
    }
    if (!(std::abs(o.trim) < 90.0) || !(std::abs(o.heel) < 90.0)) {
        throw UsageError("--trim and --heel must lie between -90 and 90 degrees");
    }
    return o;
}

std::string pointer(std::size_t surface, const std::string& key = "")
{
    return "/geometry/surfaces/" + std::to_string(surface) + (key.empty() ? "" : "/" + key);
}

Vec3 vec3(const Json& a) { return {a[0].get<Scalar>(), a[1].get<Scalar>(), a[2].get<Scalar>()}; }

// The schema's surface entry (validated by loadCase, defaults filled) as import options.
GeometryImportOptions importOptions(const Json& entry)
{
    GeometryImportOptions options;
    options.name = entry.at("name").get<std::string>();
    options.unit = lengthUnitFromString(entry.value("lengthUnit", "m")).value();
    options.axes.forward = axisFromString(entry.value("forwardAxis", "+x")).value();
    options.axes.up = axisFromString(entry.value("upAxis", "+z")).value();
    const Json transform = entry.value("transform", Json::object());
    if (transform.contains("scale")) {
        const Json& s = transform["scale"];
        options.transform.scale = s.is_array() ? vec3(s) : Vec3::Constant(s.get<Scalar>());
    }
    if (transform.contains("rotation")) {
        options.transform.rotation = rotationFromDegrees(vec3(transform["rotation"]));
    }
    if (transform.contains("translation")) {
        options.transform.translation = vec3(transform["translation"]);
    }
    return options;
}

std::size_t selectHull(const Json& surfaces, const std::string& wanted, const std::string& where)
{
    std::string names;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
        const std::string name = surfaces[i].at("name").get<std::string>();
        if (name == (wanted.empty() ? "hull" : wanted)) return i;
        names += (i ? ", " : "") + name;
    }
    if (wanted.empty() && surfaces.size() == 1) return 0;
    throw CommandFailure(kExitInvalidValue,
                         where + ": /geometry/surfaces: " +
                             (wanted.empty() ? std::string("several surfaces and none named 'hull'")
                                             : "no surface named '" + wanted + "'") +
                             " (surfaces: " + names + "); choose the hull with --hull NAME");
}

// FROM:TO:STEP, or by default ten drafts from a tenth of the hull's depth to the full
// depth, each checked to lie within (0, depth].
ScalarList parseDrafts(const std::string& text, Scalar depth, const std::string& where)
{
    Scalar from = 0.1 * depth, to = depth, step = 0.1 * depth;
    if (!text.empty()) {
        std::stringstream in(text);
        std::string part[3];
        if (!std::getline(in, part[0], ':') || !std::getline(in, part[1], ':') ||
            !std::getline(in, part[2]) || part[2].find(':') != std::string::npos) {
            throw UsageError("--drafts '" + text + "' is not FROM:TO:STEP");
        }
        from = parseNumber("--drafts FROM", part[0]);
        to = parseNumber("--drafts TO", part[1]);
        step = parseNumber("--drafts STEP", part[2]);
        if (!(step > 0.0) || to < from) {
            throw UsageError("--drafts '" + text +
                             "': STEP must be positive and TO not below FROM");
        }
    }
    if (!(from > 0.0) || to > depth * (1.0 + 1e-12)) {
        std::ostringstream reason;
        reason << where << ": --drafts " << text << ": the drafts must lie above the keel "
               << "(> 0 m) and within the hull's depth " << depth << " m";
        throw CommandFailure(kExitOutOfRange, reason.str());
    }
    const auto n = static_cast<long>(std::floor((to - from) / step + 1e-9)) + 1;
    if (n > 100000) throw UsageError("--drafts '" + text + "' gives more than 100000 drafts");
    ScalarList drafts;
    for (long k = 0; k < n; ++k) {
        drafts.push_back(std::min(from + static_cast<Scalar>(k) * step, depth));
    }
    return drafts;
}

struct Column {
    const char* header;  // name [unit], as in the monitors CSV
    const char* label;   // the short heading of the stdout table; empty: not printed
    Scalar (*value)(const HydrostaticProperties&);
};

const std::vector<Column>& columns()
{
    using P = HydrostaticProperties;
    static const std::vector<Column> c = {
        {"draft [m]", "T [m]", [](const P& p) { return p.position.draft; }},
        {"trim [deg]", "", [](const P& p) { return p.position.trim / kDegree; }},
        {"heel [deg]", "", [](const P& p) { return p.position.heel / kDegree; }},
        {"volume [m^3]", "V [m^3]", [](const P& p) { return p.volume; }},
        {"mass [kg]", "mass [kg]", [](const P& p) { return p.displacement; }},
        {"LCB [m]", "LCB [m]", [](const P& p) { return p.centreOfBuoyancy.x(); }},
        {"TCB [m]", "", [](const P& p) { return p.centreOfBuoyancy.y(); }},
        {"VCB [m]", "VCB [m]", [](const P& p) { return p.centreOfBuoyancy.z(); }},
        {"KB [m]", "", [](const P& p) { return p.keelToBuoyancy; }},
        {"waterplane area [m^2]", "A_wp [m^2]", [](const P& p) { return p.waterplaneArea; }},
        {"LCF [m]", "LCF [m]", [](const P& p) { return p.centreOfFlotation.x(); }},
        {"wetted surface [m^2]", "S [m^2]", [](const P& p) { return p.wettedSurface; }},
        {"L_wl [m]", "", [](const P& p) { return p.waterlineLength; }},
        {"B_wl [m]", "", [](const P& p) { return p.waterlineBeam; }},
        {"T_max [m]", "", [](const P& p) { return p.maximumDraft; }},
        {"midship area [m^2]", "", [](const P& p) { return p.midshipSectionArea; }},
        {"C_b [-]", "C_b", [](const P& p) { return p.blockCoefficient; }},
        {"C_p [-]", "C_p", [](const P& p) { return p.prismaticCoefficient; }},
        {"C_m [-]", "C_m", [](const P& p) { return p.midshipCoefficient; }},
        {"C_wp [-]", "C_wp", [](const P& p) { return p.waterplaneCoefficient; }},
        {"BM_T [m]", "BM_T [m]", [](const P& p) { return p.metacentricRadiusTransverse; }},
        {"BM_L [m]", "BM_L [m]", [](const P& p) { return p.metacentricRadiusLongitudinal; }},
        {"KM_T [m]", "KM_T [m]", [](const P& p) { return p.keelToMetacentreTransverse; }},
        {"KM_L [m]", "", [](const P& p) { return p.keelToMetacentreLongitudinal; }},
        {"GM_T [m]", "", [](const P& p) { return p.metacentricHeightTransverse.value_or(NAN); }},
        {"GM_L [m]", "", [](const P& p) { return p.metacentricHeightLongitudinal.value_or(NAN); }},
    };
    return c;
}

// Round-off residues of exact zeros (an LCB of 1e-17 m on a symmetric hull) print as 0.
Scalar clean(Scalar value, Scalar scale) { return std::abs(value) < 1e-12 * scale ? 0.0 : value; }

void writeCsv(const fs::path& file, const std::vector<HydrostaticProperties>& rows, bool withGm,
              Scalar scale)
{
    std::ofstream out(file);
    if (!out) throw CommandFailure(static_cast<int>(CaseErrorKind::FileAccess),
                                   file.string() + ": cannot be written");
    const auto& cs = columns();
    const std::size_t n = withGm ? cs.size() : cs.size() - 2;
    for (std::size_t c = 0; c < n; ++c) out << (c ? "," : "") << cs[c].header;
    out << '\n';
    char buffer[32];
    for (const HydrostaticProperties& row : rows) {
        for (std::size_t c = 0; c < n; ++c) {
            std::snprintf(buffer, sizeof buffer, "%.12g", clean(cs[c].value(row), scale));
            out << (c ? "," : "") << buffer;
        }
        out << '\n';
    }
    if (!out.flush()) throw CommandFailure(static_cast<int>(CaseErrorKind::FileAccess),
                                           file.string() + ": cannot be written");
}

void printTable(const std::vector<HydrostaticProperties>& rows, Scalar scale)
{
    for (const Column& c : columns()) {
        if (*c.label) std::printf(" %11s", c.label);
    }
    std::printf("\n");
    for (const HydrostaticProperties& row : rows) {
        for (const Column& c : columns()) {
            if (*c.label) std::printf(" %11.6g", clean(c.value(row), scale));
        }
        std::printf("\n");
    }
}

HydrostaticHull buildHull(const Options& o, const Json& doc, std::size_t& hullIndex,
                          Scalar density)
{
    const std::string where = o.caseFile.string();
    if (!doc.contains("geometry")) {
        throw CommandFailure(static_cast<int>(CaseErrorKind::MissingKey),
                             where + ": /geometry: no geometry section; hydrostatics need "
                                     "the hull surface in /geometry/surfaces");
    }
    const Json& surfaces = doc["geometry"].at("surfaces");
    hullIndex = selectHull(surfaces, o.hull, where);
    const Json& entry = surfaces[hullIndex];
    const fs::path file = resolveCasePath(o.caseFile, entry.at("file").get<std::string>());
    if (!fs::is_regular_file(file)) {
        throw CommandFailure(static_cast<int>(CaseErrorKind::FileAccess),
                             where + ": " + pointer(hullIndex, "file") + ": surface file " +
                                 file.string() + " does not exist");
    }
    ImportedSurface imported;
    try {
        imported = importGeometry(file, importOptions(entry));
    } catch (const std::exception& e) {
        throw CommandFailure(kExitImport, where + ": " + pointer(hullIndex, "file") +
                                              ": cannot be imported: " + e.what());
    }
    std::fprintf(stderr, "%s\n", imported.report.summary().c_str());
    HydrostaticHullOptions options;
    options.name = imported.name;
    options.waterDensity = density;
    try {
        return HydrostaticHull(imported.surface, options);
    } catch (const std::invalid_argument& e) {
        throw CommandFailure(kExitNotClosed, where + ": " + pointer(hullIndex) + " (" +
                                                 file.filename().string() + "): " + e.what());
    }
}

void printEquilibrium(const Options& o, const HydrostaticHull& hull)
{
    const Vec3 g(*o.lcg, 0.0, hull.keelHeight() + *o.kg);
    FloatingEquilibriumOptions options;
    options.heel = o.heel * kDegree;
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
                *o.mass, *o.lcg, *o.kg, o.heel, eq.position.draft, hull.referenceX(),
                eq.position.trim / kDegree, p.centreOfBuoyancy.x(),
                p.metacentricHeightTransverse.value_or(NAN),
                p.metacentricHeightLongitudinal.value_or(NAN), eq.iterations);
}

int run(const Options& o)
{
    Json doc;
    try {
        doc = loadCase(o.caseFile);
    } catch (const CaseError& e) {
        throw CommandFailure(e.exitCode(), e.what());
    }
    const Scalar density = doc.at("fluids").at("water").at("density").get<Scalar>();
    std::size_t hullIndex = 0;
    const HydrostaticHull hull = buildHull(o, doc, hullIndex, density);
    const Scalar depth = hull.boundingBox().max.z() - hull.keelHeight();
    const ScalarList drafts = parseDrafts(o.drafts, depth, o.caseFile.string());
    const Scalar scale = hull.boundingBox().diagonal();
    std::vector<HydrostaticProperties> rows;
    try {
        rows = hull.curves(drafts, o.trim * kDegree, o.heel * kDegree, o.kg);
    } catch (const std::exception& e) {
        throw CommandFailure(kExitOutOfRange, o.caseFile.string() + ": hydrostatics of '" +
                                                  hull.options().name + "': " + e.what());
    }
    const fs::path output =
        o.output.empty() ? o.caseFile.parent_path() /
                               (doc.at("name").get<std::string>() + "-hydrostatics.csv")
                         : o.output;
    writeCsv(output, rows, o.kg.has_value(), scale);

    std::printf("hull '%s'%s: keel at z = %.6g m, depth %.6g m, draft station x = %.6g m, "
                "water density %.6g kg/m^3, trim %.6g deg, heel %.6g deg\n",
                hull.options().name.c_str(),
                hull.mirroredHalfModel() ? " (half model, mirrored)" : "",
                hull.keelHeight(), depth, hull.referenceX(), density, o.trim, o.heel);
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
