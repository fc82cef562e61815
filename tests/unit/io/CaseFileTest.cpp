// Case files: the example loads, each kind of bad input gets its specific message (file,
// JSON pointer or line:column, reason) and kind, defaults are filled, save -> load
// round-trips every value exactly and writes atomically.
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "io/case/CaseFile.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;

const fs::path kCases = fs::path(KEELSON_TEST_DATA_DIR) / "cases";
const fs::path kDamBreak = fs::path(KEELSON_SOURCE_DIR) / "resources/cases/damBreak/damBreak.json";

std::string readText(const fs::path& file)
{
    std::ifstream stream(file, std::ios::binary);
    std::ostringstream text;
    text << stream.rdbuf();
    return text.str();
}

// A fresh folder per test, removed afterwards.
class TemporaryFolder {
public:
    TemporaryFolder()
        : path_(fs::temp_directory_path() /
                ("keelson-case-test-" + std::to_string(::getpid()) + "-" +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name()))
    {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TemporaryFolder() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

CaseError loadError(const fs::path& file)
{
    try {
        loadCase(file);
    } catch (const CaseError& error) {
        return error;
    }
    ADD_FAILURE() << file << " loaded without error";
    return CaseError(CaseProblem{});
}

TEST(CaseFile, DamBreakExampleLoadsAndValidates)
{
    const nlohmann::json raw = nlohmann::json::parse(readText(kDamBreak));
    EXPECT_TRUE(validateCase(raw, "damBreak.json").empty());

    const nlohmann::json damBreak = loadCase(kDamBreak);
    EXPECT_EQ(damBreak["keelson"], kCaseFormatVersion);
    EXPECT_EQ(damBreak["mesh"]["convertToMeters"], 0.146);
    EXPECT_EQ(damBreak["mesh"]["vertices"].size(), 24u);
    // OpenFOAM's damBreak has 2268 cells (checkMesh on the tutorial's blockMesh output).
    int cells = 0;
    for (const auto& block : damBreak["mesh"]["blocks"]) {
        cells += block["cells"][0].get<int>() * block["cells"][1].get<int>() *
                 block["cells"][2].get<int>();
    }
    EXPECT_EQ(cells, 2268);
    EXPECT_EQ(damBreak["mesh"]["patches"][4]["faces"].size(), 10u);
    EXPECT_EQ(damBreak["boundaryConditions"]["atmosphere"]["p_rgh"]["type"], "totalPressure");
    EXPECT_EQ(damBreak["solver"]["pressure"]["relTol"], 0.05);
    EXPECT_EQ(damBreak["initialConditions"]["alpha"]["regions"][0]["box"]["max"][0], 0.1461);
}

TEST(CaseFile, SmallestCompleteCaseLoads)
{
    EXPECT_NO_THROW(loadCase(kCases / "cavity.json"));
    EXPECT_TRUE(findCaseProblems(kCases / "cavity.json").empty());
}

struct BadInput {
    const char* file;
    CaseErrorKind kind;
    const char* messageAfterPath;  // the message is "<path><this>"
};

class CaseFileBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CaseFileBadInput, GivesTheSpecificMessageAndKind)
{
    const BadInput& bad = GetParam();
    const fs::path file = kCases / bad.file;
    const CaseError error = loadError(file);
    EXPECT_EQ(std::string(error.what()), file.string() + bad.messageAfterPath);
    EXPECT_EQ(error.kind, bad.kind);
    EXPECT_EQ(error.file, file.string());
    EXPECT_EQ(error.exitCode(), static_cast<int>(bad.kind));

    // The GUI's list starts with the same problem.
    const std::vector<CaseProblem> problems = findCaseProblems(file);
    ASSERT_FALSE(problems.empty());
    EXPECT_EQ(problems.front().message(), error.what());
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, CaseFileBadInput,
    ::testing::Values(
        // 35 complete lines, then the end of the file: line 36, column 1.
        BadInput{"truncated.json", CaseErrorKind::Malformed,
                 ":36:1: malformed JSON: unexpected end of input; expected string literal"},
        // A trailing comma after "maxCo" on line 37; the '}' on line 38 is unexpected.
        BadInput{"malformed.json", CaseErrorKind::Malformed,
                 ":38:3: malformed JSON: unexpected '}'; expected string literal"},
        BadInput{"duplicateKey.json", CaseErrorKind::Malformed,
                 ": /solver: malformed JSON: duplicate key 'deltaT'"},
        BadInput{"wrongType.json", CaseErrorKind::WrongType,
                 ": /solver/endTime: expected a number, got a string"},
        BadInput{"unknownKey.json", CaseErrorKind::UnknownKey,
                 ": /solver: unknown key 'maxCourant'; did you mean 'maxCo'?"},
        BadInput{"missingKey.json", CaseErrorKind::MissingKey,
                 ": /fluids/water: missing required key 'density'"},
        BadInput{"outOfRange.json", CaseErrorKind::OutOfRange,
                 ": /solver/maxCo: -1 must be greater than 0"},
        BadInput{"newerVersion.json", CaseErrorKind::UnsupportedVersion,
                 ": /keelson: the case is in format version 2, newer than this Keelson reads "
                 "(1); open it with a newer Keelson"},
        BadInput{"badMeshType.json", CaseErrorKind::InvalidValue,
                 ": /mesh/type: 'block' is not one of 'blocks', 'openfoam', 'sphereInTank', "
                 "'axisymmetricSphereInTank'; "
                 "did you mean 'blocks'?"},
        BadInput{"unknownPatch.json", CaseErrorKind::UnknownKey,
                 ": /boundaryConditions/wall: the mesh has no patch 'wall'; did you mean "
                 "'walls'?"}),
    [](const ::testing::TestParamInfo<BadInput>& info) {
        return fs::path(info.param.file).stem().string();
    });

TEST(CaseFile, MissingFileIsAFileAccessError)
{
    const fs::path file = kCases / "doesNotExist.json";
    const CaseError error = loadError(file);
    EXPECT_EQ(std::string(error.what()),
              file.string() + ": cannot read: No such file or directory");
    EXPECT_EQ(error.kind, CaseErrorKind::FileAccess);
}

TEST(CaseFile, ReadCaseParsesWithoutValidating)
{
    // An editor opens a case with schema problems in order to fix them.
    const nlohmann::json document = readCase(kCases / "unknownKey.json");
    EXPECT_EQ(document["solver"]["maxCourant"], 0.5);
    EXPECT_FALSE(document["solver"].contains("maxAlphaCo"));  // no defaults filled
    EXPECT_EQ(validateCase(document, "unknownKey.json").size(), 1u);

    EXPECT_EQ(loadError(kCases / "truncated.json").kind, CaseErrorKind::Malformed);
    try {
        readCase(kCases / "truncated.json");
        FAIL() << "a truncated file parsed";
    } catch (const CaseError& error) {
        EXPECT_EQ(error.kind, CaseErrorKind::Malformed);
        EXPECT_EQ(error.line, 36);
    }
}

TEST(CaseFile, LoadCaseFromTextNamesTheGivenFile)
{
    try {
        loadCaseFromText("{\"keelson\": 1,}", "typed in the editor");
        FAIL() << "a trailing comma parsed";
    } catch (const CaseError& error) {
        EXPECT_EQ(
            std::string(error.what()),
            "typed in the editor:1:15: malformed JSON: unexpected '}'; expected string literal");
    }
    const nlohmann::json cavity = loadCaseFromText(
        nlohmann::json::parse(readText(kCases / "cavity.json")).dump(), "cavity (memory)");
    EXPECT_EQ(cavity, loadCase(kCases / "cavity.json"));
}

TEST(CaseFile, ValidateCaseListsEveryProblemInDocumentOrder)
{
    nlohmann::json document = loadCase(kCases / "cavity.json");
    document["solver"]["maxCo"] = -1;
    document["solver"]["endTime"] = "soon";
    document["fluids"]["air"].erase("kinematicViscosity");
    document["turbulence"]["model"] = "kEpsilon";

    const std::vector<CaseProblem> problems = validateCase(document, "edited.json");
    ASSERT_EQ(problems.size(), 4u);
    EXPECT_EQ(problems[0].message(),
              "edited.json: /fluids/air: missing required key 'kinematicViscosity'");
    EXPECT_EQ(problems[1].message(),
              "edited.json: /turbulence/model: 'kEpsilon' is not one of 'laminar', 'kOmegaSST'");
    EXPECT_EQ(problems[2].message(),
              "edited.json: /solver/endTime: expected a number, got a string");
    EXPECT_EQ(problems[3].message(), "edited.json: /solver/maxCo: -1 must be greater than 0");
    EXPECT_EQ(problems[3].kind, CaseErrorKind::OutOfRange);
}

TEST(CaseFile, MinimumIsWordedAsTheLimit)
{
    nlohmann::json document = loadCase(kCases / "cavity.json");
    document["solver"]["startTime"] = -1;
    const std::vector<CaseProblem> problems = validateCase(document, "damBreak.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(), "damBreak.json: /solver/startTime: -1 is below the minimum 0");
}

TEST(CaseFile, DefaultsAreFilledForAbsentOptionalKeys)
{
    const nlohmann::json cavity = loadCase(kCases / "cavity.json");
    EXPECT_EQ(cavity["solver"]["maxCo"], 0.5);  // given, kept
    EXPECT_EQ(cavity["solver"]["maxAlphaCo"], 1);
    EXPECT_EQ(cavity["solver"]["startTime"], 0);
    EXPECT_EQ(cavity["solver"]["adjustTimeStep"], true);
    EXPECT_EQ(cavity["solver"]["nCorrectors"], 3);
    EXPECT_EQ(cavity["solver"]["alpha"]["nAlphaCorr"], 2);
    EXPECT_EQ(cavity["solver"]["alpha"]["nLimiterIter"], 3);
    EXPECT_EQ(cavity["solver"]["schemes"]["divAlpha"], "vanLeer");
    EXPECT_EQ(cavity["solver"]["pressure"]["tolerance"], 1e-7);
    EXPECT_EQ(cavity["solver"]["pressure"]["finalRelTol"], 0);
    EXPECT_EQ(cavity["solver"]["velocity"]["maxIterations"], 1000);
    EXPECT_EQ(cavity["solver"]["divergence"]["maxCourant"], 10);
    EXPECT_EQ(cavity["fluids"]["surfaceTension"], 0.07);
    EXPECT_EQ(cavity["turbulence"], (nlohmann::json{{"model", "laminar"}}));
    EXPECT_EQ(cavity["initialConditions"]["U"], (nlohmann::json{0, 0, 0}));
    EXPECT_EQ(cavity["initialConditions"]["alpha"]["regions"], nlohmann::json::array());
    EXPECT_EQ(cavity["mesh"]["blocks"][0]["grading"], (nlohmann::json{1, 1, 1}));
    EXPECT_EQ(cavity["mesh"]["defaultPatch"],
              (nlohmann::json{{"name", "defaultFaces"}, {"type", "empty"}}));
    EXPECT_EQ(cavity["output"]["directory"], "results");
    EXPECT_EQ(cavity["monitors"]["waterVolume"], true);
    EXPECT_EQ(cavity["figures"], nlohmann::json::array());
    EXPECT_FALSE(cavity.contains("motion"));  // optional sections without defaults stay out
    EXPECT_TRUE(validateCase(cavity, "filled.json").empty());
}

TEST(CaseFile, ConditionalDefaultsFollowTheTurbulenceModel)
{
    nlohmann::json document = nlohmann::json::parse(readText(kCases / "cavity.json"));
    document["turbulence"] = {{"model", "kOmegaSST"}};
    EXPECT_EQ(validateCase(document, "sst.json").front().message(),
              "sst.json: missing required key 'initialConditions' (the kOmegaSST model needs "
              "initial k and omega)");
    document["initialConditions"] = {{"k", 1e-4}};
    EXPECT_EQ(validateCase(document, "sst.json").front().message(),
              "sst.json: /initialConditions: missing required key 'omega' (the kOmegaSST model "
              "needs initial k and omega)");
    document["initialConditions"]["omega"] = 1.0;
    ASSERT_TRUE(validateCase(document, "sst.json").empty());

    fillCaseDefaults(document);
    EXPECT_EQ(document["turbulence"]["wallTreatment"], "wallFunctions");
    EXPECT_EQ(document["turbulence"]["coefficients"]["betaStar"], 0.09);
    EXPECT_EQ(document["turbulence"]["coefficients"]["a1"], 0.31);
    EXPECT_TRUE(validateCase(document, "sst.json").empty());
}

TEST(CaseFile, LoadSaveLoadRoundTripsEveryValue)
{
    TemporaryFolder folder;
    const nlohmann::json first = loadCase(kDamBreak);
    saveCase(first, folder.path() / "damBreak.json");
    const nlohmann::json second = loadCase(folder.path() / "damBreak.json");
    EXPECT_EQ(first, second);

    // Saving again writes the same bytes: the order of keys is stable.
    saveCase(second, folder.path() / "again.json");
    EXPECT_EQ(readText(folder.path() / "damBreak.json"), readText(folder.path() / "again.json"));
}

TEST(CaseFile, DoublesRoundTripToTheLastBit)
{
    TemporaryFolder folder;
    nlohmann::json document = loadCase(kCases / "cavity.json");
    const double awkward[] = {
        0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, 4.9406564584124654e-324, 1.7976931348623157e308,
        -2.5e-17};
    for (std::size_t i = 0; i < std::size(awkward); ++i) {
        document["mesh"]["vertices"][i % 8][i / 8 + 1] = awkward[i];
    }
    saveCase(document, folder.path() / "awkward.json");
    const nlohmann::json text = nlohmann::json::parse(readText(folder.path() / "awkward.json"));
    for (std::size_t i = 0; i < std::size(awkward); ++i) {
        const double back = text["mesh"]["vertices"][i % 8][i / 8 + 1].get<double>();
        EXPECT_EQ(std::bit_cast<std::uint64_t>(back), std::bit_cast<std::uint64_t>(awkward[i]))
            << "value " << i;
    }
    EXPECT_EQ(text, document);
}

TEST(CaseFile, SavedTextFollowsTheSchemaOrder)
{
    const std::string text = formatCase(loadCase(kCases / "cavity.json"));
    const auto at = [&](const char* key) { return text.find(std::string("\n  \"") + key + "\":"); };
    EXPECT_EQ(text.rfind("{\n  \"keelson\": 1,\n  \"name\": \"cavity\",\n", 0), 0u);
    EXPECT_LT(at("mesh"), at("fluids"));
    EXPECT_LT(at("fluids"), at("turbulence"));
    EXPECT_LT(at("boundaryConditions"), at("solver"));
    EXPECT_LT(at("solver"), at("output"));
    EXPECT_LT(at("output"), at("monitors"));
    // Patch names, which the schema does not list, are alphabetical.
    EXPECT_LT(text.find("\"defaultFaces\": {"), text.find("\"walls\": {"));
    EXPECT_NE(text.find("\"vertices\": [0, 1, 2, 3, 4, 5, 6, 7]"), std::string::npos);
}

TEST(CaseFile, SaveReplacesAtomicallyAndLeavesNoTemporaryFile)
{
    TemporaryFolder folder;
    const fs::path file = folder.path() / "case.json";
    std::ofstream(file) << "old contents";
    const nlohmann::json cavity = loadCase(kCases / "cavity.json");
    saveCase(cavity, file);
    EXPECT_EQ(loadCase(file), cavity);
    EXPECT_EQ(std::distance(fs::directory_iterator(folder.path()), fs::directory_iterator()), 1);
}

TEST(CaseFile, SaveIntoAMissingFolderFailsAndWritesNothing)
{
    TemporaryFolder folder;
    const fs::path file = folder.path() / "missing" / "case.json";
    try {
        saveCase(loadCase(kCases / "cavity.json"), file);
        FAIL() << "saved into a folder that does not exist";
    } catch (const CaseError& error) {
        EXPECT_EQ(error.kind, CaseErrorKind::FileAccess);
        EXPECT_EQ(std::string(error.what()),
                  file.string() + ": cannot write: No such file or directory");
    }
    EXPECT_TRUE(fs::is_empty(folder.path()));
}

TEST(CaseFile, RelativePathsAreRelativeToTheCaseFolder)
{
    EXPECT_EQ(resolveCasePath("/cases/dam/damBreak.json", "results"),
              fs::path("/cases/dam/results"));
    EXPECT_EQ(resolveCasePath("/cases/dam/damBreak.json", "/data/mesh"), fs::path("/data/mesh"));
    EXPECT_EQ(resolveCasePath("damBreak.json", "constant/polyMesh"), fs::path("constant/polyMesh"));
}

}  // namespace
}  // namespace keelson
