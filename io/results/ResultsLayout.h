#pragma once
// The layout of a Keelson results folder (DESIGN.md, Interfaces). Writers (the batch run,
// the GUI) and readers (figures, the GUI's time slider) agree on it through these
// functions only.
//
//   <results>/
//     <case>.json                          copy of the case file (written by the runner)
//     log.txt                              the run's log
//     monitors.csv                         time series, one row per time step (below)
//     fields/<case>.pvd                    collection of the cell fields (ParaView opens it)
//     fields/<case>_<NNNNNN>.vtu           cells + cell fields of write number NNNNNN
//     fields/<case>.boundary.pvd           collection of the boundary patches
//     fields/<case>.boundary_<NNNNNN>.vtp  boundary faces but the empty patches' + "patch"
//                                          index + face fields
//     figures/<name>.png                   figures
//
// Cell field names (VTU cell data): "alpha" (water volume fraction, also read as
// "alpha.water"), "U" (m/s), "p" (Pa), "p_rgh" (Pa), "k", "omega", "nut".
// Boundary face fields (VTP cell data) besides those: on meshes with wall patches
// "wallShearStress" (Pa, the fluid's traction on the wall) and "yPlus" (-), zero off the
// walls (solver/forces/WallShear.h).
//
// monitors.csv: comma-separated; '#' starts a comment line; the first other line is the
// header; every header reads "name [unit]" ("[-]" when dimensionless); the first column is
// "time [s]". Monitor groups are told apart by a prefix ending in ':':
//   residual:<equation> [-]         initial residual of each solved equation (log plot)
//   force:<body>.<component> [N]    e.g. force:hull.Fx [N]
//   moment:<body>.<component> [N m]
//   motion:<body>.<dof> [m] or [deg] e.g. motion:hull.heave [m], motion:hull.pitch [deg]
//   probe:<name> [unit]
// and unprefixed scalars such as "deltaT [s]", "Courant [-]", "waterVolume [m^3]".

#include <filesystem>
#include <string>

namespace keelson::results {

std::filesystem::path fieldsDirectory(const std::filesystem::path& resultsDir);
std::filesystem::path cellCollectionFile(const std::filesystem::path& resultsDir,
                                         const std::string& caseName);
std::filesystem::path boundaryCollectionFile(const std::filesystem::path& resultsDir,
                                             const std::string& caseName);
// File names (relative to fieldsDirectory) of write number `writeIndex`.
std::string cellFileName(const std::string& caseName, int writeIndex);
std::string boundaryFileName(const std::string& caseName, int writeIndex);
std::filesystem::path monitorsFile(const std::filesystem::path& resultsDir);
std::filesystem::path figuresDirectory(const std::filesystem::path& resultsDir);

// The case name of a results folder: the stem of the one cell collection in fields/.
// Throws std::runtime_error when there is none or more than one.
std::string findCaseName(const std::filesystem::path& resultsDir);

namespace fieldNames {
inline constexpr const char* alpha = "alpha";
inline constexpr const char* alphaOpenFoam = "alpha.water";
inline constexpr const char* velocity = "U";
inline constexpr const char* pressure = "p";
inline constexpr const char* pressureRgh = "p_rgh";
}  // namespace fieldNames

}  // namespace keelson::results
