#pragma once
// A Keelson case written as an interFoam case of OpenFOAM v1912, for runs bigger than one
// machine (DESIGN.md: "the same case is exported to OpenFOAM and run there with MPI").
//
// The case is set up as for a run (CaseRun, nothing written), so OpenFOAM starts from
// Keelson's own state: the mesh as a polyMesh, the initial α, U and p_rgh cell by cell
// (no setFields: a volume-fraction fill or a hydrostatic p_rgh arrive as computed), the
// boundary conditions, fluids, gravity and hydrostatic reference (constant/hRef), time
// controls, schemes, PIMPLE, MULES and linear-solver settings, the probes and monitor
// lines as function objects, a decomposeParDict for `ranks` MPI ranks (hierarchical cuts
// along the mesh's longest directions) and an Allrun script. What has no interFoam equivalent here
// (a moving body, actuator disks, damping zones) is refused before anything is written, naming the
// case file and the JSON pointer; settings that only steer Keelson (threads, figures, output
// folder) are listed in the summary as not carried over.
//
// Where the two codes differ by design, the export takes interFoam's nearest setting and
// says so in the summary: the pressure solve is OpenFOAM's GAMG (Keelson's PCG with an
// aggregation-multigrid preconditioner reaches the same tolerances by other iterations),
// and a limited scheme for U limits the vector as a whole in OpenFOAM, each component in
// Keelson.
//
// Example:
//   const nlohmann::json doc = loadCase("damBreak.json");
//   const OpenFoamExport result = exportToOpenFoam(doc, "damBreak.json", "damBreakFoam");
//   // then, with OpenFOAM's environment: damBreakFoam/Allrun

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "io/openfoam/FoamInput.h"

namespace keelson {

struct OpenFoamExportOptions {
    openfoam::FoamFormat format = openfoam::FoamFormat::Ascii;  // mesh and fields
    int ranks = 1;  // MPI ranks of decomposeParDict and Allrun (1: a serial run)
    std::function<void(const std::string&)> log;  // set-up lines (may be empty)
};

struct OpenFoamExport {
    std::vector<std::filesystem::path> files;  // written, relative to the case folder
    std::vector<std::string> notes;            // what differs or is not carried over
    int cells = 0;
};

// Writes the interFoam case into `caseDir`, which must not exist or be empty (no earlier
// run's results are overwritten or left beside the new case).
// Throws CaseSetupError (io/setup/CaseRun.h) for a case that cannot be set up or has no
// interFoam equivalent, and std::runtime_error naming the file when writing fails.
OpenFoamExport exportToOpenFoam(const nlohmann::json& caseDocument,
                                const std::filesystem::path& caseFile,
                                const std::filesystem::path& caseDir,
                                const OpenFoamExportOptions& options = {});

}  // namespace keelson
