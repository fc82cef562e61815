#include "app/batch/OpenFoamCommands.h"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "app/batch/BatchCommands.h"
#include "app/batch/CommandOptions.h"
#include "io/case/CaseFile.h"
#include "io/results/OpenFoamResults.h"
#include "io/results/ResultsLayout.h"
#include "io/setup/CaseRun.h"
#include "io/setup/OpenFoamExport.h"

namespace keelson::batch {

namespace {

namespace fs = std::filesystem;
constexpr int kExitFile = 2;
constexpr int kExitSetup = 12;

}  // namespace

int exportOpenFoamCommand(const std::vector<std::string>& args)
{
    fs::path caseFile, dir;
    OpenFoamExportOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--ranks") {
            options.ranks = parseCount("--ranks", takeValue(args, i));
        } else if (args[i] == "--binary") {
            options.format = openfoam::FoamFormat::Binary;
        } else if (!args[i].empty() && args[i][0] == '-') {
            throw UsageError("unknown option " + args[i]);
        } else if (caseFile.empty()) {
            caseFile = args[i];
        } else if (dir.empty()) {
            dir = args[i];
        } else {
            throw UsageError("export-openfoam takes a case file and a folder");
        }
    }
    if (dir.empty()) throw UsageError("export-openfoam takes a case file and a folder");
    options.log = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
    try {
        const nlohmann::json doc = loadCase(caseFile);
        const OpenFoamExport result = exportToOpenFoam(doc, caseFile, dir, options);
        std::printf("%s: %d cells written as an interFoam case (OpenFOAM v1912) in %s\n",
                    caseFile.string().c_str(), result.cells, dir.string().c_str());
        for (const fs::path& f : result.files) std::printf("  %s\n", f.string().c_str());
        for (const std::string& note : result.notes) std::printf("note: %s\n", note.c_str());
        std::printf("run it: %s\n", (dir / "Allrun").string().c_str());
        return 0;
    } catch (const CaseError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return e.exitCode();
    } catch (const CaseSetupError& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return kExitSetup;
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return kExitFile;
    }
}

int importOpenFoamCommand(const std::vector<std::string>& args)
{
    fs::path foamCase, resultsDir;
    std::string name;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--name") {
            name = takeValue(args, i);
        } else if (!args[i].empty() && args[i][0] == '-') {
            throw UsageError("unknown option " + args[i]);
        } else if (foamCase.empty()) {
            foamCase = args[i];
        } else if (resultsDir.empty()) {
            resultsDir = args[i];
        } else {
            throw UsageError("import-openfoam takes an OpenFOAM case folder and a results folder");
        }
    }
    if (resultsDir.empty()) {
        throw UsageError("import-openfoam takes an OpenFOAM case folder and a results folder");
    }
    if (name.empty()) {
        // The folder's own name, also when given as "dir/".
        const fs::path folder = fs::absolute(foamCase).lexically_normal();
        name = (folder.has_filename() ? folder : folder.parent_path()).filename().string();
    }
    try {
        const results::OpenFoamResults r = results::importOpenFoamResults(
            foamCase, resultsDir, name,
            [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); });
        std::string fields;
        for (const std::string& f : r.fields) {
            if (!fields.empty()) fields += ", ";
            fields += f;
        }
        std::printf("%s: %zu snapshots from t = %g to %g s (%s) of %d cells\n",
                    foamCase.string().c_str(), r.times.size(), r.times.front(), r.times.back(),
                    fields.c_str(), r.cells);
        std::printf("fields:   %s\n",
                    results::cellCollectionFile(resultsDir, name).string().c_str());
        if (r.waterVolumeRows > 0) {
            std::printf("monitors: %s (waterVolume, %d rows)\n",
                        results::monitorsFile(resultsDir).string().c_str(), r.waterVolumeRows);
        }
        return 0;
    } catch (const std::runtime_error& e) {
        std::fprintf(stderr, "keelson-batch: %s\n", e.what());
        return kExitFile;
    }
}

}  // namespace keelson::batch
