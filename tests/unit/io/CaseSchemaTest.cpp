// The case schema itself: every number states its unit, every object rejects unknown keys,
// every default satisfies its own constraints, every section accepts a real use, and the
// message walker (SchemaChecker) agrees with valijson, which decides validity.
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/case/CaseFile.h"
#include "io/case/CaseSchema.h"
#include "io/case/JsonText.h"

namespace keelson {
namespace {

namespace fs = std::filesystem;
using OJson = nlohmann::ordered_json;

const fs::path kCases = fs::path(KEELSON_TEST_DATA_DIR) / "cases";
const fs::path kDamBreak = fs::path(KEELSON_SOURCE_DIR) / "resources/cases/damBreak/damBreak.json";

nlohmann::json readJson(const fs::path& file)
{
    return nlohmann::json::parse(std::ifstream(file));
}

// Calls `visit(node, path)` for every object node of the schema.
void forEachNode(const OJson& node, const std::string& path,
                 const std::function<void(const OJson&, const std::string&)>& visit)
{
    if (node.is_object()) {
        visit(node, path);
        for (auto it = node.begin(); it != node.end(); ++it) {
            forEachNode(it.value(), path + "/" + it.key(), visit);
        }
    } else if (node.is_array()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
            forEachNode(node[i], path + "/" + std::to_string(i), visit);
        }
    }
}

bool isNumeric(const OJson& node, const SchemaChecker& checker)
{
    const OJson& resolved = checker.resolve(node);
    if (!resolved.is_object() || !resolved.contains("type")) {
        return false;
    }
    const OJson types =
        resolved["type"].is_array() ? resolved["type"] : OJson::array({resolved["type"]});
    bool array = false;
    for (const auto& type : types) {
        if (type == "number" || type == "integer") {
            return true;
        }
        array = array || type == "array";
    }
    return array && resolved.contains("items") && isNumeric(resolved["items"], checker);
}

std::string joined(const std::vector<std::string>& lines)
{
    std::string text;
    for (const std::string& line : lines) {
        text += "\n  " + line;
    }
    return text;
}

TEST(CaseSchema, EveryNumberStatesItsUnit)
{
    const SchemaChecker& checker = caseSchemaChecker();
    const std::regex unit(R"(\[[^\]]+\]$)");
    std::vector<std::string> missing;
    int numeric = 0;
    forEachNode(caseSchema(), "", [&](const OJson& node, const std::string& path) {
        if (!node.contains("properties")) {
            return;
        }
        for (auto it = node["properties"].begin(); it != node["properties"].end(); ++it) {
            const OJson& site = it.value();
            if (!isNumeric(site, checker)) {
                continue;
            }
            ++numeric;
            const OJson& resolved = checker.resolve(site);
            const std::string description = site.contains("description")
                                                ? site["description"].get<std::string>()
                                                : resolved.value("description", "");
            if (!std::regex_search(description, unit)) {
                missing.push_back(path + "/properties/" + it.key() + ": '" + description + "'");
            }
        }
    });
    EXPECT_GT(numeric, 100);  // the walk reached the schema's numbers
    EXPECT_TRUE(missing.empty()) << "numbers without a [unit] in their description:"
                                 << joined(missing);
}

TEST(CaseSchema, EveryObjectRejectsUnknownKeys)
{
    std::vector<std::string> open;
    int objects = 0;
    forEachNode(caseSchema(), "", [&](const OJson& node, const std::string& path) {
        if (node.contains("type") && node["type"] == "object") {
            ++objects;
            if (!node.contains("additionalProperties") || node["additionalProperties"] == true) {
                open.push_back(path);
            }
        }
    });
    EXPECT_GT(objects, 40);
    EXPECT_TRUE(open.empty()) << "objects that accept any key:" << joined(open);
}

TEST(CaseSchema, EveryDefaultSatisfiesItsOwnConstraints)
{
    const SchemaChecker& checker = caseSchemaChecker();
    std::vector<std::string> wrong;
    int defaults = 0;
    forEachNode(caseSchema(), "", [&](const OJson& node, const std::string& path) {
        // A bare {"default": ...} in a then-branch constrains nothing; the filled documents
        // below check those against the property they fill.
        if (!node.contains("default") || node.size() == 1) {
            return;
        }
        ++defaults;
        std::vector<CaseProblem> problems;
        checker.check(toSortedJson(node["default"]), node, path, problems);
        for (const CaseProblem& problem : problems) {
            wrong.push_back(problem.jsonPointer + ": " + problem.reason);
        }
    });
    EXPECT_GT(defaults, 60);
    EXPECT_TRUE(wrong.empty()) << joined(wrong);
}

TEST(CaseSchema, EveryOptionalSectionAcceptsARealUse)
{
    const nlohmann::json raw = readJson(kCases / "allSections.json");
    const std::vector<CaseProblem> problems = validateCase(raw, "allSections.json");
    EXPECT_TRUE(problems.empty()) << problems.front().message();

    const nlohmann::json filled = loadCase(kCases / "allSections.json");
    EXPECT_TRUE(validateCase(filled, "filled.json").empty());
    EXPECT_EQ(filled["geometry"]["surfaces"][0]["transform"]["scale"], 1);
    EXPECT_EQ(filled["motion"]["initialVelocity"], (nlohmann::json{0, 0, 0}));
    EXPECT_EQ(filled["turbulence"]["coefficients"]["alphaOmega2"], 0.856);
    EXPECT_EQ(filled["figures"][0]["isoValue"], 0.5);
    EXPECT_EQ(filled["figures"][1]["field"], "alpha");      // slice figures default to alpha
    EXPECT_FALSE(filled["figures"][2].contains("camera"));  // plots have no camera
    EXPECT_EQ(filled["monitors"]["gauges"][0]["points"], 100);
}

TEST(CaseSchema, AlternativesAreWordedByTheKeysThatSelectThem)
{
    nlohmann::json document = readJson(kCases / "allSections.json");
    document["motion"]["inertia"] = {{"Ixx", 30.0}, {"Iyy", 5400.0}, {"Izz", 5400.0}};
    std::vector<CaseProblem> problems = validateCase(document, "kcs.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(),
              "kcs.json: /motion: give only one of the keys 'inertia', 'radiiOfGyration'");

    document["motion"].erase("radiiOfGyration");
    EXPECT_TRUE(validateCase(document, "kcs.json").empty());
    document["motion"].erase("inertia");
    problems = validateCase(document, "kcs.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(),
              "kcs.json: /motion: missing one of the keys 'inertia', 'radiiOfGyration'");
    EXPECT_EQ(problems[0].kind, CaseErrorKind::MissingKey);

    document = readJson(kCases / "allSections.json");
    document["propulsion"]["actuatorDisks"][1]["operatingPoint"] = {{"thrust", 2.5}};
    problems = validateCase(document, "kcs.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(
        problems[0].message(),
        "kcs.json: /propulsion/actuatorDisks/1/operatingPoint: missing required key 'torque'");

    document = readJson(kCases / "allSections.json");
    document["boundaryConditions"]["inlet"]["U"].erase("value");
    problems = validateCase(document, "kcs.json");
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].message(),
              "kcs.json: /boundaryConditions/inlet/U: missing required key 'value' (a fixedValue "
              "condition gives its value)");
}

TEST(CaseSchema, MessagesNameTypesWordsAndLengths)
{
    nlohmann::json document = readJson(kDamBreak);
    document["solver"]["nCorrectors"] = 2.5;
    document["fluids"]["gravity"] = {0, -9.81};
    document["solver"]["schemes"]["divU"] = "linearupwind";
    document["monitors"]["probes"][0]["fields"] = {"p", "p"};
    document["name"] = "dam break";
    std::vector<std::string> messages;
    for (const CaseProblem& problem : validateCase(document, "d.json")) {
        messages.push_back(problem.message());
    }
    const std::vector<std::string> expected{
        "d.json: /name: 'dam break' does not match the pattern '^[A-Za-z_][A-Za-z0-9_.-]*$': "
        "names start with a letter or '_' and hold only letters, digits, '_', '.' and '-'",
        "d.json: /fluids/gravity: expected 3 items, got 2",
        "d.json: /solver/nCorrectors: expected an integer, got 2.5",
        "d.json: /solver/schemes/divU: 'linearupwind' is not one of 'upwind', 'linearUpwind', "
        "'vanLeer', 'limitedLinear'; did you mean 'linearUpwind'?",
        "d.json: /monitors/probes/0/fields/1: 'p' is listed twice (also at index 0)"};
    EXPECT_EQ(messages, expected);
}

// Every leaf of a complete case is replaced by a value of another type and by numbers far
// out of any range, every key is removed and a stray one added (once per place in the
// schema: /mesh/vertices/#/# stands for all vertices): for each variant the walker must
// find a problem exactly when valijson does.
class CaseSchemaMutation : public ::testing::TestWithParam<const char*> {};

TEST_P(CaseSchemaMutation, CheckerAgreesWithValijson)
{
    const SchemaChecker& checker = caseSchemaChecker();
    int mutations = 0;
    std::vector<std::string> disagreements;
    const auto compare = [&](const nlohmann::json& document, const std::string& what) {
        ++mutations;
        const bool walkerValid = checker.check(document).empty();
        const bool valijsonValid = validateWithValijson(document).empty();
        if (walkerValid != valijsonValid) {
            disagreements.push_back(
                what + (walkerValid ? ": only valijson objects" : ": only the walker objects"));
        }
        // The consistency rules read any schema-valid case without tripping over it.
        if (walkerValid && valijsonValid) {
            try {
                validateCase(document, "mutated.json");
            } catch (const std::exception& error) {
                disagreements.push_back(what + ": the consistency check threw " + error.what());
            }
        }
    };
    const auto placeOf = [](const std::string& pointer) {
        return std::regex_replace(pointer, std::regex("/[0-9]+"), "/#");
    };
    const nlohmann::json original = readJson(fs::path(KEELSON_SOURCE_DIR) / GetParam());
    compare(original, "the original");
    std::set<std::string> seen;
    const nlohmann::json flat = original.flatten();
    for (auto it = flat.begin(); it != flat.end(); ++it) {
        if (!seen.insert(placeOf(it.key())).second) {
            continue;
        }
        const nlohmann::json::json_pointer pointer(it.key());
        std::vector<nlohmann::json> replacements;
        if (it->is_number_integer()) {
            replacements = {"text", -1000000000, 1000000000, 0.5};
        } else if (it->is_number()) {
            replacements = {"text", -1e9, 1e9};
        } else {
            replacements = {12345};
        }
        for (const nlohmann::json& replacement : replacements) {
            nlohmann::json mutated = original;
            mutated[pointer] = replacement;
            compare(mutated, it.key() + " = " + replacement.dump());
        }
        nlohmann::json removed = original;
        nlohmann::json& parent = removed[pointer.parent_pointer()];
        if (parent.is_object()) {
            parent.erase(pointer.back());
            compare(removed, "without " + it.key());
        }
    }
    std::function<void(const nlohmann::json&, const nlohmann::json::json_pointer&)> addStray =
        [&](const nlohmann::json& node, const nlohmann::json::json_pointer& at) {
            if (node.is_object()) {
                if (seen.insert(placeOf(at.to_string()) + "/strayKey").second) {
                    nlohmann::json mutated = original;
                    mutated[at]["strayKey"] = 1;
                    compare(mutated, at.to_string() + "/strayKey");
                }
                for (auto member = node.begin(); member != node.end(); ++member) {
                    addStray(member.value(), at / member.key());
                }
            } else if (node.is_array()) {
                for (std::size_t i = 0; i < node.size(); ++i) {
                    addStray(node[i], at / i);
                }
            }
        };
    addStray(original, nlohmann::json::json_pointer());

    EXPECT_GT(mutations, 300);
    EXPECT_TRUE(disagreements.empty())
        << disagreements.size() << " of " << mutations << " mutations:" << joined(disagreements);
}

INSTANTIATE_TEST_SUITE_P(Cases, CaseSchemaMutation,
                         ::testing::Values("resources/cases/damBreak/damBreak.json",
                                           "tests/data/cases/allSections.json"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             return fs::path(info.param).stem().string();
                         });

}  // namespace
}  // namespace keelson
