#include "io/setup/OpenFoamExport.h"

#include <system_error>

#include <nlohmann/json.hpp>

#include "io/openfoam/FoamFileData.h"
#include "io/openfoam/FoamOutput.h"
#include "io/openfoam/PolyMeshWriter.h"
#include "io/results/ResultsLayout.h"
#include "io/setup/CaseRun.h"
#include "io/setup/OpenFoamFieldFiles.h"
#include "io/setup/OpenFoamSystemFiles.h"

namespace keelson {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using openfoam::foamDictionaryFile;
using openfoam::foamEntry;
using openfoam::FoamFormat;
using openfoam::foamNumber;
using openfoam::foamVector;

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
        throwCaseSetupError(
            caseFile, pointer,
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
        throwCaseSetupError(
            caseFile, "/motion",
            "a moving body (6-DoF motion and mesh motion) is not exported to OpenFOAM by "
            "this version; run the case in Keelson, or export it without /motion for a "
            "fixed body");
    }
    if (doc.contains("propulsion")) {
        throwCaseSetupError(
            caseFile, "/propulsion",
            "actuator disks are not exported to OpenFOAM by this version (the Hough–Ordway "
            "distribution Keelson applies is not among v1912's actuation-disk sources); "
            "remove /propulsion to export the case without them");
    }
    if (doc.contains("waveDamping")) {
        throwCaseSetupError(
            caseFile, "/waveDamping",
            "damping zones are not exported to OpenFOAM by this version; remove "
            "/waveDamping to export the case without them (its waves then reflect from "
            "the tank's sides)");
    }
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
    const std::string U = openFoamFieldFile("U", "volVectorField", "[0 1 -1 0 0 0 0]",
                                            model.U().internal(), mesh, bcs, "U", caseFile, format);
    const std::string pRgh =
        openFoamFieldFile("p_rgh", "volScalarField", "[1 -1 -2 0 0 0 0]", model.pRgh().internal(),
                          mesh, bcs, "p_rgh", caseFile, format);
    const std::string alpha =
        openFoamFieldFile(results::fieldNames::alphaOpenFoam, "volScalarField", "[0 0 0 0 0 0 0]",
                          model.alpha().internal(), mesh, bcs, "alpha", caseFile, format);

    OpenFoamExport result;
    result.cells = mesh.nCells();
    const json solver = doc.value("solver", json::object());
    const json& fluids = doc.at("fluids");
    const std::string schemes = openFoamFvSchemes(solver, result.notes);
    const std::string solution = openFoamFvSolution(solver, result.notes);

    CaseWriter out(caseDir, result);
    openfoam::writePolyMesh(mesh, caseDir / "constant" / "polyMesh", {format, false});
    for (const char* f : {"points", "faces", "owner", "neighbour", "boundary"}) {
        result.files.push_back(fs::path("constant") / "polyMesh" / f);
    }
    out.write("0/U", U);
    out.write("0/p_rgh", pRgh);
    out.write(fs::path("0") / results::fieldNames::alphaOpenFoam, alpha);

    const Vec3 g = model.gravity();
    out.write("constant/g", foamDictionaryFile("constant", "g",
                                               foamEntry("dimensions", "[0 1 -2 0 0 0 0]", 0) +
                                                   foamEntry("value", foamVector(g), 0),
                                               "uniformDimensionedVectorField"));
    // Keelson's p_rgh = p − ρ g·(x − x_ref); interFoam's p_rgh = p − ρ (g·x + |g| hRef), so
    // hRef = −g·x_ref / |g| (the height of x_ref against gravity).
    const Vec3 reference = model.settings().hydrostaticReference;
    // (+ 0.0: a reference on the origin is written 0, not -0.)
    const Scalar hRef = (g.norm() > 0 ? -g.dot(reference) / g.norm() : 0.0) + 0.0;
    out.write("constant/hRef", foamDictionaryFile("constant", "hRef",
                                                  foamEntry("dimensions", "[0 1 0 0 0 0 0]", 0) +
                                                      foamEntry("value", foamNumber(hRef), 0),
                                                  "uniformDimensionedScalarField"));
    out.write("constant/transportProperties", openFoamTransportProperties(fluids));
    out.write("constant/turbulenceProperties",
              foamDictionaryFile("constant", "turbulenceProperties",
                                 foamEntry("simulationType", "laminar", 0)));
    out.write("system/controlDict", openFoamControlDict(doc, format));
    out.write("system/fvSchemes", schemes);
    out.write("system/fvSolution", solution);
    out.write("system/decomposeParDict", openFoamDecomposeParDict(mesh, options.ranks));
    out.write("Allrun", openFoamAllrun(options.ranks), true);

    if (solver.contains("threads")) {
        result.notes.push_back("/solver/threads: not carried over (the run's MPI ranks are " +
                               std::to_string(options.ranks) + ", system/decomposeParDict)");
    }
    if (solver.contains("divergence")) {
        result.notes.push_back("/solver/divergence: interFoam has no runaway-Courant stop");
    }
    if (!doc.value("figures", json::array()).empty()) {
        result.notes.push_back(
            "/figures: not carried over (draw them with keelson-batch render "
            "after import-openfoam)");
    }
    const auto fields = doc.value("/output/fields"_json_pointer, std::vector<std::string>{});
    if (!fields.empty() && fields.size() < 4) {
        result.notes.push_back("/output/fields: interFoam writes all of its fields");
    }
    return result;
}

}  // namespace keelson
