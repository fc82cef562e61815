// The case file's /turbulence section at setup (io/setup/CaseRun.cpp): the format
// describes the k-omega SST model, the solver computes laminar flow only, so a case that
// asks for the model is refused before the mesh is built, naming file, pointer and reason,
// instead of running as laminar flow.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/case/CaseFile.h"
#include "io/setup/CaseRun.h"

using namespace keelson;
using nlohmann::json;

namespace {

const std::filesystem::path kDamBreak = std::filesystem::path(KEELSON_SOURCE_DIR) / "resources" /
                                        "cases" / "damBreak" / "damBreak.json";

std::string setupMessage(const json& document)
{
    CaseRunOptions options;
    options.writeFields = false;
    options.resultsDirectory = std::filesystem::temp_directory_path() / "keelson-turbulence-test";
    try {
        CaseRun run(document, kDamBreak, options);
    } catch (const CaseSetupError& e) {
        return e.what();
    }
    return "accepted";
}

}  // namespace

TEST(TurbulenceFromCase, TheSstModelIsRefusedNotRunAsLaminarFlow)
{
    json document = loadCase(kDamBreak);
    document["turbulence"] = {{"model", "kOmegaSST"}};
    document["initialConditions"]["k"] = 1e-4;
    document["initialConditions"]["omega"] = 1.0;
    // A valid case file: the refusal is the setup's, not the schema's.
    ASSERT_TRUE(validateCase(document, "damBreak.json").empty());
    EXPECT_EQ(setupMessage(document),
              "damBreak.json: /turbulence/model: the 'kOmegaSST' turbulence model is not in "
              "this version's solver, which computes laminar flow only; set it to 'laminar' to "
              "run the case without one");
}

TEST(TurbulenceFromCase, LaminarAndNoSectionAreAccepted)
{
    json document = loadCase(kDamBreak);
    ASSERT_EQ(document["turbulence"]["model"], "laminar");
    EXPECT_EQ(setupMessage(document), "accepted");
    document.erase("turbulence");
    EXPECT_EQ(setupMessage(document), "accepted");
}
