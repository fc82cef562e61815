#pragma once
// A numeric table read from a CSV file: the monitors of a run (monitors.csv, format in
// ResultsLayout.h) or reference data (../shared/validation/*.csv).
//
// Lines starting with '#' and blank lines are skipped; the first other line is the header.
// A header "waterVolume [m^3]" gives the column name "waterVolume" and unit "m^3"; a
// header without brackets has no unit. Every other cell must be a number ("nan" and an
// empty cell read as NaN).

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace keelson::results {

struct CsvColumn {
    std::string header;  // as written, e.g. "waterVolume [m^3]"
    std::string name;    // "waterVolume"
    std::string unit;    // "m^3", empty when the header has none
    std::vector<double> values;
};

struct CsvTable {
    std::filesystem::path source;
    std::vector<CsvColumn> columns;

    std::size_t rowCount() const { return columns.empty() ? 0 : columns.front().values.size(); }
    // The column whose name or whole header equals `nameOrHeader`, or null.
    const CsvColumn* find(const std::string& nameOrHeader) const;
    // As find(), but throws std::invalid_argument listing the columns there are.
    const CsvColumn& column(const std::string& nameOrHeader) const;
};

// Splits "name [unit]" into its name and unit (both trimmed).
void splitNameAndUnit(const std::string& header, std::string& name, std::string& unit);

// Throws std::runtime_error naming the file, line and reason on a malformed file.
CsvTable readCsv(const std::filesystem::path& file);

}  // namespace keelson::results
