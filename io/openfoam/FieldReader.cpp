#include "io/openfoam/FieldReader.h"

#include <string>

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

template <class T, class ReadOne, class ReadList>
std::vector<T> readCells(const std::filesystem::path& file, const std::string& className,
                         const std::string& listType, Label nCells, ReadOne readOne,
                         ReadList readList)
{
    FoamInput in = open(file, className);
    findEntry(in, "internalField");
    const std::string kind = in.readWord();
    std::vector<T> values;
    if (kind == "uniform") {
        values.assign(static_cast<std::size_t>(nCells), readOne(in));
    } else if (kind == "nonuniform") {
        const std::string type = in.readWord();
        if (type != listType) in.fail("internalField: expected a " + listType + ", found " + type);
        values = readList(in);
        if (static_cast<Label>(values.size()) != nCells) {
            in.fail("internalField: " + std::to_string(values.size()) + " values for a mesh of " +
                    std::to_string(nCells) + " cells");
        }
    } else {
        in.fail("internalField: expected 'uniform' or 'nonuniform', found '" + kind + "'");
    }
    in.expect(';');
    return values;
}

}  // namespace

ScalarList readCellScalars(const std::filesystem::path& file, Label nCells)
{
    return readCells<Scalar>(
        file, "volScalarField", "List<scalar>", nCells,
        [](FoamInput& in) { return in.readScalar(); },
        [](FoamInput& in) { return in.readScalarList(); });
}

VectorList readCellVectors(const std::filesystem::path& file, Label nCells)
{
    return readCells<Vec3>(
        file, "volVectorField", "List<vector>", nCells,
        [](FoamInput& in) { return readVector(in); },
        [](FoamInput& in) { return in.readVectorList(); });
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
