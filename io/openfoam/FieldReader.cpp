#include "io/openfoam/FieldReader.h"

#include "io/openfoam/FoamFileData.h"
#include "io/openfoam/FoamInput.h"

namespace keelson::openfoam {

namespace {

FoamInput open(const std::filesystem::path& file, const std::string& expectedClass)
{
    FoamFileData data = readFoamFileData(file);
    FoamInput in(data.path.string(), std::move(data.bytes));
    if (in.header().className != expectedClass) {
        in.fail("the file is a " + in.header().className + ", not a " + expectedClass);
    }
    return in;
}

// Moves `in` past the top-level entries before `key` (dimensions and the like), up to
// just after the key itself.
void findEntry(FoamInput& in, const std::string& key)
{
    while (!in.atEnd()) {
        const std::string word = in.readWord();
        if (word == key) return;
        if (word == "boundaryField") break;  // a dictionary: internalField comes before it
        in.skipToSemicolon();
    }
    in.fail("no '" + key + "' entry");
}

Vec3 readVector(FoamInput& in)
{
    in.expect('(');
    Vec3 v;
    for (int c = 0; c < 3; ++c) v[c] = in.readScalar();
    in.expect(')');
    return v;
}

Scalar readOne(FoamInput& in, Scalar*)
{
    return in.readScalar();
}
Vec3 readOne(FoamInput& in, Vec3*)
{
    return readVector(in);
}
ScalarList readList(FoamInput& in, Scalar*)
{
    return in.readScalarList();
}
VectorList readList(FoamInput& in, Vec3*)
{
    return in.readVectorList();
}
const char* listType(Scalar*)
{
    return "List<scalar>";
}
const char* listType(Vec3*)
{
    return "List<vector>";
}

// After the entry's key: `uniform V` (one value) or `nonuniform List<T> N(...)`, up to and
// including the ';'.
template <class T>
std::vector<T> readValues(FoamInput& in, const std::string& entry)
{
    const std::string kind = in.readWord();
    std::vector<T> values;
    if (kind == "uniform") {
        values.push_back(readOne(in, static_cast<T*>(nullptr)));
    } else if (kind == "nonuniform") {
        const std::string type = in.readWord();
        const std::string expected = listType(static_cast<T*>(nullptr));
        if (type != expected) in.fail(entry + ": expected a " + expected + ", found " + type);
        values = readList(in, static_cast<T*>(nullptr));
    } else {
        in.fail(entry + ": expected 'uniform' or 'nonuniform', found '" + kind + "'");
    }
    in.expect(';');
    return values;
}

// An entry whose value is not wanted. A nonuniform list is read as a list (its binary
// form is no text to skip); anything else up to its ';'.
void skipEntry(FoamInput& in)
{
    if (in.nextIs('n')) {
        const std::string kind = in.readWord();
        if (kind == "nonuniform") {
            const std::string type = in.readWord();
            if (type == "List<scalar>") {
                in.readScalarList();
            } else if (type == "List<vector>") {
                in.readVectorList();
            } else {
                in.fail("cannot read a nonuniform " + type);
            }
            in.expect(';');
            return;
        }
    }
    in.skipToSemicolon();
}

template <class T>
FieldValues<T> readField(const std::filesystem::path& file, const std::string& className,
                         Label nCells)
{
    FoamInput in = open(file, className);
    findEntry(in, "internalField");
    FieldValues<T> field;
    field.cells = readValues<T>(in, "internalField");
    if (field.cells.size() == 1) {
        field.cells.assign(static_cast<std::size_t>(nCells), field.cells.front());
    } else if (static_cast<Label>(field.cells.size()) != nCells) {
        in.fail("internalField: " + std::to_string(field.cells.size()) + " values for a mesh of " +
                std::to_string(nCells) + " cells");
    }
    // boundaryField { PATCH { type ...; value ...; ... } ... }
    while (!in.atEnd() && in.readWord() != "boundaryField") in.skipToSemicolon();
    if (in.atEnd()) return field;
    in.expect('{');
    while (!in.nextIs('}')) {
        const std::string patch = in.readWord();
        in.expect('{');
        while (!in.nextIs('}')) {
            const std::string key = in.readWord();
            if (key == "value") {
                field.patches[patch] = readValues<T>(in, "boundaryField/" + patch + "/value");
            } else {
                skipEntry(in);
            }
        }
        in.expect('}');
    }
    in.expect('}');
    return field;
}

}  // namespace

FieldValues<Scalar> readScalarField(const std::filesystem::path& file, Label nCells)
{
    return readField<Scalar>(file, "volScalarField", nCells);
}

FieldValues<Vec3> readVectorField(const std::filesystem::path& file, Label nCells)
{
    return readField<Vec3>(file, "volVectorField", nCells);
}

ScalarList readCellScalars(const std::filesystem::path& file, Label nCells)
{
    return readScalarField(file, nCells).cells;
}

VectorList readCellVectors(const std::filesystem::path& file, Label nCells)
{
    return readVectorField(file, nCells).cells;
}

Vec3 readUniformVector(const std::filesystem::path& file)
{
    FoamInput in = open(file, "uniformDimensionedVectorField");
    findEntry(in, "value");
    const Vec3 v = readVector(in);
    in.expect(';');
    return v;
}

}  // namespace keelson::openfoam
