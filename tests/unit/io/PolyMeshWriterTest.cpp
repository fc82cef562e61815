// writePolyMesh followed by readPolyMesh returns the identical mesh, in ASCII and binary,
// compressed or not.
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/openfoam/PolyMeshReader.h"
#include "io/openfoam/PolyMeshWriter.h"
#include "solver/mesh/BlockMesher.h"
#include "tests/unit/io/PolyMeshTestSupport.h"
#include "tests/unit/solver/BlockMesherTestCases.h"

namespace keelson {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;
using openfoam::FoamFormat;

struct Variant {
    FoamFormat format;
    bool compress;
    const char* name;
};

const Variant variants[] = {{FoamFormat::Ascii, false, "ascii"},
                            {FoamFormat::Binary, false, "binary"},
                            {FoamFormat::Ascii, true, "asciiGz"},
                            {FoamFormat::Binary, true, "binaryGz"}};

TEST(PolyMeshWriter, RoundTripIsExactInEveryFormat)
{
    // The graded blocks have points with all 53 bits of mantissa in use; the damBreak
    // mesh has an empty patch and 5 patches.
    for (const BlockMeshDescription& d :
         {meshtest::gradedBlocksDescription(), meshtest::damBreakDescription()}) {
        const PolyMesh mesh = generateBlockMesh(d);
        for (const Variant& v : variants) {
            SCOPED_TRACE(v.name);
            meshtest::ScratchDir scratch(std::string("writer-") + v.name);
            const fs::path dir = scratch.path() / "constant/polyMesh";
            openfoam::writePolyMesh(mesh, dir, {v.format, v.compress});
            // ASCII numbers are written in their shortest exact form: a bitwise round trip.
            meshtest::expectSameMesh(openfoam::readPolyMesh(dir), mesh, 0.0);
            EXPECT_EQ(fs::exists(dir / "points.gz"), v.compress);
            EXPECT_EQ(fs::exists(dir / "points"), !v.compress);
            EXPECT_TRUE(fs::exists(dir / "boundary"));  // never compressed, as in OpenFOAM
        }
    }
}

TEST(PolyMeshWriter, WritesOpenFoamHeadersAndLayout)
{
    const PolyMesh mesh = generateBlockMesh(meshtest::damBreakDescription());
    meshtest::ScratchDir scratch("writer-layout");
    openfoam::writePolyMesh(mesh, scratch.path(), {FoamFormat::Binary, false});
    const std::string faces = meshtest::readText(scratch.path() / "faces");
    EXPECT_THAT(faces, HasSubstr("format      binary;"));
    EXPECT_THAT(faces, HasSubstr("class       faceCompactList;"));
    EXPECT_THAT(faces, HasSubstr("arch        \"LSB;label=32;scalar=64\";"));
    // faceCompactList: 9177 offsets, then 4 x 9176 point labels, each as N\n(raw).
    EXPECT_THAT(faces, HasSubstr("\n9177\n("));
    EXPECT_THAT(faces, HasSubstr(")\n\n36704\n("));
    const std::string owner = meshtest::readText(scratch.path() / "owner");
    EXPECT_THAT(owner, HasSubstr("note        \"nPoints:4746  nCells:2268  nFaces:9176  "
                                 "nInternalFaces:4432\";"));
    const std::string boundary = meshtest::readText(scratch.path() / "boundary");
    EXPECT_THAT(boundary, HasSubstr("    defaultFaces\n    {\n        type            empty;\n"
                                    "        nFaces          4536;\n"
                                    "        startFace       4640;\n    }\n"));

    // The ASCII faces, owner and neighbour are those blockMesh wrote, line for line.
    openfoam::writePolyMesh(mesh, scratch.path(), {FoamFormat::Ascii, false});
    const auto body = [](const std::string& text) { return text.substr(text.find("\n\n9176\n(")); };
    const fs::path reference = meshtest::fixtureDir() / "damBreak/constant/polyMesh";
    const std::string ours = meshtest::readText(scratch.path() / "faces");
    const std::string theirs = meshtest::readText(reference / "faces");
    EXPECT_EQ(body(ours).substr(0, body(ours).rfind(')')),
              body(theirs).substr(0, body(theirs).rfind(')')));
}

TEST(PolyMeshWriter, CompressedWriteReplacesAnUncompressedCopy)
{
    const PolyMesh mesh = generateBlockMesh(meshtest::gradedBlocksDescription());
    meshtest::ScratchDir scratch("writer-replace");
    openfoam::writePolyMesh(mesh, scratch.path(), {FoamFormat::Ascii, false});
    openfoam::writePolyMesh(mesh, scratch.path(), {FoamFormat::Binary, true});
    for (const char* name : {"points", "faces", "owner", "neighbour"}) {
        EXPECT_FALSE(fs::exists(scratch.path() / name)) << name;
        EXPECT_TRUE(fs::exists(scratch.path() / (std::string(name) + ".gz"))) << name;
    }
    meshtest::expectSameMesh(openfoam::readPolyMesh(scratch.path()), mesh, 0.0);
}

TEST(PolyMeshWriter, UnwritableFolderIsNamed)
{
    const PolyMesh mesh = generateBlockMesh(meshtest::gradedBlocksDescription());
    meshtest::ScratchDir scratch("writer-unwritable");
    meshtest::writeText(scratch.path() / "file", "not a folder");
    try {
        openfoam::writePolyMesh(mesh, scratch.path() / "file" / "polyMesh");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_THAT(e.what(), HasSubstr("file/polyMesh: cannot create the folder"));
    }
}

}  // namespace
}  // namespace keelson
