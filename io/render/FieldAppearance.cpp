#include "io/render/FieldAppearance.h"

#include <stdexcept>

#include "io/results/ResultsLayout.h"

namespace keelson::render {

FieldAppearance fieldAppearance(const std::string& key)
{
    namespace names = results::fieldNames;
    // Built by construction rather than assignment: GCC 12 at -O3 reports a spurious
    // -Wrestrict for std::string = "literal" (GCC bug 105329).
    if (key == "alpha" || key == names::alphaOpenFoam) {
        return {"alpha",
                {names::alpha, names::alphaOpenFoam},
                "\u03b1 (water) [-]",
                false,
                std::make_pair(0.0, 1.0)};
    }
    if (key == "U" || key == "|U|" || key == "magU") {
        return {"U", {names::velocity}, "|U| [m/s]", true, std::nullopt};
    }
    if (key == "p") return {"p", {names::pressure}, "p [Pa]", false, std::nullopt};
    if (key == "p_rgh") {
        return {"p_rgh", {names::pressureRgh}, "p_rgh [Pa]", false, std::nullopt};
    }
    throw std::invalid_argument("figure: unknown field '" + key +
                                "'; the fields that can be drawn are alpha, U, p, p_rgh");
}

std::string elevationLabel()
{
    return "elevation [m]";
}

}  // namespace keelson::render
