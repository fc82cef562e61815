#include "io/results/ResultsWriter.h"

#include <algorithm>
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
    writeVtu(mesh, cellFields, info, fieldsDirectory(resultsDir_) / cellFile);
    writeBoundaryVtp(mesh, boundaryFaceFields, info, fieldsDirectory(resultsDir_) / boundaryFile);
    // The collections are updated only after both files are complete.
    cells_.add(time, cellFile);
    boundary_.add(time, boundaryFile);
    ++nextIndex_;
}

}  // namespace keelson::results
