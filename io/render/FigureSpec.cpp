#include "io/render/FigureSpec.h"

#include <charconv>
#include <stdexcept>
#include <system_error>

#include "io/render/Annotation.h"
#include "io/render/FieldAppearance.h"

namespace keelson::render {

namespace {

std::vector<std::string> split(const std::string& text, char separator)
{
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t at = text.find(separator, start);
        parts.push_back(text.substr(start, at - start));
        if (at == std::string::npos) break;
        start = at + 1;
    }
    return parts;
}

// The settings of the text form: parted at the commas outside double quotes, so that a
// quoted value may hold commas (title="KCS, Fn = 0.26").
std::vector<std::string> splitSettings(const std::string& text)
{
    std::vector<std::string> items(1);
    bool quoted = false;
    for (const char ch : text) {
        if (ch == '"') quoted = !quoted;
        if (ch == ',' && !quoted) {
            items.emplace_back();
        } else {
            items.back() += ch;
        }
    }
    if (quoted) {
        throw std::invalid_argument("figure '" + text + "': a double quote is not closed");
    }
    return items;
}

// A value without the double quotes around it, if it has them.
std::string unquoted(const std::string& value)
{
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
        return value.substr(1, value.size() - 2);
    }
    return value;
}

std::string trim(const std::string& text)
{
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

[[noreturn]] void fail(const std::string& item, const std::string& why)
{
    throw std::invalid_argument("figure '" + item + "': " + why);
}

double parseDouble(const std::string& item, const std::string& text)
{
    double value = 0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto result = std::from_chars(begin, end, value);
    if (text.empty() || result.ec != std::errc() || result.ptr != end)
        fail(item, "'" + text + "' is not a number");
    return value;
}

int parsePixels(const std::string& item, const std::string& text)
{
    int value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        value < 16 || value > 16384) {
        fail(item, "expected WIDTHxHEIGHT with each between 16 and 16384 pixels");
    }
    return value;
}

Vec3 parseVector(const std::string& item, const std::string& text)
{
    const std::vector<std::string> parts = split(text, ';');
    if (parts.size() != 3) fail(item, "expected three numbers separated by ';'");
    return Vec3(parseDouble(item, parts[0]), parseDouble(item, parts[1]),
                parseDouble(item, parts[2]));
}

std::pair<double, double> parseRange(const std::string& item, const std::string& text)
{
    const std::vector<std::string> parts = split(text, ';');
    if (parts.size() != 2) fail(item, "expected the lowest and highest value separated by ';'");
    const double low = parseDouble(item, parts[0]), high = parseDouble(item, parts[1]);
    if (!(low < high)) fail(item, "the lowest value must lie below the highest");
    return {low, high};
}

bool parseSwitch(const std::string& item, const std::string& text)
{
    if (text == "on" || text == "true" || text == "yes" || text == "1") return true;
    if (text == "off" || text == "false" || text == "no" || text == "0") return false;
    fail(item, "expected on or off");
}

}  // namespace

std::optional<FigureKind> figureKindFromString(const std::string& name)
{
    for (FigureKind k : {FigureKind::Surface, FigureKind::Slice, FigureKind::Residuals,
                         FigureKind::Forces, FigureKind::Motions, FigureKind::WaterVolume,
                         FigureKind::Monitors, FigureKind::Comparison}) {
        if (name == toString(k)) return k;
    }
    return std::nullopt;
}

const char* toString(FigureKind kind)
{
    switch (kind) {
        case FigureKind::Surface:
            return "surface";
        case FigureKind::Slice:
            return "slice";
        case FigureKind::Residuals:
            return "residuals";
        case FigureKind::Forces:
            return "forces";
        case FigureKind::Motions:
            return "motions";
        case FigureKind::WaterVolume:
            return "waterVolume";
        case FigureKind::Monitors:
            return "monitors";
        case FigureKind::Comparison:
            return "comparison";
    }
    return "surface";
}

FigureSpec parseFigureSpec(const std::string& text)
{
    FigureSpec spec;
    for (const std::string& rawItem : splitSettings(text)) {
        const std::string item = trim(rawItem);
        if (item.empty()) continue;
        const std::size_t equals = item.find('=');
        if (equals == std::string::npos) fail(item, "expected key=value");
        const std::string key = trim(item.substr(0, equals));
        const std::string value = unquoted(trim(item.substr(equals + 1)));
        ComparisonSpec& c = spec.comparison;
        if (key == "kind") {
            const auto kind = figureKindFromString(value);
            if (!kind) {
                fail(item,
                     "unknown kind; expected surface, slice, residuals, forces, motions, "
                     "waterVolume, monitors or comparison");
            }
            spec.kind = *kind;
        } else if (key == "field") {
            spec.field = fieldAppearance(value).key;  // throws for an unknown field
        } else if (key == "vectors") {
            spec.vectors = parseSwitch(item, value);
        } else if (key == "damping") {
            spec.dampingZones = parseSwitch(item, value);
        } else if (key == "camera") {
            spec.camera = cameraPresetFromString(value);
            if (!spec.camera)
                fail(item, "unknown camera; expected side, top, bow, stern, iso or fit");
        } else if (key == "time") {
            spec.time = parseDouble(item, value);
        } else if (key == "size") {
            const std::size_t x = value.find('x');
            if (x == std::string::npos) fail(item, "expected WIDTHxHEIGHT, e.g. 1600x1000");
            spec.width = parsePixels(item, value.substr(0, x));
            spec.height = parsePixels(item, value.substr(x + 1));
        } else if (key == "origin") {
            spec.sliceOrigin = parseVector(item, value);
        } else if (key == "normal") {
            if (value == "x")
                spec.sliceNormal = Vec3::UnitX();
            else if (value == "y")
                spec.sliceNormal = Vec3::UnitY();
            else if (value == "z")
                spec.sliceNormal = Vec3::UnitZ();
            else
                spec.sliceNormal = parseVector(item, value);
            if (!(spec.sliceNormal->norm() > 0)) fail(item, "the normal is zero");
        } else if (key == "range") {
            spec.colourRange = parseRange(item, value);
        } else if (key == "iso") {
            spec.isoValue = parseDouble(item, value);
            if (!(spec.isoValue > 0 && spec.isoValue < 1)) {
                fail(item, "the free surface's volume fraction must lie between 0 and 1");
            }
        } else if (key == "surfaceColour") {
            if (value == "elevation") {
                spec.surfaceField.clear();
            } else {
                spec.surfaceField = fieldAppearance(value).key;  // throws for an unknown field
                // On the surface alpha is the iso value itself: nothing to show.
                if (spec.surfaceField == "alpha") {
                    fail(item, "expected elevation, U, p or p_rgh");
                }
            }
        } else if (key == "walls") {
            if (value == "plain") {
                spec.wallField.clear();
            } else if (value == "yPlus" || value == "wallShearStress") {
                spec.wallField = value;
            } else {
                fail(item, "expected plain, yPlus or wallShearStress");
            }
        } else if (key == "columns") {
            spec.columns.clear();
            for (const std::string& column : split(value, ';')) {
                if (!trim(column).empty()) spec.columns.push_back(trim(column));
            }
        } else if (key == "title") {
            spec.title = value;
        } else if (key == "computed") {
            c.computedFile = value;
        } else if (key == "x") {
            c.xColumn = value;
        } else if (key == "y") {
            c.yColumn = value;
        } else if (key == "reference") {
            c.referenceFile = value;
        } else if (key == "refx") {
            c.referenceX = value;
        } else if (key == "refy") {
            c.referenceY = value;
        } else if (key == "where") {
            const std::size_t eq = value.find('=');
            if (eq == std::string::npos) fail(item, "expected where=COLUMN=VALUE");
            c.whereColumn = trim(value.substr(0, eq));
            c.whereValue = parseDouble(item, trim(value.substr(eq + 1)));
            c.hasWhere = true;
        } else if (key == "label") {
            c.label = value;
        } else if (key == "reflabel") {
            c.referenceLabel = value;
        } else if (key == "xlabel") {
            c.xLabel = value;
        } else if (key == "ylabel") {
            c.yLabel = value;
        } else {
            fail(item, "unknown key '" + key + "'");
        }
    }
    if (spec.kind == FigureKind::Comparison) {
        ComparisonSpec& c = spec.comparison;
        if (c.computedFile.empty() || c.xColumn.empty() || c.yColumn.empty()) {
            fail(text, "a comparison needs computed=FILE, x=COLUMN and y=COLUMN");
        }
        if (c.referenceX.empty()) c.referenceX = c.xColumn;
        if (c.referenceY.empty()) c.referenceY = c.yColumn;
    }
    if (spec.kind == FigureKind::Monitors && spec.columns.empty()) {
        fail(text, "kind=monitors needs columns=NAME;NAME...");
    }
    // One colour bar: a slice's field and coloured walls would share it.
    if (!spec.wallField.empty() && spec.kind != FigureKind::Surface) {
        fail(text, "walls=" + spec.wallField +
                       " colours the walls of a surface figure (kind=surface): a slice's "
                       "colour bar is its field's");
    }
    return spec;
}

std::string defaultFigureName(const FigureSpec& spec)
{
    std::string name = toString(spec.kind);
    if (spec.kind == FigureKind::Slice) name += "_" + spec.field;
    if (spec.time && (spec.kind == FigureKind::Surface || spec.kind == FigureKind::Slice)) {
        name += "_t" + formatTime(*spec.time);
    }
    return name;
}

}  // namespace keelson::render
