#include "io/geometry/StlWriter.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace keelson {

namespace {

Vec3 unitNormal(const TriSurface& surface, Label t)
{
    const Vec3 a = surface.areaVector(t);
    const Scalar norm = a.norm();
    return norm > 0.0 ? Vec3(a / norm) : Vec3::Zero();
}

void writeBinary(std::ofstream& out, const TriSurface& surface)
{
    std::array<char, 80> header{};
    std::strncpy(header.data(), "binary STL written by Keelson", header.size());
    out.write(header.data(), header.size());
    const auto count = static_cast<std::uint32_t>(surface.nTriangles());
    out.write(reinterpret_cast<const char*>(&count), sizeof(count));
    std::array<float, 12> record{};
    const std::uint16_t attributes = 0;
    for (Label t = 0; t < surface.nTriangles(); ++t) {
        const Vec3 n = unitNormal(surface, t);
        for (int k = 0; k < 3; ++k) {
            record[k] = static_cast<float>(n[k]);
        }
        for (int corner = 0; corner < 3; ++corner) {
            const Vec3& p = surface.points()[surface.triangles()[t][corner]];
            for (int k = 0; k < 3; ++k) {
                record[3 + 3 * corner + k] = static_cast<float>(p[k]);
            }
        }
        out.write(reinterpret_cast<const char*>(record.data()), sizeof(record));
        out.write(reinterpret_cast<const char*>(&attributes), sizeof(attributes));
    }
}

void writeAscii(std::ofstream& out, const TriSurface& surface)
{
    out.precision(9);
    for (Label region = 0; region < surface.nRegions(); ++region) {
        const std::string& name = surface.regionNames()[region];
        out << "solid " << name << "\n";
        for (Label t = 0; t < surface.nTriangles(); ++t) {
            if (surface.triangleRegions()[t] != region) {
                continue;
            }
            const Vec3 n = unitNormal(surface, t);
            out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n"
                << "    outer loop\n";
            for (const Label p : surface.triangles()[t]) {
                const Vec3& x = surface.points()[p];
                out << "      vertex " << x.x() << ' ' << x.y() << ' ' << x.z() << "\n";
            }
            out << "    endloop\n  endfacet\n";
        }
        out << "endsolid " << name << "\n";
    }
}

}  // namespace

void writeStl(const std::filesystem::path& file, const TriSurface& surface, StlEncoding encoding)
{
    std::ofstream out(file, std::ios::binary);
    if (!out) {
        throw std::runtime_error("cannot write the STL file '" + file.string() + "'");
    }
    if (encoding == StlEncoding::Binary) {
        writeBinary(out, surface);
    } else {
        writeAscii(out, surface);
    }
    if (!out) {
        throw std::runtime_error("writing the STL file '" + file.string() + "' failed");
    }
}

}  // namespace keelson
