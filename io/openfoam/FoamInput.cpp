#include "io/openfoam/FoamInput.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace keelson::openfoam {

namespace {

bool isSpace(char c)
{
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

bool isPunctuation(char c)
{
    return c == ';' || c == '{' || c == '}' || c == '(' || c == ')' || c == '"';
}

template <class T>
T loadRaw(const char* p, bool swap)
{
    T value;
    if (!swap) {
        std::memcpy(&value, p, sizeof(T));
        return value;
    }
    char reversed[sizeof(T)];
    for (std::size_t i = 0; i < sizeof(T); ++i) reversed[i] = p[sizeof(T) - 1 - i];
    std::memcpy(&value, reversed, sizeof(T));
    return value;
}

constexpr bool hostIsBigEndian = std::endian::native == std::endian::big;

}  // namespace

FoamInput::FoamInput(std::string fileName, std::string content)
    : fileName_(std::move(fileName)), content_(std::move(content))
{
    readHeader();
}

void FoamInput::fail(const std::string& reason) const
{
    const std::size_t end = std::min(pos_, content_.size());
    const long line = 1 + std::count(content_.begin(), content_.begin() + static_cast<long>(end), '\n');
    throw std::runtime_error(fileName_ + ":" + std::to_string(line) + ": " + reason);
}

std::string FoamInput::describeNext() const
{
    if (pos_ >= content_.size()) return "the end of the file";
    std::string token;
    for (std::size_t i = pos_; i < content_.size() && token.size() < 24; ++i) {
        const char c = content_[i];
        if (isSpace(c) || (!token.empty() && isPunctuation(c))) break;
        token += (c >= 32 && c < 127) ? c : '?';
        if (isPunctuation(c)) break;
    }
    return "'" + token + "'";
}

void FoamInput::skipSpace()
{
    const std::size_t n = content_.size();
    while (pos_ < n) {
        const char c = content_[pos_];
        if (isSpace(c)) {
            ++pos_;
        } else if (c == '/' && pos_ + 1 < n && content_[pos_ + 1] == '/') {
            const std::size_t eol = content_.find('\n', pos_);
            pos_ = eol == std::string::npos ? n : eol + 1;
        } else if (c == '/' && pos_ + 1 < n && content_[pos_ + 1] == '*') {
            const std::size_t close = content_.find("*/", pos_ + 2);
            if (close == std::string::npos) fail("a /* comment is not closed");
            pos_ = close + 2;
        } else {
            return;
        }
    }
}

bool FoamInput::atEnd()
{
    skipSpace();
    return pos_ >= content_.size();
}

bool FoamInput::nextIs(char c)
{
    skipSpace();
    return pos_ < content_.size() && content_[pos_] == c;
}

void FoamInput::expect(char c)
{
    if (!nextIs(c)) fail(std::string("expected '") + c + "', found " + describeNext());
    ++pos_;
}

std::string FoamInput::readWord()
{
    skipSpace();
    if (pos_ < content_.size() && content_[pos_] == '"') {
        std::string text;
        for (++pos_; pos_ < content_.size() && content_[pos_] != '"'; ++pos_) {
            if (content_[pos_] == '\\' && pos_ + 1 < content_.size()) ++pos_;
            text += content_[pos_];
        }
        if (pos_ >= content_.size()) fail("a quoted string is not closed");
        ++pos_;
        return text;
    }
    const std::size_t start = pos_;
    while (pos_ < content_.size() && !isSpace(content_[pos_]) && !isPunctuation(content_[pos_])) {
        ++pos_;
    }
    if (pos_ == start) fail("expected a word, found " + describeNext());
    return content_.substr(start, pos_ - start);
}

Label FoamInput::readLabel()
{
    skipSpace();
    const char* begin = content_.data() + pos_;
    const char* end = content_.data() + content_.size();
    std::int64_t value = 0;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range) fail("the integer " + describeNext() + " is too large");
    if (ec != std::errc() || (ptr < end && (std::isalnum(static_cast<unsigned char>(*ptr)) ||
                                            *ptr == '.'))) {
        fail("expected an integer, found " + describeNext());
    }
    if (value < std::numeric_limits<Label>::min() || value > std::numeric_limits<Label>::max()) {
        fail("the label " + std::to_string(value) + " does not fit 32 bits");
    }
    pos_ += static_cast<std::size_t>(ptr - begin);
    return static_cast<Label>(value);
}

Scalar FoamInput::readScalar()
{
    skipSpace();
    const char* begin = content_.data() + pos_;
    const char* end = content_.data() + content_.size();
    Scalar value = 0;
    const auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec != std::errc() || (ptr < end && std::isalpha(static_cast<unsigned char>(*ptr)))) {
        fail("expected a number, found " + describeNext());
    }
    pos_ += static_cast<std::size_t>(ptr - begin);
    return value;
}

void FoamInput::skipToSemicolon()
{
    int depth = 0;
    for (;;) {
        skipSpace();
        if (pos_ >= content_.size()) fail("an entry is not closed by ';'");
        const char c = content_[pos_];
        if (c == ';' && depth == 0) {
            ++pos_;
            return;
        }
        if (c == '(' || c == '{') {
            ++depth;
            ++pos_;
        } else if (c == ')' || c == '}') {
            if (--depth < 0) fail(std::string("unexpected '") + c + "' before ';'");
            ++pos_;
        } else if (c == ';') {
            ++pos_;
        } else {
            readWord();
        }
    }
}

void FoamInput::readHeader()
{
    if (readWord() != "FoamFile") {
        pos_ = 0;
        skipSpace();
        fail("expected the FoamFile header, found " + describeNext());
    }
    expect('{');
    while (!nextIs('}')) {
        const std::string key = readWord();
        const std::string value = nextIs(';') ? std::string() : readWord();
        if (nextIs(';')) {
            expect(';');
        } else {
            skipToSemicolon();  // a value of several tokens: only the first is kept
        }
        if (key == "format") {
            if (value == "ascii") {
                header_.format = FoamFormat::Ascii;
            } else if (value == "binary") {
                header_.format = FoamFormat::Binary;
            } else {
                fail("unknown format '" + value + "' (expected ascii or binary)");
            }
        } else if (key == "class") {
            header_.className = value;
        } else if (key == "object") {
            header_.object = value;
        } else if (key == "note") {
            header_.note = value;
        } else if (key == "arch") {
            std::size_t start = 0;
            while (start <= value.size()) {
                const std::size_t semicolon = std::min(value.find(';', start), value.size());
                const std::string part = value.substr(start, semicolon - start);
                if (part == "LSB") {
                    header_.bigEndian = false;
                } else if (part == "MSB") {
                    header_.bigEndian = true;
                } else if (part == "label=32" || part == "label=64") {
                    header_.labelBytes = part == "label=32" ? 4 : 8;
                } else if (part == "scalar=32" || part == "scalar=64") {
                    header_.scalarBytes = part == "scalar=32" ? 4 : 8;
                } else if (!part.empty()) {
                    fail("unsupported arch entry '" + part + "' in \"" + value + "\"");
                }
                start = semicolon + 1;
            }
        }
    }
    expect('}');
}

bool FoamInput::readListStart(Label& size)
{
    size = readLabel();
    if (size < 0) fail("negative list size " + std::to_string(size));
    if (header_.format == FoamFormat::Binary) {
        if (size == 0) {
            if (nextIs('(')) {
                expect('(');
                expect(')');
            }
            return false;
        }
        expect('(');
        return true;
    }
    if (nextIs('{')) fail("uniform lists (N{value}) are not supported for mesh data");
    expect('(');
    return true;
}

const char* FoamInput::readRaw(std::size_t bytes)
{
    if (content_.size() - pos_ < bytes) {
        fail("the binary list needs " + std::to_string(bytes) + " bytes but only " +
             std::to_string(content_.size() - pos_) + " remain");
    }
    const char* p = content_.data() + pos_;
    pos_ += bytes;
    return p;
}

Label FoamInput::decodeLabel(const char* p) const
{
    const bool swap = header_.bigEndian != hostIsBigEndian;
    if (header_.labelBytes == 4) return loadRaw<std::int32_t>(p, swap);
    const std::int64_t value = loadRaw<std::int64_t>(p, swap);
    if (value < std::numeric_limits<Label>::min() || value > std::numeric_limits<Label>::max()) {
        fail("the 64-bit label " + std::to_string(value) + " does not fit 32 bits");
    }
    return static_cast<Label>(value);
}

Scalar FoamInput::decodeScalar(const char* p) const
{
    const bool swap = header_.bigEndian != hostIsBigEndian;
    if (header_.scalarBytes == 8) return loadRaw<double>(p, swap);
    return loadRaw<float>(p, swap);
}

// A list of single numbers (labels or scalars): `bytes` each in binary, decoded by
// decode(p); in ASCII read one by one by read().
template <class T, class Decode, class Read>
std::vector<T> FoamInput::readNumberList(std::size_t bytes, Decode decode, Read read)
{
    Label n = 0;
    if (!readListStart(n)) return {};
    std::vector<T> list(static_cast<std::size_t>(n));
    if (header_.format == FoamFormat::Binary) {
        const char* p = readRaw(bytes * list.size());
        for (std::size_t i = 0; i < list.size(); ++i) list[i] = decode(p + i * bytes);
    } else {
        for (Label i = 0; i < n; ++i) {
            if (nextIs(')')) {
                fail("the list ends after " + std::to_string(i) + " of its " + std::to_string(n) +
                     " entries");
            }
            list[i] = read();
        }
    }
    if (!nextIs(')')) fail("the list has more than its " + std::to_string(n) + " entries");
    expect(')');
    return list;
}

LabelList FoamInput::readLabelList()
{
    return readNumberList<Label>(
        static_cast<std::size_t>(header_.labelBytes),
        [this](const char* p) { return decodeLabel(p); }, [this] { return readLabel(); });
}

ScalarList FoamInput::readScalarList()
{
    return readNumberList<Scalar>(
        static_cast<std::size_t>(header_.scalarBytes),
        [this](const char* p) { return decodeScalar(p); }, [this] { return readScalar(); });
}

VectorList FoamInput::readVectorList()
{
    Label n = 0;
    if (!readListStart(n)) return {};
    VectorList list(static_cast<std::size_t>(n));
    if (header_.format == FoamFormat::Binary) {
        const std::size_t size = static_cast<std::size_t>(header_.scalarBytes);
        const char* p = readRaw(3 * size * list.size());
        for (std::size_t i = 0; i < list.size(); ++i) {
            for (int c = 0; c < 3; ++c) list[i][c] = decodeScalar(p + (3 * i + c) * size);
        }
    } else {
        for (Label i = 0; i < n; ++i) {
            if (nextIs(')')) {
                fail("the list ends after " + std::to_string(i) + " of its " + std::to_string(n) +
                     " entries");
            }
            expect('(');
            for (int c = 0; c < 3; ++c) list[i][c] = readScalar();
            expect(')');
        }
    }
    if (!nextIs(')')) fail("the list has more than its " + std::to_string(n) + " entries");
    expect(')');
    return list;
}

void FoamInput::readFace(LabelRows& faces)
{
    Label n = 0;
    LabelList& labels = faces.entries;
    if (readListStart(n)) {
        const std::size_t first = labels.size();
        labels.resize(first + static_cast<std::size_t>(n));
        if (header_.format == FoamFormat::Binary) {
            const std::size_t size = static_cast<std::size_t>(header_.labelBytes);
            const char* p = readRaw(size * static_cast<std::size_t>(n));
            for (Label i = 0; i < n; ++i) labels[first + i] = decodeLabel(p + i * size);
        } else {
            for (Label i = 0; i < n; ++i) {
                if (nextIs(')')) {
                    fail("the face ends after " + std::to_string(i) + " of its " +
                         std::to_string(n) + " points");
                }
                labels[first + i] = readLabel();
            }
        }
        if (!nextIs(')')) fail("the face has more than its " + std::to_string(n) + " points");
        expect(')');
    }
    faces.start.push_back(static_cast<Label>(labels.size()));
}

LabelRows FoamInput::readFaces()
{
    LabelRows faces;
    if (header_.className == "faceCompactList") {
        LabelList offsets = readLabelList();
        LabelList labels = readLabelList();
        if (offsets.empty()) {
            if (!labels.empty()) fail("a faceCompactList without offsets has point labels");
            return faces;
        }
        if (offsets.front() != 0 || offsets.back() != static_cast<Label>(labels.size())) {
            fail("the faceCompactList offsets run from " + std::to_string(offsets.front()) +
                 " to " + std::to_string(offsets.back()) + " but there are " +
                 std::to_string(labels.size()) + " point labels");
        }
        for (std::size_t f = 0; f + 1 < offsets.size(); ++f) {
            if (offsets[f + 1] < offsets[f]) {
                fail("the faceCompactList offsets decrease at face " + std::to_string(f));
            }
        }
        // The compact list is the mesh's own form of its faces.
        faces.start = std::move(offsets);
        faces.entries = std::move(labels);
        return faces;
    }
    if (header_.className != "faceList") {
        fail("expected class faceList or faceCompactList, found '" + header_.className + "'");
    }
    Label n = 0;
    if (!readListStart(n)) return faces;
    faces.start.reserve(static_cast<std::size_t>(n) + 1);
    faces.start.push_back(0);
    for (Label f = 0; f < n; ++f) {
        if (nextIs(')')) {
            fail("the list ends after " + std::to_string(f) + " of its " + std::to_string(n) +
                 " faces");
        }
        readFace(faces);
    }
    if (!nextIs(')')) fail("the list has more than its " + std::to_string(n) + " faces");
    expect(')');
    return faces;
}

}  // namespace keelson::openfoam
