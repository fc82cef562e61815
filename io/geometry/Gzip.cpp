#include "io/geometry/Gzip.h"

#include <stdexcept>

#include <zlib.h>

namespace keelson {

std::vector<char> gunzip(const std::vector<char>& compressed, const std::string& what)
{
    if (compressed.size() < 2 || static_cast<unsigned char>(compressed[0]) != 0x1f ||
        static_cast<unsigned char>(compressed[1]) != 0x8b) {
        throw std::runtime_error(what + " is not gzip-compressed data (no gzip header)");
    }
    z_stream stream{};
    // 15 + 32: maximum window, detect the gzip or zlib header automatically.
    if (inflateInit2(&stream, 15 + 32) != Z_OK) {
        throw std::runtime_error(what + ": zlib could not start decompressing");
    }
    std::vector<char> out;
    out.reserve(compressed.size() * 4);
    std::vector<char> chunk(1 << 20);
    stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
    stream.avail_in = static_cast<uInt>(compressed.size());
    int status = Z_OK;
    while (true) {
        stream.next_out = reinterpret_cast<Bytef*>(chunk.data());
        stream.avail_out = static_cast<uInt>(chunk.size());
        status = inflate(&stream, Z_NO_FLUSH);
        out.insert(out.end(), chunk.data(), chunk.data() + (chunk.size() - stream.avail_out));
        if (status == Z_STREAM_END) {
            if (stream.avail_in == 0) {
                break;
            }
            inflateReset(&stream);  // another gzip member follows
            continue;
        }
        if (status == Z_BUF_ERROR && stream.avail_in == 0) {
            inflateEnd(&stream);
            throw std::runtime_error(what + " is truncated: the gzip stream ends after " +
                                     std::to_string(compressed.size()) +
                                     " compressed bytes, before its end marker");
        }
        if (status != Z_OK) {
            const std::string reason = stream.msg != nullptr ? stream.msg : "unknown zlib error";
            inflateEnd(&stream);
            throw std::runtime_error(what + " has corrupt gzip data: " + reason);
        }
    }
    inflateEnd(&stream);
    return out;
}

}  // namespace keelson
