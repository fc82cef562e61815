#pragma once
// How a result field is named and labelled in figures: "alpha", "U" (drawn as |U|), "p",
// "p_rgh", and the elevation of the free surface.

#include <optional>
#include <string>
#include <vector>

namespace keelson::render {

struct FieldAppearance {
    std::string key;                      // as asked for: "alpha", "U", "p", "p_rgh"
    std::vector<std::string> arrayNames;  // VTU cell arrays that hold it, in preference order
    std::string label;                    // colour-bar title, e.g. "|U| [m/s]" (short: it sits
                                          // above the bar, in the bar's column)
    bool magnitude = false;               // a vector drawn by its magnitude
    // A fixed colour range (alpha: [0, 1]); otherwise the range of the drawn values.
    std::optional<std::pair<double, double>> fixedRange;
};

// Throws std::invalid_argument listing the known fields when `key` is none of them.
// "|U|" and "magU" are accepted for "U".
FieldAppearance fieldAppearance(const std::string& key);

// The label of elevation along the vertical (against gravity).
std::string elevationLabel();

}  // namespace keelson::render
