#pragma once
// Follows the monitors CSV of a run while it is written (layout in
// io/results/ResultsLayout.h): each poll() reads only the complete lines added since the
// last one, so a row the writer is half-way through is never read, and a long run is not
// re-read from the start every time.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "io/results/CsvTable.h"

namespace keelson::gui {

class MonitorFileFollower {
public:
    explicit MonitorFileFollower(std::filesystem::path file);

    // Reads the lines completed since the last call; true when rows were added. A file that
    // does not exist yet reads as empty. Throws std::runtime_error naming the file and line
    // when a complete row is not numeric or has the wrong number of cells.
    bool poll();

    const std::filesystem::path& file() const { return file_; }
    const std::vector<results::CsvColumn>& columns() const { return columns_; }
    std::size_t rowCount() const { return columns_.empty() ? 0 : columns_.front().values.size(); }

private:
    void readLine(const std::string& line);

    std::filesystem::path file_;
    std::uintmax_t offset_ = 0;
    long lineNumber_ = 0;
    std::vector<results::CsvColumn> columns_;
};

}  // namespace keelson::gui
