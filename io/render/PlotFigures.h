#pragma once
// The plots of a results folder: time series of the monitors (residuals on a log scale,
// forces and moments, motions, water volume, any chosen columns) and the comparison of a
// computed curve with reference points. Column conventions: ResultsLayout.h.

#include <filesystem>
#include <string>

#include "io/render/Charts.h"
#include "io/render/FigureSpec.h"
#include "io/results/CsvTable.h"

namespace keelson::render {

// The panels for a monitors figure (kind Residuals, Forces, Motions, WaterVolume or
// Monitors). Columns are grouped into one panel per unit. Throws std::invalid_argument,
// listing the columns there are, when the table has none of the kind asked for.
ChartFigure monitorFigure(const results::CsvTable& monitors, const FigureSpec& spec,
                          const std::string& caseName);

// The computed curve (line) against the reference points (circles). Relative file names in
// the spec are taken relative to `baseDir`.
ChartFigure comparisonFigure(const ComparisonSpec& spec, const std::filesystem::path& baseDir,
                             const std::string& title);

}  // namespace keelson::render
