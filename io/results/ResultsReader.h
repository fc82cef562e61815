#pragma once
// Reads a results folder written by ResultsWriter (layout in ResultsLayout.h): the list of
// written times, and the cells or boundary patches at one of them as VTK data sets.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "io/results/PvdCollection.h"

class vtkPolyData;
class vtkUnstructuredGrid;

namespace keelson::results {

class ResultsReader {
public:
    // Throws std::runtime_error when the folder holds no cell collection or it is empty.
    explicit ResultsReader(std::filesystem::path resultsDir);

    const std::filesystem::path& resultsDir() const { return resultsDir_; }
    const std::string& caseName() const { return caseName_; }
    // Written times in increasing order.
    std::vector<double> times() const;
    // Index of the written time nearest to `time`.
    std::size_t nearestTimeIndex(double time) const;
    std::size_t latestTimeIndex() const { return cells_.size() - 1; }
    double time(std::size_t index) const { return cells_.at(index).time; }

    vtkSmartPointer<vtkUnstructuredGrid> readCells(std::size_t index) const;
    // The boundary patches written with the cells at `index`, or null when the folder has
    // no boundary collection or no entry at that time.
    vtkSmartPointer<vtkPolyData> readBoundary(std::size_t index) const;

private:
    std::filesystem::path resultsDir_;
    std::string caseName_;
    std::vector<PvdEntry> cells_;     // sorted by time
    std::vector<PvdEntry> boundary_;  // sorted by time
};

}  // namespace keelson::results
