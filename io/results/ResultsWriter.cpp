#include "io/results/ResultsWriter.h"

#include <omp.h>

#include <algorithm>
#include <exception>
#include <stdexcept>

#include "io/results/ResultsLayout.h"

namespace keelson::results {

namespace {

PvdCollection openCollection(const std::filesystem::path& file, ResultsWriter::Mode mode)
{
    return mode == ResultsWriter::Mode::Continue ? PvdCollection::continueExisting(file)
                                                 : PvdCollection(file);
}

// The number after the highest write number a continued collection lists
// ("<case>_NNNNNN.vtu"), so a restarted run never overwrites a file still referred to.
int nextWriteIndex(const PvdCollection& collection)
{
    int next = 0;
    for (const PvdEntry& entry : collection.entries()) {
        const std::string stem = std::filesystem::path(entry.file).stem().string();
        const std::size_t underscore = stem.rfind('_');
        if (underscore == std::string::npos) continue;
        try {
            next = std::max(next, std::stoi(stem.substr(underscore + 1)) + 1);
        } catch (const std::exception&) {
            // a file not named by ResultsWriter: it cannot collide with our names
        }
    }
    return next;
}

}  // namespace

ResultsWriter::ResultsWriter(std::filesystem::path resultsDir, std::string caseName, Vec3 gravity,
                             Mode mode)
    : resultsDir_(std::move(resultsDir)),
      caseName_(std::move(caseName)),
      gravity_(std::move(gravity)),
      cells_(openCollection(cellCollectionFile(resultsDir_, caseName_), mode)),
      boundary_(openCollection(boundaryCollectionFile(resultsDir_, caseName_), mode))
{
    if (caseName_.empty() || caseName_.find('/') != std::string::npos) {
        throw std::invalid_argument("results: case name '" + caseName_ +
                                    "' must be non-empty and contain no '/'");
    }
    nextIndex_ = nextWriteIndex(cells_);
}

void ResultsWriter::write(double time, const PolyMesh& mesh, const FieldSet& cellFields,
                          const FieldSet& boundaryFaceFields)
{
    const SnapshotInfo info{time, gravity_};
    const std::string cellFile = cellFileName(caseName_, nextIndex_);
    const std::string boundaryFile = boundaryFileName(caseName_, nextIndex_);
    const std::filesystem::path directory = fieldsDirectory(resultsDir_);
    std::filesystem::create_directories(directory);
    // The two files are independent (each builds its own VTK data from the const mesh and
    // fields, and has its own writer and zlib stream), so with two threads or more they are
    // written at the same time: the run waits for the longer of the two, not their sum
    // (on the 36,288-cell dam break they take about the same time). Exceptions cannot leave
    // an OpenMP section; each is kept and the first rethrown after both have finished.
    std::exception_ptr cellFailure;
    std::exception_ptr boundaryFailure;
#pragma omp parallel sections num_threads(2) if (omp_get_max_threads() > 1 && !omp_in_parallel())
    {
#pragma omp section
        try {
            writeVtu(mesh, cellFields, info, directory / cellFile);
        } catch (...) {
            cellFailure = std::current_exception();
        }
#pragma omp section
        try {
            writeBoundaryVtp(mesh, boundaryFaceFields, info, directory / boundaryFile);
        } catch (...) {
            boundaryFailure = std::current_exception();
        }
    }
    if (cellFailure) std::rethrow_exception(cellFailure);
    if (boundaryFailure) std::rethrow_exception(boundaryFailure);
    // The collections are updated only after both files are complete.
    cells_.add(time, cellFile);
    boundary_.add(time, boundaryFile);
    ++nextIndex_;
}

}  // namespace keelson::results
