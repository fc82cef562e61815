#include "io/openfoam/FoamFileData.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include <zlib.h>

namespace keelson::openfoam {

namespace {

std::filesystem::path gzName(const std::filesystem::path& name)
{
    return std::filesystem::path(name.string() + ".gz");
}

std::string readPlain(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw std::runtime_error(path.string() + ": cannot open for reading: " +
                                 std::strerror(errno));
    }
    std::string bytes;
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    in.seekg(0, std::ios::beg);
    bytes.resize(static_cast<std::size_t>(size));
    if (size > 0 && !in.read(bytes.data(), size)) {
        throw std::runtime_error(path.string() + ": read error");
    }
    return bytes;
}

std::string readGzip(const std::filesystem::path& path)
{
    gzFile file = gzopen(path.c_str(), "rb");
    if (file == nullptr) {
        throw std::runtime_error(path.string() + ": cannot open for reading: " +
                                 std::strerror(errno));
    }
    gzbuffer(file, 1 << 17);
    std::string bytes;
    constexpr unsigned chunk = 1 << 20;
    for (;;) {
        const std::size_t old = bytes.size();
        bytes.resize(old + chunk);
        const int n = gzread(file, bytes.data() + old, chunk);
        if (n < 0) {
            int code = 0;
            const std::string message = gzerror(file, &code);
            gzclose(file);
            throw std::runtime_error(path.string() + ": cannot decompress: " + message);
        }
        bytes.resize(old + static_cast<std::size_t>(n));
        if (n == 0) break;
    }
    // gzread stops quietly at a truncated stream; gzclose_r reports it.
    if (gzclose_r(file) != Z_OK) {
        throw std::runtime_error(path.string() + ": the compressed data is truncated or corrupt");
    }
    return bytes;
}

}  // namespace

bool foamFileExists(const std::filesystem::path& name)
{
    std::error_code ec;
    return std::filesystem::is_regular_file(name, ec) ||
           std::filesystem::is_regular_file(gzName(name), ec);
}

FoamFileData readFoamFileData(const std::filesystem::path& name)
{
    std::error_code ec;
    if (std::filesystem::is_regular_file(name, ec)) return {name, readPlain(name)};
    const std::filesystem::path gz = gzName(name);
    if (std::filesystem::is_regular_file(gz, ec)) return {gz, readGzip(gz)};
    throw std::runtime_error(name.string() + ": no such file (nor " + gz.filename().string() +
                             ")");
}

void writeFoamFileData(const std::filesystem::path& name, const std::string& bytes, bool compress)
{
    const std::filesystem::path target = compress ? gzName(name) : name;
    const std::filesystem::path other = compress ? name : gzName(name);
    if (compress) {
        gzFile file = gzopen(target.c_str(), "wb6");
        if (file == nullptr) {
            throw std::runtime_error(target.string() + ": cannot open for writing: " +
                                     std::strerror(errno));
        }
        std::size_t done = 0;
        while (done < bytes.size()) {
            const unsigned n = static_cast<unsigned>(std::min<std::size_t>(bytes.size() - done, 1 << 30));
            if (gzwrite(file, bytes.data() + done, n) != static_cast<int>(n)) {
                gzclose(file);
                throw std::runtime_error(target.string() + ": compression or write error");
            }
            done += n;
        }
        if (gzclose(file) != Z_OK) throw std::runtime_error(target.string() + ": write error");
    } else {
        std::ofstream out(target, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw std::runtime_error(target.string() + ": cannot open for writing: " +
                                     std::strerror(errno));
        }
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) throw std::runtime_error(target.string() + ": write error");
    }
    std::error_code ec;
    std::filesystem::remove(other, ec);
}

}  // namespace keelson::openfoam
