#pragma once
// What the case schema says about one place of a case document, for the property editor:
// the description and SI unit (the schema writes the unit in brackets at the end of each
// description: "Time step [s]"), the JSON types, allowed words, limits, default, and for
// objects the keys it lists. Generic: it walks the schema alongside the document
// ($ref, allOf, if/then/else, and the oneOf/anyOf branch the value matches), so a new key
// in the schema appears in the editor without GUI code.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace keelson::gui {

struct PropertySchema {
    bool known = false;          // the schema describes this place
    std::string description;     // without the unit
    std::string unit;            // "m/s", "-" (dimensionless); "" when none is given
    std::vector<std::string> types;        // "number", "integer", "boolean", "string", ...
    std::vector<nlohmann::json> choices;   // enum (or const) values
    std::optional<nlohmann::json> defaultValue;
    std::optional<double> minimum, maximum;
    bool minimumExclusive = false, maximumExclusive = false;
    std::optional<std::size_t> minItems, maxItems;
    std::vector<std::string> itemTypes;    // arrays: the types of the items
    std::vector<std::string> properties;   // objects: the keys the schema lists, in order
    std::vector<std::string> required;
    bool namedMembers = false;  // an object keyed by user names (patches of boundaryConditions)

    bool allows(const std::string& type) const;
    bool isRequired(const std::string& key) const;
    // Description, unit, limits and default in a few lines, for a tooltip.
    std::string tooltip() const;
    // "> 0, ≤ 100" or "" when unlimited.
    std::string rangeText() const;
};

// The schema of the value at `pointer` in `document` (the value itself may be absent).
PropertySchema describeProperty(const nlohmann::json& document, const std::string& pointer);

// Splits "Time step [s]" into "Time step" and "s".
void splitUnit(const std::string& description, std::string& text, std::string& unit);

// A value that satisfies the schema's required keys as far as it can say (defaults where
// given, else zero, false, "", empty arrays), for a new array entry or section.
nlohmann::json skeletonValue(const nlohmann::json& document, const std::string& pointer);

}  // namespace keelson::gui
