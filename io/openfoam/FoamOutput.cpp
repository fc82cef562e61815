#include "io/openfoam/FoamOutput.h"

#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace keelson::openfoam {

namespace {

static_assert(sizeof(Label) == 4 && sizeof(Scalar) == 8,
              "the binary writer declares label=32;scalar=64");

template <class T>
void appendRaw(std::string& out, T value)
{
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) {
        for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    out.append(bytes, sizeof(T));
}

// Size line and opening parenthesis of a list; false for an empty binary list, which
// OpenFOAM writes as its size alone.
bool beginList(std::string& out, std::size_t size, FoamFormat format)
{
    out += '\n';
    appendLabel(out, static_cast<Label>(size));
    out += '\n';
    if (format == FoamFormat::Binary) {
        if (size == 0) {
            out += '\n';
            return false;
        }
        out += '(';
    } else {
        out += "(\n";
    }
    return true;
}

// A list of single numbers: raw in binary, one a line in ASCII (by appendAscii).
template <class T, class AppendAscii>
void appendNumberList(std::string& out, const std::vector<T>& list, FoamFormat format,
                      AppendAscii appendAscii)
{
    if (!beginList(out, list.size(), format)) return;
    if (format == FoamFormat::Binary) {
        out.reserve(out.size() + sizeof(T) * list.size() + 2);
        for (T v : list) appendRaw(out, v);
    } else {
        for (T v : list) {
            appendAscii(out, v);
            out += '\n';
        }
    }
    out += ")\n";
}

}  // namespace

std::string foamHeader(FoamFormat format, const std::string& className,
                       const std::string& location, const std::string& object,
                       const std::string& note)
{
    std::string h;
    h += "/*--------------------------------*- C++ -*----------------------------------*\\\n";
    h += "  Written by Keelson " KEELSON_VERSION "\n";
    h += "\\*---------------------------------------------------------------------------*/\n";
    h += "FoamFile\n{\n";
    h += "    version     2.0;\n";
    h += format == FoamFormat::Binary ? "    format      binary;\n" : "    format      ascii;\n";
    h += "    class       " + className + ";\n";
    if (format == FoamFormat::Binary) h += "    arch        \"LSB;label=32;scalar=64\";\n";
    if (!note.empty()) h += "    note        \"" + note + "\";\n";
    h += "    location    \"" + location + "\";\n";
    h += "    object      " + object + ";\n";
    h += "}\n";
    h += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return h;
}

void appendFoamFooter(std::string& out)
{
    out += "\n\n// ************************************************************************* //\n";
}

void appendScalar(std::string& out, Scalar value)
{
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, result.ptr);
}

void appendLabel(std::string& out, Label value)
{
    char buffer[16];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    out.append(buffer, result.ptr);
}

std::string foamNumber(Scalar value)
{
    std::string s;
    appendScalar(s, value);
    return s;
}

// Appended piece by piece: g++ 12 warns (-Wrestrict, a false positive) on a literal added
// to a temporary string.
std::string parenthesised(const std::string& items)
{
    std::string out = "(";
    out += items;
    out += ')';
    return out;
}

std::string foamVector(const Vec3& v)
{
    std::string items = foamNumber(v.x());
    for (int c = 1; c < 3; ++c) {
        items += ' ';
        items += foamNumber(v[c]);
    }
    return parenthesised(items);
}

std::string foamYesNo(bool b)
{
    return b ? "yes" : "no";
}

std::string foamEntry(const std::string& key, const std::string& value, int indent)
{
    std::string out(static_cast<std::size_t>(indent), ' ');
    out += key;
    out.append(key.size() < 16 ? 16 - key.size() : 1, ' ');
    return out + value + ";\n";
}

std::string foamDictionaryFile(const std::string& location, const std::string& object,
                               const std::string& body, const std::string& className)
{
    std::string out = foamHeader(FoamFormat::Ascii, className, location, object);
    out += body;
    appendFoamFooter(out);
    return out;
}

void appendLabelList(std::string& out, const LabelList& list, FoamFormat format)
{
    appendNumberList(out, list, format, appendLabel);
}

void appendVectorList(std::string& out, const VectorList& list, FoamFormat format)
{
    if (!beginList(out, list.size(), format)) return;
    if (format == FoamFormat::Binary) {
        out.reserve(out.size() + 24 * list.size() + 2);
        for (const Vec3& v : list) {
            for (int c = 0; c < 3; ++c) appendRaw(out, v[c]);
        }
    } else {
        for (const Vec3& v : list) {
            out += '(';
            appendScalar(out, v.x());
            out += ' ';
            appendScalar(out, v.y());
            out += ' ';
            appendScalar(out, v.z());
            out += ")\n";
        }
    }
    out += ")\n";
}

void appendScalarList(std::string& out, const ScalarList& list, FoamFormat format)
{
    appendNumberList(out, list, format, appendScalar);
}

void appendFaceList(std::string& out, const LabelRows& faces)
{
    beginList(out, static_cast<std::size_t>(faces.size()), FoamFormat::Ascii);
    for (Label f = 0; f < faces.size(); ++f) {
        const PolyMesh::FaceRef face = faces[f];
        appendLabel(out, static_cast<Label>(face.size()));
        out += '(';
        for (std::size_t i = 0; i < face.size(); ++i) {
            if (i > 0) out += ' ';
            appendLabel(out, face[i]);
        }
        out += ")\n";
    }
    out += ")\n";
}

void appendFaceCompactList(std::string& out, const LabelRows& faces, FoamFormat format)
{
    // OpenFOAM's compact face list is the offsets and the point labels: the rows as kept.
    const LabelList noOffsets{0};
    appendLabelList(out, faces.start.empty() ? noOffsets : faces.start, format);
    appendLabelList(out, faces.entries, format);
}

}  // namespace keelson::openfoam
