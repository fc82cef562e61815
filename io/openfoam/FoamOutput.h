#pragma once
// Building the content of OpenFOAM files: the FoamFile header and lists in ASCII or
// binary form (the counterpart of FoamInput). Content is appended to a std::string and
// written in one piece with writeFoamFileData().
//
// ASCII numbers are written in the shortest form that reads back to the same double
// (std::to_chars), so an ASCII round trip is exact. Binary lists are little-endian
// 32-bit labels and 64-bit scalars, declared as arch "LSB;label=32;scalar=64".

#include <string>
#include <vector>

#include "io/openfoam/FoamInput.h"
#include "solver/core/Types.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson::openfoam {

// Banner comment and FoamFile dictionary, e.g. foamHeader(FoamFormat::Binary,
// "vectorField", "constant/polyMesh", "points"). `note` is left out when empty.
std::string foamHeader(FoamFormat format, const std::string& className,
                       const std::string& location, const std::string& object,
                       const std::string& note = "");

// The closing comment line OpenFOAM puts at the end of every file.
void appendFoamFooter(std::string& out);

// Dictionary text: a number in its shortest exact form, "(items)", a vector "(x y z)",
// yes or no, an entry "key value;" with the value at column indent + 16 (as OpenFOAM
// aligns its own), and a whole ASCII dictionary file (header, body, closing line).
std::string foamNumber(Scalar value);
std::string parenthesised(const std::string& items);
std::string foamVector(const Vec3& v);
std::string foamYesNo(bool b);
std::string foamEntry(const std::string& key, const std::string& value, int indent = 4);
std::string foamDictionaryFile(const std::string& location, const std::string& object,
                               const std::string& body,
                               const std::string& className = "dictionary");

void appendLabelList(std::string& out, const LabelList& list, FoamFormat format);
void appendVectorList(std::string& out, const VectorList& list, FoamFormat format);
void appendScalarList(std::string& out, const ScalarList& list, FoamFormat format);
void appendScalar(std::string& out, Scalar value);
void appendLabel(std::string& out, Label value);

// ASCII faceList: N ( k(a b c ...) ... ), as OpenFOAM writes faces in ASCII.
void appendFaceList(std::string& out, const LabelRows& faces);
// faceCompactList: N+1 offsets, then the flat point labels (OpenFOAM's binary faces).
void appendFaceCompactList(std::string& out, const LabelRows& faces,
                           FoamFormat format);

}  // namespace keelson::openfoam
