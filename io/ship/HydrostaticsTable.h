#pragma once
// The hydrostatic curves as a table (issue 8, items 3 and 5): the columns, with their
// headers and units, that keelson-batch hydrostatics writes as CSV and prints, and that
// the GUI's hydrostatics panel shows, so both say the same.

#include <filesystem>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "solver/geometry/HydrostaticHull.h"

namespace keelson {

struct HydrostaticsColumn {
    const char* header;  // "name [unit]", as in the CSV
    const char* label;   // short heading of the printed table; "" when not printed
    Scalar (*value)(const HydrostaticProperties&);
    bool needsKg;        // GM_T, GM_L: only when KG is given
};

// The drafts of the hydrostatic curves: the case's /hydrostatics/drafts {from, to, step},
// else ten drafts from a tenth of the hull's depth (keel to the top of its bounding box) to
// the full depth. keelson-batch hydrostatics (without --drafts) and the GUI's panel both
// take them from here. Throws std::invalid_argument, starting "/hydrostatics/drafts: ", when
// a draft would lie outside (0, depth] or the range holds more than maxHydrostaticDrafts.
ScalarList hydrostaticDrafts(const nlohmann::json& caseDocument, const HydrostaticHull& hull);

// from, from + step, ... up to `to` (kept when (to - from)/step is an integer up to
// round-off), each checked to lie within (0, depth]. Throws std::invalid_argument with the
// reason (no "where": the caller names the case entry or the option).
ScalarList hydrostaticDraftRange(Scalar from, Scalar to, Scalar step, Scalar depth);

// A table a person reads, not a sweep.
inline constexpr long maxHydrostaticDrafts = 10000;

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
