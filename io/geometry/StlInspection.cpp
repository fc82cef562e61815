#include "io/geometry/StlInspection.h"

#include <cstring>
#include <stdexcept>
#include <string_view>

namespace keelson {

namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kRecordBytes = 50;

bool looksAscii(const char* data, std::size_t size)
{
    std::size_t start = 0;
    while (start < size && (data[start] == ' ' || data[start] == '\t' || data[start] == '\r' ||
                            data[start] == '\n')) {
        ++start;
    }
    if (size - start < 5 || std::strncmp(data + start, "solid", 5) != 0) {
        return false;
    }
    const std::size_t probe = size < 500 ? size : 500;
    for (std::size_t i = 0; i < probe; ++i) {
        if (static_cast<unsigned char>(data[i]) > 127) {
            return false;
        }
    }
    return true;
}

}  // namespace

StlInspection inspectStl(const char* data, std::size_t size, const std::string& what)
{
    if (size == 0) {
        throw std::runtime_error(what + " is empty (0 bytes)");
    }
    StlInspection result;
    result.usableBytes = size;
    std::uint32_t count = 0;
    if (size >= kHeaderBytes) {
        // The count is little-endian on disk; Keelson's platforms (x86-64, arm64) are too.
        std::memcpy(&count, data + 80, sizeof(count));
        result.binaryTriangles = count;
    }
    const std::size_t expected = kHeaderBytes + kRecordBytes * static_cast<std::size_t>(count);
    if (size >= kHeaderBytes && size == expected) {
        return result;
    }
    if (looksAscii(data, size)) {
        result.ascii = true;
        const std::string_view text(data, size);
        const std::size_t end = text.rfind("endsolid");
        if (end == std::string_view::npos || text.find("facet", end) != std::string_view::npos ||
            text.find("vertex", end) != std::string_view::npos) {
            throw std::runtime_error(what +
                                     " is a truncated ASCII STL: it does not end with "
                                     "'endsolid' (" +
                                     std::to_string(size) + " bytes)");
        }
        return result;
    }
    if (size < kHeaderBytes) {
        throw std::runtime_error(what + " is too short for an STL: " + std::to_string(size) +
                                 " bytes, not ASCII, and a binary STL header alone has 84");
    }
    if (size < expected) {
        throw std::runtime_error(what + " is a truncated binary STL: its header announces " +
                                 std::to_string(count) + " triangles (" + std::to_string(expected) +
                                 " bytes), but the file has " + std::to_string(size) + " bytes (" +
                                 std::to_string((size - kHeaderBytes) / kRecordBytes) +
                                 " complete triangles)");
    }
    result.usableBytes = expected;
    result.warning = std::to_string(size - expected) + " bytes after the " + std::to_string(count) +
                     " triangles the binary STL header announces ignored";
    return result;
}

}  // namespace keelson
