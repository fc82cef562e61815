#pragma once
// A reader for the content of one OpenFOAM file: the FoamFile header, ASCII tokens
// (words, quoted strings, numbers, punctuation, // and /* */ comments) and lists in ASCII
// or binary form.
//
// Binary lists (`format binary;`) keep their size in ASCII and their elements raw
// between parentheses: `N(<N elements>)`, with label and scalar sizes and byte order
// given by the header's `arch "LSB;label=32;scalar=64";` (that default applies when arch
// is absent). An empty binary list is `0` alone. Every error throws std::runtime_error
// as "FILE:LINE: reason".

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson::openfoam {

enum class FoamFormat { Ascii, Binary };

struct FoamHeader {
    FoamFormat format = FoamFormat::Ascii;
    std::string className;  // e.g. vectorField, faceList, faceCompactList, labelList
    std::string object;     // e.g. points
    std::string note;
    int labelBytes = 4;
    int scalarBytes = 8;
    bool bigEndian = false;
};

class FoamInput {
public:
    // `fileName` is used in error messages only. Parses the header.
    FoamInput(std::string fileName, std::string content);

    const FoamHeader& header() const { return header_; }
    const std::string& fileName() const { return fileName_; }

    // Lists in the header's format.
    LabelList readLabelList();
    ScalarList readScalarList();
    VectorList readVectorList();
    // Faces as the header's class says: faceList (N(k(a b c ...) ...)) or
    // faceCompactList (a list of N+1 offsets, then the flat list of point labels), as
    // the mesh keeps them (compressed rows).
    LabelRows readFaces();

    // ASCII tokens.
    bool atEnd();                     // only whitespace and comments remain
    bool nextIs(char c);              // the next token starts with c (not consumed)
    void expect(char c);              // consumes c or throws
    std::string readWord();           // a word or a quoted string (without the quotes)
    Label readLabel();
    Scalar readScalar();
    // Skips a dictionary entry's value up to and including its ';' (nested lists too).
    void skipToSemicolon();

    [[noreturn]] void fail(const std::string& reason) const;

private:
    void readHeader();
    void skipSpace();
    bool readListStart(Label& size);  // size and '('; false for an empty binary list
    template <class T, class Decode, class Read>
    std::vector<T> readNumberList(std::size_t bytes, Decode decode, Read read);
    const char* readRaw(std::size_t bytes);
    Label decodeLabel(const char* p) const;
    Scalar decodeScalar(const char* p) const;
    void readFace(LabelRows& faces);  // appends one face
    std::string describeNext() const;

    std::string fileName_;
    std::string content_;
    std::size_t pos_ = 0;
    FoamHeader header_;
};

}  // namespace keelson::openfoam
