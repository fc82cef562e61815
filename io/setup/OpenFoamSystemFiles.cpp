#include "io/setup/OpenFoamSystemFiles.h"

#include <algorithm>
#include <array>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/openfoam/FoamOutput.h"
#include "io/results/ResultsLayout.h"

namespace keelson {

namespace {

using nlohmann::json;
using openfoam::foamDictionaryFile;
using openfoam::foamEntry;
using openfoam::FoamFormat;
using openfoam::foamNumber;
using openfoam::foamVector;
using openfoam::foamYesNo;
using openfoam::parenthesised;

// A case file's [x, y, z] as OpenFOAM writes a vector.
std::string foamVectorOf(const json& v)
{
    return foamVector(Vec3(v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()));
}

std::string convectionScheme(const std::string& name, const std::string& gradientOf)
{
    if (name == "upwind") return "Gauss upwind";
    if (name == "linearUpwind") return "Gauss linearUpwind grad(" + gradientOf + ")";
    if (name == "vanLeer") return "Gauss vanLeer";
    return "Gauss limitedLinear 1";  // Keelson's limitedLinear is k = 1 (ψ = max(min(2r, 1), 0))
}

// Keelson's field names as interFoam's.
std::string foamFieldName(const std::string& name)
{
    return name == "alpha" ? results::fieldNames::alphaOpenFoam : name;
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
        out += foamEntry("type", "probes", 8) + foamEntry("libs", "(sampling)", 8);
        out += foamEntry("writeControl", "timeStep", 8) + foamEntry("writeInterval", "1", 8);
        out += foamEntry("fields", parenthesised(fields), 8);
        out += foamEntry("probeLocations", parenthesised(foamVectorOf(probe.at("location"))), 8) +
               "    }\n";
    }
    std::string sets;
    for (const char* kind : {"gauges", "fronts"}) {
        for (const json& line : monitors.value(kind, json::array())) {
            sets += "            " + line.at("name").get<std::string>() + "\n            {\n";
            sets += foamEntry("type", "uniform", 16) + foamEntry("axis", "distance", 16);
            sets += foamEntry("start", foamVectorOf(line.at("start")), 16);
            sets += foamEntry("end", foamVectorOf(line.at("end")), 16);
            sets +=
                foamEntry("nPoints", std::to_string(std::max(2, line.value("points", 100))), 16);
            sets += "            }\n";
        }
    }
    if (monitors.value("waterVolume", true)) {
        // Keelson's water-volume column: ∫α dV every time step.
        out += "    waterVolume\n    {\n";
        out +=
            foamEntry("type", "volFieldValue", 8) + foamEntry("libs", "(fieldFunctionObjects)", 8);
        out += foamEntry("writeControl", "timeStep", 8) + foamEntry("writeInterval", "1", 8);
        out += foamEntry("regionType", "all", 8) + foamEntry("operation", "volIntegrate", 8);
        out += foamEntry("writeFields", "false", 8);
        out +=
            foamEntry("fields", parenthesised(results::fieldNames::alphaOpenFoam), 8) + "    }\n";
    }
    if (!sets.empty()) {
        out += "    monitorLines\n    {\n";
        out += foamEntry("type", "sets", 8) + foamEntry("libs", "(sampling)", 8);
        out += foamEntry("writeControl", adjustable ? "adjustableRunTime" : "runTime", 8);
        out += foamEntry("writeInterval", foamNumber(writeInterval), 8);
        out += foamEntry("setFormat", "raw", 8) + foamEntry("interpolationScheme", "cell", 8);
        out += foamEntry("fields", parenthesised(results::fieldNames::alphaOpenFoam), 8);
        out += "        sets\n        (\n" + sets + "        );\n    }\n";
    }
    return out;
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

}  // namespace

std::string openFoamFvSchemes(const json& solver, std::vector<std::string>& notes)
{
    const json schemes = solver.value("schemes", json::object());
    const std::string ddt = schemes.value("ddt", "Euler");
    const std::string gradient = schemes.value("gradient", "linear");
    const std::string divU = schemes.value("divU", "linearUpwind");
    const std::string divAlpha = schemes.value("divAlpha", "vanLeer");
    const bool corrected = schemes.value("laplacian", "corrected") == "corrected";
    if (divU == "vanLeer" || divU == "limitedLinear") {
        notes.push_back("/solver/schemes/divU: OpenFOAM's " + divU +
                        " limits U as a vector with one limiter, Keelson each component");
    }
    std::string body;
    // α is advanced by MULES with Euler in both codes (Keelson's backward scheme is the
    // momentum equation's; interFoam refuses any other for ddt(alpha)).
    body +=
        "ddtSchemes\n{\n" + foamEntry("default", ddt) + foamEntry("ddt(alpha)", "Euler") + "}\n\n";
    body += "gradSchemes\n{\n" +
            foamEntry("default", gradient == "leastSquares" ? "leastSquares" : "Gauss linear") +
            "}\n\n";
    body += "divSchemes\n{\n" + foamEntry("div(rhoPhi,U)", convectionScheme(divU, "U")) +
            foamEntry("div(phi,alpha)", convectionScheme(divAlpha, "alpha")) +
            // The interface compression flux and the viscous dev2 term: interFoam's own
            // tutorial choices, which Keelson's MULES and momentum equation mirror.
            foamEntry("div(phirb,alpha)", "Gauss linear") +
            foamEntry("div(((rho*nuEff)*dev2(T(grad(U)))))", "Gauss linear") + "}\n\n";
    body +=
        "laplacianSchemes\n{\n" +
        foamEntry("default", corrected ? "Gauss linear corrected" : "Gauss linear uncorrected") +
        "}\n\n";
    body += "interpolationSchemes\n{\n" + foamEntry("default", "linear") + "}\n\n";
    body += "snGradSchemes\n{\n" + foamEntry("default", corrected ? "corrected" : "uncorrected") +
            "}\n";
    return foamDictionaryFile("system", "fvSchemes", body);
}

std::string openFoamFvSolution(const json& solver, std::vector<std::string>& notes)
{
    const json alpha = solver.value("alpha", json::object());
    const json pressure = solver.value("pressure", json::object());
    const json velocity = solver.value("velocity", json::object());
    std::string body = "solvers\n{\n";
    body += "    \"" + std::string(results::fieldNames::alphaOpenFoam) + ".*\"\n    {\n";
    body += foamEntry("nAlphaCorr", std::to_string(alpha.value("nAlphaCorr", 2)), 8);
    body += foamEntry("nAlphaSubCycles", std::to_string(alpha.value("nAlphaSubCycles", 1)), 8);
    body += foamEntry("cAlpha", foamNumber(alpha.value("cAlpha", 1.0)), 8);
    body += foamEntry("MULESCorr", foamYesNo(alpha.value("mulesCorrector", false)), 8);
    body += foamEntry("nLimiterIter", std::to_string(alpha.value("nLimiterIter", 3)), 8);
    body += foamEntry("solver", "smoothSolver", 8) + foamEntry("smoother", "symGaussSeidel", 8);
    body += foamEntry("tolerance", foamNumber(alpha.value("tolerance", 1e-10)), 8);
    body += foamEntry("relTol", "0", 8) + "    }\n\n";
    // pcorr is solved on moving meshes only; the tutorials' entry, so that none is missing.
    body += "    \"pcorr.*\"\n    {\n" + foamEntry("solver", "PCG", 8) +
            foamEntry("preconditioner", "DIC", 8) + foamEntry("tolerance", "1e-05", 8) +
            foamEntry("relTol", "0", 8) + "    }\n\n";
    const std::string preconditioner = pressure.value("preconditioner", "GAMG");
    body += "    p_rgh\n    {\n";
    if (preconditioner == "DIC") {
        body += foamEntry("solver", "PCG", 8) + foamEntry("preconditioner", "DIC", 8);
    } else {
        body += foamEntry("solver", "GAMG", 8) + foamEntry("smoother", "GaussSeidel", 8);
        notes.push_back(
            "/solver/pressure/preconditioner: p_rgh is solved by OpenFOAM's GAMG to the same "
            "tolerances (Keelson: PCG preconditioned by aggregation multigrid)");
    }
    body += foamEntry("tolerance", foamNumber(pressure.value("tolerance", 1e-7)), 8);
    body += foamEntry("relTol", foamNumber(pressure.value("relTol", 0.0)), 8);
    body += foamEntry("maxIter", std::to_string(pressure.value("maxIterations", 1000)), 8);
    body += "    }\n\n    p_rghFinal\n    {\n        $p_rgh;\n";
    body += foamEntry(
        "tolerance",
        foamNumber(pressure.value("finalTolerance", pressure.value("tolerance", 1e-7))), 8);
    body += foamEntry("relTol", foamNumber(pressure.value("finalRelTol", 0.0)), 8) + "    }\n\n";
    body += "    \"U.*\"\n    {\n" + foamEntry("solver", "smoothSolver", 8) +
            foamEntry("smoother", "symGaussSeidel", 8);
    body += foamEntry("tolerance", foamNumber(velocity.value("tolerance", 1e-6)), 8);
    body += foamEntry("relTol", foamNumber(velocity.value("relTol", 0.0)), 8);
    body += foamEntry("maxIter", std::to_string(velocity.value("maxIterations", 1000)), 8) +
            "    }\n}\n\n";
    body += "PIMPLE\n{\n";
    body += foamEntry("momentumPredictor", foamYesNo(solver.value("momentumPredictor", false)));
    body += foamEntry("nOuterCorrectors", std::to_string(solver.value("nOuterCorrectors", 1)));
    body += foamEntry("nCorrectors", std::to_string(solver.value("nCorrectors", 3)));
    body += foamEntry("nNonOrthogonalCorrectors",
                      std::to_string(solver.value("nNonOrthogonalCorrectors", 0)));
    // A closed domain fixes p's level in cell 0 at 0, as Keelson does (TwoPhasePimple.h).
    body += foamEntry("pRefCell", "0") + foamEntry("pRefValue", "0") + "}\n\n";
    body += "relaxationFactors\n{\n    equations\n    {\n        \".*\"          1;\n    }\n}\n";
    return foamDictionaryFile("system", "fvSolution", body);
}

std::string openFoamControlDict(const json& doc, FoamFormat format)
{
    const json solver = doc.value("solver", json::object());
    const json output = doc.value("output", json::object());
    const bool adjustable = solver.value("adjustTimeStep", true);
    const Scalar writeInterval = output.value("writeInterval", 0.05);
    std::string body;
    body += foamEntry("application", "interFoam", 0) + foamEntry("startFrom", "startTime", 0);
    body += foamEntry("startTime", foamNumber(solver.value("startTime", 0.0)), 0);
    body += foamEntry("stopAt", "endTime", 0);
    body += foamEntry("endTime", foamNumber(solver.value("endTime", 1.0)), 0);
    body += foamEntry("deltaT", foamNumber(solver.value("deltaT", 1e-3)), 0);
    // Keelson shortens a step to land on each write time, as adjustableRunTime does.
    body += foamEntry("writeControl", adjustable ? "adjustableRunTime" : "runTime", 0);
    body += foamEntry("writeInterval", foamNumber(writeInterval), 0);
    body += foamEntry("purgeWrite", "0", 0);
    body += foamEntry("writeFormat", format == FoamFormat::Binary ? "binary" : "ascii", 0);
    body += foamEntry("writePrecision", "10", 0) + foamEntry("writeCompression", "off", 0);
    body += foamEntry("timeFormat", "general", 0) + foamEntry("timePrecision", "10", 0);
    body += foamEntry("runTimeModifiable", "yes", 0);
    body += foamEntry("adjustTimeStep", foamYesNo(adjustable), 0);
    body += foamEntry("maxCo", foamNumber(solver.value("maxCo", 1.0)), 0);
    body += foamEntry("maxAlphaCo", foamNumber(solver.value("maxAlphaCo", 1.0)), 0);
    body += foamEntry("maxDeltaT", foamNumber(solver.value("maxDeltaT", 1.0)), 0);
    const std::string functions =
        monitorFunctions(doc.value("monitors", json::object()), writeInterval, adjustable);
    if (!functions.empty()) body += "\nfunctions\n{\n" + functions + "}\n";
    return foamDictionaryFile("system", "controlDict", body);
}

std::string openFoamTransportProperties(const json& fluids)
{
    std::string body = foamEntry("phases", "(water air)", 0) + "\n";
    for (const char* phase : {"water", "air"}) {
        const json& p = fluids.at(phase);
        const double nu = p.value("kinematicViscosity", phase[0] == 'w' ? 1e-6 : 1.48e-5);
        const double rho = p.value("density", phase[0] == 'w' ? 1000.0 : 1.0);
        body += std::string(phase) + "\n{\n" + foamEntry("transportModel", "Newtonian") +
                foamEntry("nu", foamNumber(nu)) + foamEntry("rho", foamNumber(rho)) + "}\n\n";
    }
    body += foamEntry("sigma", foamNumber(fluids.value("surfaceTension", 0.07)), 0);
    return foamDictionaryFile("constant", "transportProperties", body);
}

std::string openFoamAllrun(int ranks)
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

std::string openFoamDecomposeParDict(const PolyMesh& mesh, int ranks)
{
    const std::array<int, 3> n = decompositionSplit(mesh, ranks);
    std::string body = foamEntry("numberOfSubdomains", std::to_string(ranks), 0);
    body += foamEntry("method", "hierarchical", 0) + "\nhierarchicalCoeffs\n{\n";
    body += foamEntry("n", parenthesised(std::to_string(n[0]) + " " + std::to_string(n[1]) + " " +
                                         std::to_string(n[2])));
    body += foamEntry("delta", "0.001") + foamEntry("order", "xyz") + "}\n";
    return foamDictionaryFile("system", "decomposeParDict", body);
}

}  // namespace keelson
