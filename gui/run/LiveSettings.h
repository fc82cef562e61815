#pragma once
// Which case edits may be made while the case runs. The running solver has its own copy
// of the case, so an edit either
//  - does not concern the solver (the description): accepted, nothing to apply;
//  - is an iteration control of the PIMPLE loop or a linear-solver tolerance, which the
//    algorithm reads afresh every time step: accepted and applied at the next step;
//  - changes anything else (mesh, fluids, boundary conditions, time range, outputs...),
//    which the run was built from: refused with a message, until the run stops.
// momentumPredictor is refused although the algorithm could switch it: the monitors file
// chose its residual columns at the start.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace keelson {
struct PimpleSettings;
}

namespace keelson::gui {

enum class LiveEdit { NotForSolver, NextStep, Refused };

LiveEdit classifyLiveEdit(const std::string& pointer);

// The NextStep pointers at or under `pointer` ("/solver/alpha" gives its four settings), for
// an edit that replaced a whole section.
std::vector<std::string> liveSettingsUnder(const std::string& pointer);

// Why an edit at `pointer` is refused during a run (empty when it is not).
std::string liveEditRefusal(const std::string& pointer);

// Applies a NextStep edit. Throws std::invalid_argument for a pointer that is not one, or
// a value of the wrong type.
void applyLiveSetting(PimpleSettings& settings, const std::string& pointer,
                      const nlohmann::json& value);

}  // namespace keelson::gui
