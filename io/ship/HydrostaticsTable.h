#pragma once
// The hydrostatic curves as a table (issue 8, items 3 and 5): the columns, with their
// headers and units, that keelson-batch hydrostatics writes as CSV and prints, and that
// the GUI's hydrostatics panel shows, so both say the same.

#include <filesystem>
#include <vector>

#include "solver/geometry/HydrostaticHull.h"

namespace keelson {

struct HydrostaticsColumn {
    const char* header;  // "name [unit]", as in the CSV
    const char* label;   // short heading of the printed table; "" when not printed
    Scalar (*value)(const HydrostaticProperties&);
    bool needsKg;        // GM_T, GM_L: only when KG is given
};

// draft, trim, heel, volume, mass, LCB, TCB, VCB, KB, A_wp, LCF, S, L_wl, B_wl, T_max,
// A_M, C_b, C_p, C_m, C_wp, BM_T, BM_L, KM_T, KM_L, GM_T, GM_L (angles in degrees).
const std::vector<HydrostaticsColumn>& hydrostaticsColumns();

// A value as the table shows it: round-off residues of exact zeros (an LCB of 1e-17 m on a
// symmetric hull) become 0; `scale` is the hull's size (bounding-box diagonal) [m].
Scalar tableValue(Scalar value, Scalar scale);

// Writes the rows as CSV (one header line, %.12g); the GM columns only with `withKg`.
// Throws std::runtime_error naming the file when it cannot be written.
void writeHydrostaticsCsv(const std::filesystem::path& file,
                          const std::vector<HydrostaticProperties>& rows, bool withKg,
                          Scalar scale);

}  // namespace keelson
