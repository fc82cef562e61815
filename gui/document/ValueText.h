#pragma once
// A case value as the property editor shows it in one line, and back: numbers in their
// shortest exact form, vectors as "0, -9.81, 0", words bare. Parsing follows the schema's
// type, so "1e-6" becomes a number and "0 -9.81 0" a vector of three numbers.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "gui/document/SchemaProperty.h"

namespace keelson::gui {

std::string formatValue(const nlohmann::json& value);

struct ParsedValue {
    std::optional<nlohmann::json> value;
    std::string reason;  // why the text is not a value of the schema's type
};

ParsedValue parseValue(const std::string& text, const PropertySchema& schema);

}  // namespace keelson::gui
