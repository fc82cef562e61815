#pragma once
// Writes the field results of a run into a results folder (layout in ResultsLayout.h):
// each write() adds one .vtu (cells) and one .vtp (boundary patches) under fields/ and
// updates both .pvd collections, so ParaView, the GUI and the figures see every completed
// write even if the run stops abruptly afterwards.
//
// Example:
//   ResultsWriter writer("runs/damBreak", "damBreak", {0, -9.81, 0});
//   writer.write(time, mesh, {{{"alpha", &alpha}, {"p_rgh", &pRgh}}, {{"U", &U}}});

#include <filesystem>
#include <string>

#include "io/results/PvdCollection.h"
#include "io/results/VtuWriter.h"

namespace keelson::results {

class ResultsWriter {
public:
    enum class Mode {
        Overwrite,  // start new collections (earlier files of the same names are replaced)
        Continue    // append to the collections already there (a restarted run)
    };

    ResultsWriter(std::filesystem::path resultsDir, std::string caseName, Vec3 gravity,
                  Mode mode = Mode::Overwrite);

    // `boundaryFaceFields` holds values on the boundary faces (nFaces - nInternalFaces);
    // it may be empty. Throws like writeVtu().
    void write(double time, const PolyMesh& mesh, const FieldSet& cellFields,
               const FieldSet& boundaryFaceFields = {});

    const std::filesystem::path& resultsDir() const { return resultsDir_; }
    const std::string& caseName() const { return caseName_; }
    int writeCount() const { return nextIndex_; }

private:
    std::filesystem::path resultsDir_;
    std::string caseName_;
    Vec3 gravity_;
    PvdCollection cells_;
    PvdCollection boundary_;
    int nextIndex_ = 0;
};

}  // namespace keelson::results
