#pragma once
// Whole-file access for OpenFOAM files, which may be stored gzip-compressed as NAME.gz
// (OpenFOAM's `writeCompression on`). Reading takes NAME if it exists, else NAME.gz.

#include <filesystem>
#include <string>

namespace keelson::openfoam {

struct FoamFileData {
    std::filesystem::path path;  // the file actually read (NAME or NAME.gz)
    std::string bytes;           // its (decompressed) content
};

// True if NAME or NAME.gz exists.
bool foamFileExists(const std::filesystem::path& name);

// Reads NAME, or NAME.gz if NAME does not exist. Throws std::runtime_error naming the
// file if neither exists or reading or decompressing fails.
FoamFileData readFoamFileData(const std::filesystem::path& name);

// Writes `bytes` to NAME, or gzip-compressed to NAME.gz if `compress`, and removes the
// other of the two so that a reader cannot pick up a stale copy. Throws
// std::runtime_error naming the file on failure.
void writeFoamFileData(const std::filesystem::path& name, const std::string& bytes, bool compress);

}  // namespace keelson::openfoam
