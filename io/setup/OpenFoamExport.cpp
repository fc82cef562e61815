#include "io/setup/OpenFoamExport.h"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include <nlohmann/json.hpp>

#include "io/openfoam/FoamFileData.h"
#include "io/openfoam/FoamOutput.h"
#include "io/openfoam/PolyMeshWriter.h"
#include "io/setup/CaseRun.h"

namespace keelson {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using openfoam::FoamFormat;

// interFoam's name of Keelson's volume fraction (the tutorials' phases "water air").
constexpr const char* kAlphaName = "alpha.water";

[[noreturn]] void refuse(const fs::path& caseFile, const std::string& pointer,
                         const std::string& reason)
{
    throw CaseSetupError(caseFile.filename().string() + ": " + pointer + ": " + reason);
}

std::string number(Scalar v)
{
    std::string s;
    openfoam::appendScalar(s, v);
    return s;
}

// "(items)", appended piece by piece: g++ 12 warns (-Wrestrict, a false positive) on a
// literal added to a temporary string.
std::string parenthesised(const std::string& items)
{
    std::string out = "(";
    out += items;
    out += ')';
    return out;
}

std::string vector(const Vec3& v)
{
    std::string items = number(v.x());
    for (int c = 1; c < 3; ++c) {
        items += ' ';
        items += number(v[c]);
    }
    return parenthesised(items);
}

std::string vector(const json& v)
{
    return vector(Vec3(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()));
}

std::string yesNo(bool b)
{
    return b ? "yes" : "no";
}

// "    key             value;\n", aligned as OpenFOAM writes its dictionaries.
std::string entry(const std::string& key, const std::string& value, int indent = 4)
{
    std::string out(static_cast<std::size_t>(indent), ' ');
    out += key;
    out.append(key.size() < 16 ? 16 - key.size() : 1, ' ');
    return out + value + ";\n";
}

class CaseWriter {
public:
    CaseWriter(fs::path dir, OpenFoamExport& result) : dir_(std::move(dir)), result_(result) {}

    void write(const fs::path& relative, const std::string& content, bool executable = false)
    {
        const fs::path file = dir_ / relative;
        std::error_code ec;
        fs::create_directories(file.parent_path(), ec);
        if (ec) {
            throw std::runtime_error(file.parent_path().string() +
                                     ": cannot create the folder: " + ec.message());
        }
        openfoam::writeFoamFileData(file, content, false);
        if (executable) {
            fs::permissions(file,
                            fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                            fs::perm_options::add, ec);
        }
        result_.files.push_back(relative);
    }

private:
    fs::path dir_;
    OpenFoamExport& result_;
};

std::string dictionary(const std::string& location, const std::string& object,
                       const std::string& body, const std::string& className = "dictionary")
{
    std::string out = openfoam::foamHeader(FoamFormat::Ascii, className, location, object);
    out += body;
    openfoam::appendFoamFooter(out);
    return out;
}

// A name OpenFOAM reads as one word (a patch, a function object): no white space, quotes,
// brackets, ';', '/', '\\', '$' or '#'.
bool isFoamWord(const std::string& name)
{
    return !name.empty() && name.find_first_of(" \t\n\r\"'(){}[];/\\$#") == std::string::npos;
}

void refuseNonWord(const fs::path& caseFile, const std::string& pointer, const std::string& name,
                   const char* what)
{
    if (!isFoamWord(name)) {
        refuse(caseFile, pointer,
               std::string("OpenFOAM cannot name a ") + what + " '" + name +
                   "': rename it without spaces, quotes, brackets, ';', '/', '\\', '$' or '#'");
    }
}

// What interFoam has no counterpart for in this export: refused before anything is
// written, so that a case never runs in OpenFOAM without a part of its physics.
void refuseUntranslatable(const json& doc, const fs::path& caseFile)
{
    for (const auto& [name, conditions] : doc.value("boundaryConditions", json::object()).items()) {
        (void)conditions;
        refuseNonWord(caseFile, "/boundaryConditions/" + name, name, "patch");
    }
    const json monitors = doc.value("monitors", json::object());
    for (const char* kind : {"probes", "gauges", "fronts"}) {
        const json list = monitors.value(kind, json::array());
        for (std::size_t i = 0; i < list.size(); ++i) {
            refuseNonWord(caseFile,
                          "/monitors/" + std::string(kind) + "/" + std::to_string(i) + "/name",
                          list[i].value("name", std::string()), "monitor");
        }
    }
    if (doc.contains("motion")) {
        refuse(caseFile, "/motion",
               "a moving body (6-DoF motion and mesh motion) is not exported to OpenFOAM by "
               "this version; run the case in Keelson, or export it without /motion for a "
               "fixed body");
    }
    if (doc.contains("propulsion")) {
        refuse(caseFile, "/propulsion",
               "actuator disks are not exported to OpenFOAM by this version (the Hough–Ordway "
               "distribution Keelson applies is not among v1912's actuation-disk sources); "
               "remove /propulsion to export the case without them");
    }
    if (doc.contains("waveDamping")) {
        refuse(caseFile, "/waveDamping",
               "damping zones are not exported to OpenFOAM by this version; remove "
               "/waveDamping to export the case without them (its waves then reflect from "
               "the tank's sides)");
    }
}

// The condition of one field on one patch as an OpenFOAM boundaryField entry. A patch of a
// constraint type (empty, wedge, symmetry) takes that type's condition in OpenFOAM, which
// refuses any other there.
std::string boundaryEntry(const Patch& patch, const std::string& field, const json& spec,
                          const fs::path& caseFile, const std::string& pointer)
{
    const std::string type = spec.at("type").get<std::string>();
    std::string body;
    const auto value = [&](const std::string& key, const std::string& v) {
        body += entry(key, v, 8);
    };
    const bool isVector = field == "U";
    const auto uniform = [&](const char* key, const json& fallback) {
        const json& v = spec.contains(key) ? spec.at(key) : fallback;
        return "uniform " + (isVector ? vector(v) : number(v.get<double>()));
    };
    const json zero = isVector ? json::array({0, 0, 0}) : json(0.0);

    std::string foamType = type;
    if (patch.type == PatchType::Empty || patch.type == PatchType::Wedge ||
        patch.type == PatchType::Symmetry) {
        const std::string constraint = toString(patch.type);
        const bool sameMeaning =
            type == constraint || (patch.type == PatchType::Symmetry &&
                                   (isVector ? type == "slip" : type == "zeroGradient"));
        if (!sameMeaning) {
            refuse(caseFile, pointer,
                   "OpenFOAM takes only the '" + constraint + "' condition on the " + constraint +
                       " patch '" + patch.name + "', not '" + type + "'");
        }
        foamType = constraint;
    } else if (type == "symmetry") {
        // Keelson's symmetry condition on a wall or patch: slip for U, zero gradient for the
        // scalars (CaseRun); OpenFOAM's symmetry needs a symmetry patch.
        foamType = isVector ? "slip" : "zeroGradient";
    } else if (type == "empty" || type == "wedge") {
        refuse(caseFile, pointer,
               "the '" + type + "' condition needs a patch of type " + type + " ('" + patch.name +
                   "' is " + toString(patch.type) + ")");
    } else if (type == "fixedValue") {
        value("value", uniform("value", zero));
    } else if (type == "inletOutlet") {
        value("inletValue", uniform("inletValue", zero));
        value("value", uniform(spec.contains("value") ? "value" : "inletValue", zero));
    } else if (type == "pressureInletOutletVelocity" || type == "movingWallVelocity" ||
               type == "fixedFluxPressure") {
        value("value", uniform("value", zero));
    } else if (type == "totalPressure") {
        value("p0", uniform("p0", zero));
        value("value", uniform("p0", zero));
    } else if (type != "noSlip" && type != "slip" && type != "zeroGradient") {
        refuse(caseFile, pointer, "the condition '" + type + "' has no interFoam equivalent here");
    }
    return "    " + patch.name + "\n    {\n" + entry("type", foamType, 8) + body + "    }\n";
}

template <class T>
bool allEqual(const std::vector<T>& values)
{
    for (const T& v : values) {
        if (!(v == values.front())) return false;
    }
    return true;
}

void appendInternalField(std::string& out, const ScalarList& values, FoamFormat format)
{
    if (!values.empty() && allEqual(values)) {
        out += "internalField   uniform " + number(values.front()) + ";\n\n";
        return;
    }
    out += "internalField   nonuniform List<scalar> ";
    openfoam::appendScalarList(out, values, format);
    out += ";\n\n";
}

void appendInternalField(std::string& out, const VectorList& values, FoamFormat format)
{
    if (!values.empty() && allEqual(values)) {
        out += "internalField   uniform " + vector(values.front()) + ";\n\n";
        return;
    }
    out += "internalField   nonuniform List<vector> ";
    openfoam::appendVectorList(out, values, format);
    out += ";\n\n";
}

template <class T>
std::string fieldFile(const std::string& object, const char* className, const char* dimensions,
                      const std::vector<T>& internal, const PolyMesh& mesh, const json& bcs,
                      const std::string& keelsonName, const fs::path& caseFile, FoamFormat format)
{
    std::string out = openfoam::foamHeader(format, className, "0", object);
    out += entry("dimensions", dimensions, 0) + "\n";
    appendInternalField(out, internal, format);
    out += "boundaryField\n{\n";
    for (const Patch& patch : mesh.patches()) {
        const std::string pointer = "/boundaryConditions/" + patch.name + "/" + keelsonName;
        out += boundaryEntry(patch, keelsonName, bcs.at(patch.name).at(keelsonName), caseFile,
                             pointer);
    }
    out += "}\n";
    openfoam::appendFoamFooter(out);
    return out;
}

std::string convectionScheme(const std::string& name, const std::string& gradientOf)
{
    if (name == "upwind") return "Gauss upwind";
    if (name == "linearUpwind") return "Gauss linearUpwind grad(" + gradientOf + ")";
    if (name == "vanLeer") return "Gauss vanLeer";
    return "Gauss limitedLinear 1";  // Keelson's limitedLinear is k = 1 (ψ = max(min(2r, 1), 0))
}

std::string fvSchemes(const json& solver, OpenFoamExport& result)
{
    const json schemes = solver.value("schemes", json::object());
    const std::string ddt = schemes.value("ddt", "Euler");
    const std::string gradient = schemes.value("gradient", "linear");
    const std::string divU = schemes.value("divU", "linearUpwind");
    const std::string divAlpha = schemes.value("divAlpha", "vanLeer");
    const bool corrected = schemes.value("laplacian", "corrected") == "corrected";
    if (divU == "vanLeer" || divU == "limitedLinear") {
        result.notes.push_back("/solver/schemes/divU: OpenFOAM's " + divU +
                               " limits U as a vector with one limiter, Keelson each component");
    }
    std::string body;
    // α is advanced by MULES with Euler in both codes (Keelson's backward scheme is the
    // momentum equation's; interFoam refuses any other for ddt(alpha)).
    body += "ddtSchemes\n{\n" + entry("default", ddt) + entry("ddt(alpha)", "Euler") + "}\n\n";
    body += "gradSchemes\n{\n" +
            entry("default", gradient == "leastSquares" ? "leastSquares" : "Gauss linear") +
            "}\n\n";
    body += "divSchemes\n{\n" + entry("div(rhoPhi,U)", convectionScheme(divU, "U")) +
            entry("div(phi,alpha)", convectionScheme(divAlpha, "alpha")) +
            // The interface compression flux and the viscous dev2 term: interFoam's own
            // tutorial choices, which Keelson's MULES and momentum equation mirror.
            entry("div(phirb,alpha)", "Gauss linear") +
            entry("div(((rho*nuEff)*dev2(T(grad(U)))))", "Gauss linear") + "}\n\n";
    body += "laplacianSchemes\n{\n" +
            entry("default", corrected ? "Gauss linear corrected" : "Gauss linear uncorrected") +
            "}\n\n";
    body += "interpolationSchemes\n{\n" + entry("default", "linear") + "}\n\n";
    body +=
        "snGradSchemes\n{\n" + entry("default", corrected ? "corrected" : "uncorrected") + "}\n";
    return dictionary("system", "fvSchemes", body);
}

std::string fvSolution(const json& solver, OpenFoamExport& result)
{
    const json alpha = solver.value("alpha", json::object());
    const json pressure = solver.value("pressure", json::object());
    const json velocity = solver.value("velocity", json::object());
    std::string body = "solvers\n{\n";
    body += "    \"" + std::string(kAlphaName) + ".*\"\n    {\n";
    body += entry("nAlphaCorr", std::to_string(alpha.value("nAlphaCorr", 2)), 8);
    body += entry("nAlphaSubCycles", std::to_string(alpha.value("nAlphaSubCycles", 1)), 8);
    body += entry("cAlpha", number(alpha.value("cAlpha", 1.0)), 8);
    body += entry("MULESCorr", yesNo(alpha.value("mulesCorrector", false)), 8);
    body += entry("nLimiterIter", std::to_string(alpha.value("nLimiterIter", 3)), 8);
    body += entry("solver", "smoothSolver", 8) + entry("smoother", "symGaussSeidel", 8);
    body += entry("tolerance", number(alpha.value("tolerance", 1e-10)), 8);
    body += entry("relTol", "0", 8) + "    }\n\n";
    // pcorr is solved on moving meshes only; the tutorials' entry, so that none is missing.
    body += "    \"pcorr.*\"\n    {\n" + entry("solver", "PCG", 8) +
            entry("preconditioner", "DIC", 8) + entry("tolerance", "1e-05", 8) +
            entry("relTol", "0", 8) + "    }\n\n";
    const std::string preconditioner = pressure.value("preconditioner", "GAMG");
    body += "    p_rgh\n    {\n";
    if (preconditioner == "DIC") {
        body += entry("solver", "PCG", 8) + entry("preconditioner", "DIC", 8);
    } else {
        body += entry("solver", "GAMG", 8) + entry("smoother", "GaussSeidel", 8);
        result.notes.push_back(
            "/solver/pressure/preconditioner: p_rgh is solved by OpenFOAM's GAMG to the same "
            "tolerances (Keelson: PCG preconditioned by aggregation multigrid)");
    }
    body += entry("tolerance", number(pressure.value("tolerance", 1e-7)), 8);
    body += entry("relTol", number(pressure.value("relTol", 0.0)), 8);
    body += entry("maxIter", std::to_string(pressure.value("maxIterations", 1000)), 8);
    body += "    }\n\n    p_rghFinal\n    {\n        $p_rgh;\n";
    body += entry("tolerance",
                  number(pressure.value("finalTolerance", pressure.value("tolerance", 1e-7))), 8);
    body += entry("relTol", number(pressure.value("finalRelTol", 0.0)), 8) + "    }\n\n";
    body += "    \"U.*\"\n    {\n" + entry("solver", "smoothSolver", 8) +
            entry("smoother", "symGaussSeidel", 8);
    body += entry("tolerance", number(velocity.value("tolerance", 1e-6)), 8);
    body += entry("relTol", number(velocity.value("relTol", 0.0)), 8);
    body +=
        entry("maxIter", std::to_string(velocity.value("maxIterations", 1000)), 8) + "    }\n}\n\n";
    body += "PIMPLE\n{\n";
    body += entry("momentumPredictor", yesNo(solver.value("momentumPredictor", false)));
    body += entry("nOuterCorrectors", std::to_string(solver.value("nOuterCorrectors", 1)));
    body += entry("nCorrectors", std::to_string(solver.value("nCorrectors", 3)));
    body += entry("nNonOrthogonalCorrectors",
                  std::to_string(solver.value("nNonOrthogonalCorrectors", 0)));
    // A closed domain fixes p's level in cell 0 at 0, as Keelson does (TwoPhasePimple.h).
    body += entry("pRefCell", "0") + entry("pRefValue", "0") + "}\n\n";
    body += "relaxationFactors\n{\n    equations\n    {\n        \".*\"          1;\n    }\n}\n";
    return dictionary("system", "fvSolution", body);
}

// Keelson's field names as interFoam's.
std::string foamFieldName(const std::string& name)
{
    return name == "alpha" ? kAlphaName : name;
}

// The probes, the water volume and the monitor lines (gauges, fronts) as function
// objects: probes and volume every time step, the lines' α at every write.
std::string monitorFunctions(const json& monitors, Scalar writeInterval, bool adjustable)
{
    std::string out;
    for (const json& probe : monitors.value("probes", json::array())) {
        std::string fields;
        for (const json& f : probe.value("fields", json::array({"p"}))) {
            if (!fields.empty()) fields += ' ';
            fields += foamFieldName(f.get<std::string>());
        }
        out += "    " + probe.at("name").get<std::string>() + "\n    {\n";
        out += entry("type", "probes", 8) + entry("libs", "(sampling)", 8);
        out += entry("writeControl", "timeStep", 8) + entry("writeInterval", "1", 8);
        out += entry("fields", parenthesised(fields), 8);
        out += entry("probeLocations", parenthesised(vector(probe.at("location"))), 8) + "    }\n";
    }
    std::string sets;
    for (const char* kind : {"gauges", "fronts"}) {
        for (const json& line : monitors.value(kind, json::array())) {
            sets += "            " + line.at("name").get<std::string>() + "\n            {\n";
            sets += entry("type", "uniform", 16) + entry("axis", "distance", 16);
            sets += entry("start", vector(line.at("start")), 16);
            sets += entry("end", vector(line.at("end")), 16);
            sets += entry("nPoints", std::to_string(std::max(2, line.value("points", 100))), 16);
            sets += "            }\n";
        }
    }
    if (monitors.value("waterVolume", true)) {
        // Keelson's water-volume column: ∫α dV every time step.
        out += "    waterVolume\n    {\n";
        out += entry("type", "volFieldValue", 8) + entry("libs", "(fieldFunctionObjects)", 8);
        out += entry("writeControl", "timeStep", 8) + entry("writeInterval", "1", 8);
        out += entry("regionType", "all", 8) + entry("operation", "volIntegrate", 8);
        out += entry("writeFields", "false", 8);
        out += entry("fields", parenthesised(kAlphaName), 8) + "    }\n";
    }
    if (!sets.empty()) {
        out += "    monitorLines\n    {\n";
        out += entry("type", "sets", 8) + entry("libs", "(sampling)", 8);
        out += entry("writeControl", adjustable ? "adjustableRunTime" : "runTime", 8);
        out += entry("writeInterval", number(writeInterval), 8);
        out += entry("setFormat", "raw", 8) + entry("interpolationScheme", "cell", 8);
        out += entry("fields", parenthesised(kAlphaName), 8);
        out += "        sets\n        (\n" + sets + "        );\n    }\n";
    }
    return out;
}

std::string controlDict(const json& doc, FoamFormat format)
{
    const json solver = doc.value("solver", json::object());
    const json output = doc.value("output", json::object());
    const bool adjustable = solver.value("adjustTimeStep", true);
    const Scalar writeInterval = output.value("writeInterval", 0.05);
    std::string body;
    body += entry("application", "interFoam", 0) + entry("startFrom", "startTime", 0);
    body += entry("startTime", number(solver.value("startTime", 0.0)), 0);
    body += entry("stopAt", "endTime", 0);
    body += entry("endTime", number(solver.value("endTime", 1.0)), 0);
    body += entry("deltaT", number(solver.value("deltaT", 1e-3)), 0);
    // Keelson shortens a step to land on each write time, as adjustableRunTime does.
    body += entry("writeControl", adjustable ? "adjustableRunTime" : "runTime", 0);
    body += entry("writeInterval", number(writeInterval), 0);
    body += entry("purgeWrite", "0", 0);
    body += entry("writeFormat", format == FoamFormat::Binary ? "binary" : "ascii", 0);
    body += entry("writePrecision", "10", 0) + entry("writeCompression", "off", 0);
    body += entry("timeFormat", "general", 0) + entry("timePrecision", "10", 0);
    body += entry("runTimeModifiable", "yes", 0);
    body += entry("adjustTimeStep", yesNo(adjustable), 0);
    body += entry("maxCo", number(solver.value("maxCo", 1.0)), 0);
    body += entry("maxAlphaCo", number(solver.value("maxAlphaCo", 1.0)), 0);
    body += entry("maxDeltaT", number(solver.value("maxDeltaT", 1.0)), 0);
    const std::string functions =
        monitorFunctions(doc.value("monitors", json::object()), writeInterval, adjustable);
    if (!functions.empty()) body += "\nfunctions\n{\n" + functions + "}\n";
    return dictionary("system", "controlDict", body);
}

std::string transportProperties(const json& fluids)
{
    std::string body = entry("phases", "(water air)", 0) + "\n";
    for (const char* phase : {"water", "air"}) {
        const json& p = fluids.at(phase);
        const double nu = p.value("kinematicViscosity", phase[0] == 'w' ? 1e-6 : 1.48e-5);
        const double rho = p.value("density", phase[0] == 'w' ? 1000.0 : 1.0);
        body += std::string(phase) + "\n{\n" + entry("transportModel", "Newtonian") +
                entry("nu", number(nu)) + entry("rho", number(rho)) + "}\n\n";
    }
    body += entry("sigma", number(fluids.value("surfaceTension", 0.07)), 0);
    return dictionary("constant", "transportProperties", body);
}

std::string allrun(int ranks)
{
    std::ostringstream s;
    s << "#!/bin/bash\n"
         "# Written by keelson-batch export-openfoam: runs this case with interFoam of\n"
         "# OpenFOAM v1912"
      << (ranks > 1 ? " on " + std::to_string(ranks) + " MPI ranks" : "")
      << ", each tool's output in log.<tool>.\n"
         "cd \"$(dirname \"$0\")\" || exit 1\n"
         "# OpenFOAM's tools need its environment (WM_PROJECT_DIR and the rest), not only PATH.\n"
         "if [ -z \"$WM_PROJECT_DIR\" ] && [ -f /usr/share/openfoam/etc/bashrc ]; then\n"
         "    # Debian's openfoam package; its bashrc warns about unset variables, harmlessly.\n"
         "    . /usr/share/openfoam/etc/bashrc >/dev/null 2>&1\n"
         "fi\n"
         "if [ -z \"$WM_PROJECT_DIR\" ] || ! command -v interFoam >/dev/null 2>&1; then\n"
         "    echo \"Allrun: no OpenFOAM environment (source OpenFOAM v1912's etc/bashrc first)\" "
         ">&2\n"
         "    exit 1\n"
         "fi\n"
         "run() { echo \"Allrun: $*\" >&2; \"$@\" > \"log.$1\" 2>&1 || { echo \"Allrun: $1 "
         "failed, see log.$1\" >&2; exit 1; }; }\n"
         "run checkMesh\n";
    if (ranks > 1) {
        // OpenMPI refuses to start as root unless told that it is meant (the README's
        // commands run as root on a fresh Debian machine).
        s << "if [ \"$(id -u)\" = 0 ]; then\n"
             "    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1\n"
             "fi\n"
          << "run decomposePar -force\n"
          << "echo \"Allrun: mpirun -np " << ranks << " interFoam -parallel\" >&2\n"
          << "mpirun -np " << ranks
          << " interFoam -parallel > log.interFoam 2>&1 || { echo \"Allrun: interFoam failed, "
             "see log.interFoam\" >&2; exit 1; }\n"
          << "run reconstructPar\n";
    } else {
        s << "run interFoam\n";
    }
    return s.str();
}

// How the hierarchical decomposition cuts the mesh into `ranks` parts along x, y and z:
// each prime factor of `ranks`, largest first, to the direction in which the parts are
// longest so far, never across a 2D or axisymmetric mesh's single layer of cells (the
// direction normal to its empty or wedge patches). Hierarchical, not scotch: Debian's
// OpenFOAM comes without the scotch library, and geometric cuts need none.
std::array<int, 3> decompositionSplit(const PolyMesh& mesh, int ranks)
{
    Vec3 low = mesh.points().front(), high = low;
    for (const Vec3& p : mesh.points()) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    Vec3 extent = high - low;
    for (const Patch& patch : mesh.patches()) {
        if ((patch.type == PatchType::Empty || patch.type == PatchType::Wedge) && patch.size > 0) {
            Vec3::Index layer = 0;
            mesh.faceAreas()[static_cast<std::size_t>(patch.start)].cwiseAbs().maxCoeff(&layer);
            extent[layer] = 0;
        }
    }
    std::vector<int> factors;
    for (int n = ranks, f = 2; n > 1; f += (f == 2 ? 1 : 2)) {
        if (f * f > n) f = n;
        while (n % f == 0) {
            factors.push_back(f);
            n /= f;
        }
    }
    std::array<int, 3> split{1, 1, 1};
    for (auto f = factors.rbegin(); f != factors.rend(); ++f) {
        int longest = 0;
        for (int d = 1; d < 3; ++d) {
            if (extent[d] / split[d] > extent[longest] / split[longest]) longest = d;
        }
        split[static_cast<std::size_t>(longest)] *= *f;
    }
    return split;
}

std::string decomposeParDict(const PolyMesh& mesh, int ranks)
{
    const std::array<int, 3> n = decompositionSplit(mesh, ranks);
    std::string body = entry("numberOfSubdomains", std::to_string(ranks), 0);
    body += entry("method", "hierarchical", 0) + "\nhierarchicalCoeffs\n{\n";
    body += entry("n", parenthesised(std::to_string(n[0]) + " " + std::to_string(n[1]) + " " +
                                     std::to_string(n[2])));
    body += entry("delta", "0.001") + entry("order", "xyz") + "}\n";
    return dictionary("system", "decomposeParDict", body);
}

void refuseOccupiedFolder(const fs::path& dir)
{
    std::error_code ec;
    if (!fs::exists(dir, ec)) return;
    if (!fs::is_directory(dir, ec)) {
        throw std::runtime_error(dir.string() + ": exists and is not a folder");
    }
    if (!fs::is_empty(dir, ec)) {
        throw std::runtime_error(dir.string() +
                                 ": the folder exists and is not empty; export into a new "
                                 "folder (nothing in this one was changed)");
    }
}

}  // namespace

OpenFoamExport exportToOpenFoam(const json& doc, const fs::path& caseFile, const fs::path& caseDir,
                                const OpenFoamExportOptions& options)
{
    if (options.ranks < 1) throw std::invalid_argument("exportToOpenFoam: ranks < 1");
    refuseUntranslatable(doc, caseFile);
    refuseOccupiedFolder(caseDir);

    // Set up as for a run: the mesh, the initial fields (α filled, p_rgh hydrostatic when
    // the case asks) and every check of the case, with nothing written.
    CaseRunOptions runOptions;
    runOptions.createOutputs = false;
    runOptions.writeFields = false;
    runOptions.log = options.log;
    CaseRun run(doc, caseFile, runOptions);
    const PolyMesh& mesh = run.mesh();
    const json& bcs = doc.at("boundaryConditions");
    const FoamFormat format = options.format;

    // Every boundary entry first, so that a condition without an equivalent stops the export
    // before any file exists.
    const TwoPhasePimple& model = run.model();
    const std::string U = fieldFile("U", "volVectorField", "[0 1 -1 0 0 0 0]", model.U().internal(),
                                    mesh, bcs, "U", caseFile, format);
    const std::string pRgh =
        fieldFile("p_rgh", "volScalarField", "[1 -1 -2 0 0 0 0]", model.pRgh().internal(), mesh,
                  bcs, "p_rgh", caseFile, format);
    const std::string alpha =
        fieldFile(kAlphaName, "volScalarField", "[0 0 0 0 0 0 0]", model.alpha().internal(), mesh,
                  bcs, "alpha", caseFile, format);

    OpenFoamExport result;
    result.cells = mesh.nCells();
    const json solver = doc.value("solver", json::object());
    const json& fluids = doc.at("fluids");
    const std::string schemes = fvSchemes(solver, result);
    const std::string solution = fvSolution(solver, result);

    CaseWriter out(caseDir, result);
    openfoam::writePolyMesh(mesh, caseDir / "constant" / "polyMesh", {format, false});
    for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"}) {
        result.files.push_back(fs::path("constant") / "polyMesh" / f);
    }
    out.write("0/U", U);
    out.write("0/p_rgh", pRgh);
    out.write(fs::path("0") / kAlphaName, alpha);

    const Vec3 g = model.gravity();
    out.write("constant/g",
              dictionary("constant", "g",
                         entry("dimensions", "[0 1 -2 0 0 0 0]", 0) + entry("value", vector(g), 0),
                         "uniformDimensionedVectorField"));
    // Keelson's p_rgh = p − ρ g·(x − x_ref); interFoam's p_rgh = p − ρ (g·x + |g| hRef), so
    // hRef = −g·x_ref / |g| (the height of x_ref against gravity).
    const Vec3 reference = model.settings().hydrostaticReference;
    // (+ 0.0: a reference on the origin is written 0, not -0.)
    const Scalar hRef = (g.norm() > 0 ? -g.dot(reference) / g.norm() : 0.0) + 0.0;
    out.write("constant/hRef", dictionary("constant", "hRef",
                                          entry("dimensions", "[0 1 0 0 0 0 0]", 0) +
                                              entry("value", number(hRef), 0),
                                          "uniformDimensionedScalarField"));
    out.write("constant/transportProperties", transportProperties(fluids));
    out.write("constant/turbulenceProperties", dictionary("constant", "turbulenceProperties",
                                                          entry("simulationType", "laminar", 0)));
    out.write("system/controlDict", controlDict(doc, format));
    out.write("system/fvSchemes", schemes);
    out.write("system/fvSolution", solution);
    out.write("system/decomposeParDict", decomposeParDict(mesh, options.ranks));
    out.write("Allrun", allrun(options.ranks), true);

    if (solver.contains("threads")) {
        result.notes.push_back("/solver/threads: not carried over (the run's MPI ranks are " +
                               std::to_string(options.ranks) + ", system/decomposeParDict)");
    }
    if (solver.contains("divergence")) {
        result.notes.push_back("/solver/divergence: interFoam has no runaway-Courant stop");
    }
    if (doc.contains("figures")) {
        result.notes.push_back("/figures: not carried over (figures are drawn by Keelson)");
    }
    if (doc.contains("output") && doc.at("output").contains("fields")) {
        result.notes.push_back("/output/fields: interFoam writes all of its fields");
    }
    return result;
}

}  // namespace keelson
