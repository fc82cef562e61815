#pragma once
// keelson-batch hydrostatics CASE.json: the hydrostatic table (curves against draft) of
// the case's hull surface, from /geometry/surfaces, as CSV plus a short table on stdout;
// with --mass, --lcg and --kg also the free-floating draft and trim.
//
// Exit statuses beyond the case-file ones (CaseProblem.h; main.cpp's --help lists all):
//   15  a surface file exists but cannot be imported (truncated, unreadable, no triangles)
//   16  the hull cannot carry hydrostatics (not closed: open or non-manifold edges)
//   17  no free-floating equilibrium (the mass sinks the hull, or Newton does not converge)
// A missing /geometry section is 5 (missing key), a surface file that does not exist 2,
// drafts outside the hull's depth 8, an unknown --hull name 9.

#include <string>
#include <vector>

namespace keelson::batch {

int hydrostaticsCommand(const std::vector<std::string>& args);

}  // namespace keelson::batch
