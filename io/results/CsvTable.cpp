#include "io/results/CsvTable.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <system_error>

namespace keelson::results {

namespace {

std::string trim(const std::string& text)
{
    const auto first = text.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) return "";
    const auto last = text.find_last_not_of(" \t\r\n");
    return text.substr(first, last - first + 1);
}

std::vector<std::string> splitCommas(const std::string& line)
{
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        cells.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return cells;
}

bool parseNumber(const std::string& text, double& value)
{
    if (text.empty() || text == "nan" || text == "NaN" || text == "-nan") {
        value = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    const char* begin = text.data();
    if (*begin == '+') ++begin;
    const auto result = std::from_chars(begin, text.data() + text.size(), value);
    return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

}  // namespace

void splitNameAndUnit(const std::string& header, std::string& name, std::string& unit)
{
    const std::size_t open = header.rfind('[');
    const std::size_t close = header.rfind(']');
    if (open != std::string::npos && close != std::string::npos && open < close) {
        name = trim(header.substr(0, open));
        unit = trim(header.substr(open + 1, close - open - 1));
    } else {
        name = trim(header);
        unit.clear();
    }
}

const CsvColumn* CsvTable::find(const std::string& nameOrHeader) const
{
    for (const CsvColumn& c : columns) {
        if (c.name == nameOrHeader || c.header == nameOrHeader) return &c;
    }
    return nullptr;
}

const CsvColumn& CsvTable::column(const std::string& nameOrHeader) const
{
    if (const CsvColumn* c = find(nameOrHeader)) return *c;
    std::string names;
    for (const CsvColumn& c : columns) names += (names.empty() ? "'" : ", '") + c.header + "'";
    throw std::invalid_argument(source.string() + " has no column '" + nameOrHeader +
                                "'; its columns are " + names);
}

CsvTable readCsv(const std::filesystem::path& file)
{
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot open the CSV file " + file.string());
    CsvTable table;
    table.source = file;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        const std::string content = trim(line);
        if (content.empty() || content.front() == '#') continue;
        const std::vector<std::string> cells = splitCommas(content);
        if (table.columns.empty()) {
            for (const std::string& header : cells) {
                CsvColumn column;
                column.header = header;
                splitNameAndUnit(header, column.name, column.unit);
                table.columns.push_back(std::move(column));
            }
            continue;
        }
        if (cells.size() != table.columns.size()) {
            throw std::runtime_error(file.string() + ":" + std::to_string(lineNumber) + ": " +
                                     std::to_string(cells.size()) + " values but the header has " +
                                     std::to_string(table.columns.size()) + " columns");
        }
        for (std::size_t i = 0; i < cells.size(); ++i) {
            double value = 0;
            if (!parseNumber(cells[i], value)) {
                throw std::runtime_error(file.string() + ":" + std::to_string(lineNumber) + ": '" +
                                         cells[i] + "' in column '" + table.columns[i].header +
                                         "' is not a number");
            }
            table.columns[i].values.push_back(value);
        }
    }
    if (table.columns.empty()) {
        throw std::runtime_error(file.string() + " has no header line");
    }
    return table;
}

}  // namespace keelson::results
