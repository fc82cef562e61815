#pragma once
// keelson-batch hydrostatics CASE.json: the hydrostatic table (curves against draft) of
// the case's hull surface, from /geometry/surfaces, as CSV plus a short table on stdout;
// with --mass, --lcg and --kg also the free-floating draft and trim. Trim, heel, KG, mass,
// LCG and the draft range default to the case's /hydrostatics; the options override them.
//
// Exit statuses beyond the case-file ones (CaseProblem.h; main.cpp's --help lists all):
//   15  a surface file exists but cannot be imported (truncated, unreadable, no triangles)
//   16  the hull cannot carry hydrostatics (not closed: open or non-manifold edges)
//   17  no free-floating equilibrium (the mass sinks the hull, or Newton does not converge)
// A missing /geometry section is 5 (missing key), a surface file that does not exist 2,
// drafts outside the hull's depth 8, an unknown --hull name 9.

#include <string>
#include <vector>

#include "io/ship/HullFromCase.h"

namespace keelson::batch {

int hydrostaticsCommand(const std::vector<std::string>& args);

// The exit status of a hull that cannot be set up (above; shared with the domain command).
int hullSetupExitStatus(HullSetupError::Reason reason);

}  // namespace keelson::batch
