#pragma once
// Helpers for the polyMesh reader and writer tests: mesh comparison and a scratch folder.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "solver/mesh/PolyMesh.h"

namespace keelson::meshtest {

// Same topology and patches; points within `pointTolerance` (0: bitwise equal values).
inline void expectSameMesh(const PolyMesh& a, const PolyMesh& b, Scalar pointTolerance)
{
    ASSERT_EQ(a.nPoints(), b.nPoints());
    ASSERT_EQ(a.nFaces(), b.nFaces());
    ASSERT_EQ(a.nInternalFaces(), b.nInternalFaces());
    ASSERT_EQ(a.nCells(), b.nCells());
    Scalar maxDistance = 0;
    for (Label p = 0; p < a.nPoints(); ++p) {
        maxDistance = std::max(maxDistance, (a.points()[p] - b.points()[p]).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(maxDistance, pointTolerance);
    Label firstDifferentFace = -1;
    for (Label f = 0; f < a.nFaces() && firstDifferentFace < 0; ++f) {
        if (!std::ranges::equal(a.faces()[f], b.faces()[f])) firstDifferentFace = f;
    }
    EXPECT_EQ(firstDifferentFace, -1) << "first face that differs";
    EXPECT_EQ(a.owner(), b.owner());
    EXPECT_EQ(a.neighbour(), b.neighbour());
    ASSERT_EQ(a.patches().size(), b.patches().size());
    for (std::size_t p = 0; p < a.patches().size(); ++p) {
        EXPECT_EQ(a.patches()[p].name, b.patches()[p].name);
        EXPECT_EQ(a.patches()[p].type, b.patches()[p].type) << a.patches()[p].name;
        EXPECT_EQ(a.patches()[p].start, b.patches()[p].start) << a.patches()[p].name;
        EXPECT_EQ(a.patches()[p].size, b.patches()[p].size) << a.patches()[p].name;
    }
}

// A fresh folder under the system temporary folder, removed with its content at the end.
class ScratchDir {
public:
    explicit ScratchDir(const std::string& name)
        : path_(std::filesystem::temp_directory_path() /
                ("keelson-" + name + "-" + std::to_string(::getpid())))
    {
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() { std::filesystem::remove_all(path_); }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

inline std::string readText(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void writeText(const std::filesystem::path& file, const std::string& text)
{
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

inline const std::filesystem::path& fixtureDir()
{
    static const std::filesystem::path dir = std::filesystem::path(KEELSON_TEST_DATA_DIR) / "openfoam";
    return dir;
}

}  // namespace keelson::meshtest
