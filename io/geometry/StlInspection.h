#pragma once
// Checks an STL file held in memory before assimp reads it, so an empty or truncated
// file gets a precise message instead of assimp's "Failed to determine STL storage
// representation".
//
// Binary STL: an 80-byte header, a little-endian uint32 triangle count n, then n records
// of 50 bytes, so exactly 84 + 50 n bytes. ASCII STL: "solid name", facets, and
// "endsolid name" at the end. The decision between the two follows assimp's: binary when
// the size matches the count, else ASCII when the text starts with "solid" and its first
// 500 bytes are ASCII.

#include <cstddef>
#include <cstdint>
#include <string>

namespace keelson {

struct StlInspection {
    bool ascii = false;
    std::uint32_t binaryTriangles = 0;
    // Bytes to hand to assimp: a binary STL with bytes after its last announced record is
    // cut to 84 + 50 n (and `warning` says so).
    std::size_t usableBytes = 0;
    std::string warning;
};

// Throws std::runtime_error starting with `what` (e.g. "the file") when the data are
// empty, shorter than a binary header, a binary STL shorter than its triangle count says,
// or an ASCII STL without its closing "endsolid".
StlInspection inspectStl(const char* data, std::size_t size, const std::string& what);

}  // namespace keelson
