#pragma once
// The OpenFOAM commands of keelson-batch.
//
// keelson-batch export-openfoam CASE.json DIR [--ranks N] [--binary]: the case as an
// interFoam case of OpenFOAM v1912 in the new folder DIR (io/setup/OpenFoamExport.h), with
// a decomposeParDict and an Allrun script for N MPI ranks (default 1). Prints what it wrote
// and what differs or is not carried over.
//
// Exit statuses: those of the case file (3-11), 2 when DIR exists and is not empty or a
// file cannot be written, 12 when the case cannot be set up or has no interFoam
// equivalent (a moving body, actuator disks, damping zones).

#include <string>
#include <vector>

namespace keelson::batch {

int exportOpenFoamCommand(const std::vector<std::string>& args);

// keelson-batch import-openfoam FOAMCASE RESULTS [--name NAME]: an interFoam run's time
// folders as a Keelson results folder (io/results/OpenFoamResults.h) in the new folder
// RESULTS, the case named NAME (default: FOAMCASE's folder name), for `render`, ParaView
// and the GUI. Exit status 2 when the case cannot be read or RESULTS is not empty.
int importOpenFoamCommand(const std::vector<std::string>& args);

}  // namespace keelson::batch
