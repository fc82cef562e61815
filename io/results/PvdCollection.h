#pragma once
// A ParaView data collection (.pvd): the list of (time, file) pairs of a time series.
// Every add() rewrites the whole .pvd into a temporary file beside it and renames it over
// the old one (atomic on POSIX), so a run that crashes at any moment leaves a valid .pvd
// that lists every completed write.
//
// Format written (ParaView's "Collection"; files relative to the .pvd's folder):
//   <?xml version="1.0"?>
//   <VTKFile type="Collection" version="1.0" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="0.35" group="" part="0" file="damBreak_000007.vtu"/>
//     </Collection>
//   </VTKFile>

#include <filesystem>
#include <string>
#include <vector>

namespace keelson::results {

struct PvdEntry {
    double time = 0.0;
    std::string file;  // relative to the folder of the .pvd
};

// Reads the DataSet entries of a .pvd in file order. Throws std::runtime_error naming the
// file and the reason when it cannot be read or an entry lacks timestep or file.
std::vector<PvdEntry> readPvd(const std::filesystem::path& pvdFile);

class PvdCollection {
public:
    // An empty collection that will be written to `pvdFile` on the first add().
    explicit PvdCollection(std::filesystem::path pvdFile);
    // The collection already in `pvdFile` (to continue a run), or an empty one if there is
    // no such file.
    static PvdCollection continueExisting(std::filesystem::path pvdFile);

    // Records `file` at `time` and rewrites the .pvd. Entries at or after `time` are
    // dropped first, so a run restarted from an earlier time replaces what followed.
    void add(double time, const std::string& relativeFile);

    const std::vector<PvdEntry>& entries() const { return entries_; }
    const std::filesystem::path& file() const { return file_; }

private:
    void save() const;

    std::filesystem::path file_;
    std::vector<PvdEntry> entries_;
};

}  // namespace keelson::results
