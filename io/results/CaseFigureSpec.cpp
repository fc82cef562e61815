#include "io/results/CaseFigureSpec.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace keelson::results {

namespace fs = std::filesystem;

namespace {

// The monitors column a case figure's series name refers to: the name itself, or the
// column whose name after its group prefix ("gauge:", "front:", "probe:") is the name.
std::string seriesColumn(const std::string& name, const fs::path& monitorsFile)
{
    std::ifstream in(monitorsFile);
    std::string header;
    while (std::getline(in, header) && !header.empty() && header[0] == '#') {
    }
    std::stringstream columns(header);
    std::string column;
    while (std::getline(columns, column, ',')) {
        const std::string bare = column.substr(0, column.find(" ["));
        if (bare == name) return name;
        const auto colon = bare.find(':');
        if (colon != std::string::npos && bare.substr(colon + 1) == name) return bare;
    }
    return name;  // the renderer names the columns there are
}

// A value of the text form: in double quotes when it holds a comma (commas part the
// settings); a double quote cannot be carried.
std::string carried(const nlohmann::json& figure, const std::string& what, const std::string& value)
{
    if (value.find('"') != std::string::npos) {
        throw std::invalid_argument("figure '" + figure.value("name", std::string("figure")) +
                                    "': the " + what + " '" + value +
                                    "' has a double quote, which a figure's settings cannot carry");
    }
    // The text form parts its settings at commas outside double quotes.
    return value.find(',') == std::string::npos ? value : '"' + value + '"';
}

// x;y;z, numbers as JSON writes them (shortest round trip).
std::string numbers(const nlohmann::json& list)
{
    std::ostringstream text;
    for (std::size_t i = 0; i < list.size(); ++i) text << (i ? ";" : "") << list[i].dump();
    return text.str();
}

}  // namespace

bool isFieldView(const nlohmann::json& figure)
{
    const std::string kind = figure.value("kind", "slice");
    return kind == "slice" || kind == "freeSurface";
}

fs::path comparisonReferenceFile(const nlohmann::json& figure, const fs::path& caseFile)
{
    const fs::path file = figure.at("reference").at("file").get<std::string>();
    return file.is_absolute() ? file : fs::absolute(caseFile).parent_path() / file;
}

std::string caseFigureSpecText(const nlohmann::json& figure, double time,
                               const fs::path& monitorsFile, const fs::path& caseFile)
{
    const std::string kind = figure.value("kind", "slice");
    std::ostringstream s;
    if (kind == "freeSurface") {
        s << "kind=surface";
    } else if (kind == "timeSeries") {
        s << "kind=monitors";
    } else {
        s << "kind=" << kind;
    }
    // A free surface is coloured by its elevation: the entry's field colours slices only.
    if (figure.contains("field") && kind == "slice") {
        s << ",field=" << figure["field"].get<std::string>();
    }
    if (figure.contains("camera")) s << ",camera=" << figure["camera"].get<std::string>();
    if (figure.contains("size")) {
        s << ",size=" << figure["size"][0].get<int>() << "x" << figure["size"][1].get<int>();
    }
    if (figure.contains("slice") && isFieldView(figure)) {
        s << ",origin=" << numbers(figure["slice"]["origin"])
          << ",normal=" << numbers(figure["slice"]["normal"]);
    }
    if (figure.contains("colourRange") && isFieldView(figure)) {
        s << ",range=" << numbers(figure["colourRange"]);
    }
    if (figure.contains("dampingZones") && isFieldView(figure)) {
        s << ",damping=" << (figure["dampingZones"].get<bool>() ? "on" : "off");
    }
    if (figure.contains("surfaceColour") && kind == "freeSurface") {
        s << ",surfaceColour=" << figure["surfaceColour"].get<std::string>();
    }
    if (figure.contains("walls") && kind == "freeSurface") {
        s << ",walls=" << figure["walls"].get<std::string>();
    }
    if (figure.contains("isoValue") && kind == "freeSurface") {
        s << ",iso=" << figure["isoValue"].dump();
    }
    if (kind == "comparison") {
        const nlohmann::json& reference = figure.at("reference");
        const std::string series = figure.at("series").at(0).get<std::string>();
        s << ",computed=" << carried(figure, "monitors file", fs::absolute(monitorsFile).string())
          << ",x=time,y=" << carried(figure, "series", seriesColumn(series, monitorsFile))
          << ",label=" << carried(figure, "series", series) << ",reference="
          << carried(figure, "reference file", comparisonReferenceFile(figure, caseFile).string())
          << ",refx="
          << carried(figure, "reference column", reference.at("xColumn").get<std::string>())
          << ",refy="
          << carried(figure, "reference column", reference.at("yColumn").get<std::string>());
        if (reference.contains("label")) {
            s << ",reflabel="
              << carried(figure, "reference label", reference["label"].get<std::string>());
        }
    } else if (figure.contains("series")) {
        s << ",columns=";
        bool first = true;
        for (const auto& c : figure["series"]) {
            s << (first ? "" : ";") << seriesColumn(c.get<std::string>(), monitorsFile);
            first = false;
        }
    }
    if (isFieldView(figure)) s << ",time=" << time;
    return s.str();
}

}  // namespace keelson::results
