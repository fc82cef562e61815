#pragma once
// The dictionaries and script of an export to OpenFOAM (io/setup/OpenFoamExport.h), from
// the case document: controlDict (time controls, write times, the probes, water volume
// and monitor lines as function objects), fvSchemes, fvSolution (MULES, the linear
// solvers, PIMPLE), transportProperties, decomposeParDict and Allrun. fvSchemes and
// fvSolution add to `notes` where interFoam's setting differs from Keelson's by design.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "io/openfoam/FoamInput.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

std::string openFoamControlDict(const nlohmann::json& caseDocument, openfoam::FoamFormat format);
std::string openFoamFvSchemes(const nlohmann::json& solver, std::vector<std::string>& notes);
std::string openFoamFvSolution(const nlohmann::json& solver, std::vector<std::string>& notes);
std::string openFoamTransportProperties(const nlohmann::json& fluids);
// Hierarchical cuts into `ranks` parts along the mesh's longest directions, never across
// the single cell layer of a 2D or axisymmetric mesh.
std::string openFoamDecomposeParDict(const PolyMesh& mesh, int ranks);
// Runs checkMesh and interFoam (decomposePar, mpirun and reconstructPar for ranks > 1),
// each tool's output in log.<tool>, with Debian's OpenFOAM environment when none is set.
std::string openFoamAllrun(int ranks);

}  // namespace keelson
