#pragma once
// An OpenFOAM interFoam run read back as a Keelson results folder (DESIGN.md: a case run in
// OpenFOAM "comes back into Keelson"), so that `keelson-batch render`, ParaView and the GUI
// show it as they show Keelson's own runs.
//
// From the case folder: the mesh (constant/polyMesh), gravity (constant/g) and, from every
// time folder holding alpha.water, the cell fields alpha, U, p_rgh and p that are there
// (ASCII or binary, compressed or not; io/openfoam/FieldReader.h), written as one snapshot
// each in time order, on the points of that time where a moving mesh wrote them
// (TIME/polyMesh/points). The boundary snapshots carry the patches' own face values
// (their `value` entries) and, where a condition writes none, the face's cell value. When the run
// wrote the water volume (the `waterVolume` function object an export adds:
// postProcessing/waterVolume) it becomes the waterVolume column of monitors.csv. A run still
// decomposed into processor folders is refused with the command that reconstructs it.
//
// Example:
//   importOpenFoamResults("damBreakFoam", "results/damBreakFoam", "damBreak", log);

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace keelson::results {

struct OpenFoamResults {
    int cells = 0;
    std::vector<double> times;        // the snapshots written, in order
    std::vector<std::string> fields;  // Keelson's names of the fields found
    int waterVolumeRows = 0;          // rows of monitors.csv (0: none written)
};

// Writes into `resultsDir`, which must not exist or be empty (nothing is overwritten).
// Throws std::runtime_error naming the folder or file and the reason, and then leaves no
// half-written results folder.
OpenFoamResults importOpenFoamResults(const std::filesystem::path& foamCase,
                                      const std::filesystem::path& resultsDir,
                                      const std::string& caseName,
                                      const std::function<void(const std::string&)>& log = {});

}  // namespace keelson::results
