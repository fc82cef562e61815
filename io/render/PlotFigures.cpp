#include "io/render/PlotFigures.h"

#include <map>
#include <stdexcept>

namespace keelson::render {

namespace {

using results::CsvColumn;
using results::CsvTable;

std::string prefixOf(const std::string& name)
{
    const std::size_t colon = name.find(':');
    return colon == std::string::npos ? "" : name.substr(0, colon);
}

std::string withoutPrefix(const std::string& name)
{
    const std::size_t colon = name.find(':');
    return colon == std::string::npos ? name : name.substr(colon + 1);
}

std::string headerList(const CsvTable& table)
{
    std::string list;
    for (const CsvColumn& c : table.columns) list += (list.empty() ? "'" : ", '") + c.header + "'";
    return list;
}

std::string withUnit(const std::string& quantity, const std::string& unit)
{
    return quantity + " [" + (unit.empty() ? "-" : unit) + "]";
}

}  // namespace

ChartFigure monitorFigure(const CsvTable& monitors, const FigureSpec& spec,
                          const std::string& caseName)
{
    if (monitors.columns.size() < 2) {
        throw std::invalid_argument(monitors.source.string() +
                                    ": a monitors file needs a time column and at least one more");
    }
    const CsvColumn& time = monitors.columns.front();
    std::vector<const CsvColumn*> chosen;
    std::string what;
    const auto choosePrefixed = [&](std::initializer_list<const char*> prefixes) {
        for (const CsvColumn& c : monitors.columns) {
            for (const char* prefix : prefixes) {
                if (prefixOf(c.name) == prefix) chosen.push_back(&c);
            }
        }
    };
    switch (spec.kind) {
        case FigureKind::Residuals:
            choosePrefixed({"residual"});
            what = "residuals";
            break;
        case FigureKind::Forces:
            choosePrefixed({"force", "moment"});
            what = "forces";
            break;
        case FigureKind::Motions:
            choosePrefixed({"motion"});
            what = "motions";
            break;
        case FigureKind::WaterVolume:
            if (const CsvColumn* c = monitors.find("waterVolume")) chosen.push_back(c);
            what = "water volume";
            break;
        case FigureKind::Monitors:
            for (const std::string& name : spec.columns) chosen.push_back(&monitors.column(name));
            what = "monitors";
            break;
        default:
            throw std::invalid_argument("monitorFigure: not a monitors figure kind");
    }
    if (chosen.empty()) {
        throw std::invalid_argument(monitors.source.string() + " has no " + what +
                                    " columns (see ResultsLayout.h); its columns are " +
                                    headerList(monitors));
    }

    // One panel per unit, in the order the units first appear.
    std::vector<std::string> units;
    std::map<std::string, std::vector<const CsvColumn*>> byUnit;
    for (const CsvColumn* c : chosen) {
        if (!byUnit.count(c->unit)) units.push_back(c->unit);
        byUnit[c->unit].push_back(c);
    }
    ChartFigure figure;
    figure.title = spec.title.empty() ? caseName + " \u2014 " + what : spec.title;
    for (const std::string& unit : units) {
        const std::vector<const CsvColumn*>& columns = byUnit[unit];
        ChartPanel panel;
        panel.xLabel = time.header;
        panel.logY = spec.kind == FigureKind::Residuals;
        if (spec.kind == FigureKind::Residuals) {
            panel.yLabel = withUnit("initial residual", unit);
        } else if (columns.size() == 1) {
            panel.yLabel = withUnit(withoutPrefix(columns.front()->name), unit);
        } else {
            const std::string group = prefixOf(columns.front()->name);
            panel.yLabel = withUnit(group.empty() ? what : group, unit);
        }
        for (const CsvColumn* c : columns) {
            panel.lines.push_back({withoutPrefix(c->name), time.values, c->values});
        }
        figure.panels.push_back(std::move(panel));
    }
    return figure;
}

ChartFigure comparisonFigure(const ComparisonSpec& spec, const std::filesystem::path& baseDir,
                             const std::string& title)
{
    const auto resolve = [&](const std::string& file) {
        const std::filesystem::path path(file);
        return path.is_absolute() ? path : baseDir / path;
    };
    const CsvTable computed = results::readCsv(resolve(spec.computedFile));
    const CsvColumn& x = computed.column(spec.xColumn);
    const CsvColumn& y = computed.column(spec.yColumn);

    ChartPanel panel;
    panel.xLabel = spec.xLabel.empty() ? x.header : spec.xLabel;
    panel.yLabel = spec.yLabel.empty() ? y.header : spec.yLabel;
    panel.lines.push_back(
        {spec.label.empty() ? resolve(spec.computedFile).stem().string() : spec.label, x.values,
         y.values});
    if (!spec.referenceFile.empty()) {
        const CsvTable reference = results::readCsv(resolve(spec.referenceFile));
        const CsvColumn& rx = reference.column(spec.referenceX);
        const CsvColumn& ry = reference.column(spec.referenceY);
        Series points;
        points.name = spec.referenceLabel.empty() ? resolve(spec.referenceFile).stem().string()
                                                  : spec.referenceLabel;
        const CsvColumn* where = spec.hasWhere ? &reference.column(spec.whereColumn) : nullptr;
        for (std::size_t i = 0; i < reference.rowCount(); ++i) {
            if (where && where->values[i] != spec.whereValue) continue;
            points.x.push_back(rx.values[i]);
            points.y.push_back(ry.values[i]);
        }
        if (points.x.empty()) {
            throw std::invalid_argument(reference.source.string() + ": no row has " +
                                        spec.whereColumn + " = " + std::to_string(spec.whereValue));
        }
        panel.points.push_back(std::move(points));
    }
    ChartFigure figure;
    figure.title = title;
    figure.panels.push_back(std::move(panel));
    return figure;
}

}  // namespace keelson::render
