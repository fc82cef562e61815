#pragma once
// gzip decompression into memory (OpenFOAM ships its surfaces as *.stl.gz, *.obj.gz).

#include <string>
#include <vector>

namespace keelson {

// Inflates a gzip (or zlib) stream, including concatenated gzip members. Throws
// std::runtime_error starting with `what` (e.g. "the file") and giving the reason: not
// gzip data, corrupt data, or a stream that ends early (a truncated download).
std::vector<char> gunzip(const std::vector<char>& compressed, const std::string& what);

}  // namespace keelson
