#include "io/results/ResultsReader.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "io/results/ResultsLayout.h"

namespace keelson::results {

namespace {

std::vector<PvdEntry> sortedByTime(std::vector<PvdEntry> entries)
{
    std::stable_sort(entries.begin(), entries.end(),
                     [](const PvdEntry& a, const PvdEntry& b) { return a.time < b.time; });
    return entries;
}

template <class Reader>
auto readXml(const std::filesystem::path& file)
{
    if (!std::filesystem::exists(file)) {
        throw std::runtime_error("results: " + file.string() +
                                 " is listed in its .pvd but does not exist");
    }
    vtkNew<Reader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0 || reader->GetOutput() == nullptr) {
        throw std::runtime_error("results: cannot read " + file.string() +
                                 " (truncated or not a VTK XML file)");
    }
    using Output = std::remove_pointer_t<decltype(reader->GetOutput())>;
    auto data = vtkSmartPointer<Output>::New();
    data->ShallowCopy(reader->GetOutput());
    return data;
}

}  // namespace

ResultsReader::ResultsReader(std::filesystem::path resultsDir)
    : resultsDir_(std::move(resultsDir)), caseName_(findCaseName(resultsDir_))
{
    cells_ = sortedByTime(readPvd(cellCollectionFile(resultsDir_, caseName_)));
    if (cells_.empty()) {
        throw std::runtime_error("results folder " + resultsDir_.string() + ": the collection " +
                                 cellCollectionFile(resultsDir_, caseName_).string() +
                                 " lists no written time yet");
    }
    const std::filesystem::path boundary = boundaryCollectionFile(resultsDir_, caseName_);
    if (std::filesystem::exists(boundary)) boundary_ = sortedByTime(readPvd(boundary));
}

std::vector<double> ResultsReader::times() const
{
    std::vector<double> times;
    for (const PvdEntry& e : cells_) times.push_back(e.time);
    return times;
}

std::size_t ResultsReader::nearestTimeIndex(double time) const
{
    std::size_t best = 0;
    for (std::size_t i = 1; i < cells_.size(); ++i) {
        if (std::abs(cells_[i].time - time) < std::abs(cells_[best].time - time)) best = i;
    }
    return best;
}

vtkSmartPointer<vtkUnstructuredGrid> ResultsReader::readCells(std::size_t index) const
{
    return readXml<vtkXMLUnstructuredGridReader>(fieldsDirectory(resultsDir_) /
                                                 cells_.at(index).file);
}

vtkSmartPointer<vtkPolyData> ResultsReader::readBoundary(std::size_t index) const
{
    const double t = cells_.at(index).time;
    for (const PvdEntry& e : boundary_) {
        if (e.time == t)
            return readXml<vtkXMLPolyDataReader>(fieldsDirectory(resultsDir_) / e.file);
    }
    return nullptr;
}

}  // namespace keelson::results
