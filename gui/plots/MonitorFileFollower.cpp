#include "gui/plots/MonitorFileFollower.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace keelson::gui {

MonitorFileFollower::MonitorFileFollower(std::filesystem::path file) : file_(std::move(file)) {}

bool MonitorFileFollower::poll()
{
    std::ifstream in(file_, std::ios::binary);
    if (!in) return false;
    in.seekg(0, std::ios::end);
    const auto size = static_cast<std::uintmax_t>(in.tellg());
    if (size < offset_) {  // the file was started again (a new run into the same folder)
        offset_ = 0;
        lineNumber_ = 0;
        columns_.clear();
    }
    if (size == offset_) return false;
    std::string chunk(size - offset_, '\0');
    in.seekg(static_cast<std::streamoff>(offset_));
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const std::size_t lastNewline = chunk.rfind('\n');
    if (lastNewline == std::string::npos) return false;
    offset_ += lastNewline + 1;
    const std::size_t rowsBefore = rowCount();
    std::istringstream lines(chunk.substr(0, lastNewline + 1));
    for (std::string line; std::getline(lines, line);) {
        ++lineNumber_;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line.front() == '#') continue;
        readLine(line);
    }
    return rowCount() > rowsBefore;
}

void MonitorFileFollower::readLine(const std::string& line)
{
    std::vector<std::string> cells;
    std::istringstream split(line);
    for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (columns_.empty()) {
        for (const std::string& header : cells) {
            results::CsvColumn column;
            column.header = header;
            results::splitNameAndUnit(header, column.name, column.unit);
            columns_.push_back(std::move(column));
        }
        return;
    }
    const std::string where = file_.string() + ":" + std::to_string(lineNumber_) + ": ";
    if (cells.size() != columns_.size()) {
        throw std::runtime_error(where + std::to_string(cells.size()) + " cells, the header has " +
                                 std::to_string(columns_.size()));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
        double value = std::nan("");
        if (!cells[i].empty() && cells[i] != "nan") {
            char* end = nullptr;
            value = std::strtod(cells[i].c_str(), &end);
            if (end == cells[i].c_str() || *end != '\0') {
                throw std::runtime_error(where + "'" + cells[i] + "' in column '" + columns_[i].header +
                                         "' is not a number");
            }
        }
        columns_[i].values.push_back(value);
    }
}

}  // namespace keelson::gui
