// The text layer under case files: where strict parsing fails (line and column), duplicate
// keys, JSON pointers, the pretty printer's layout, and "did you mean" suggestions.
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include "io/case/JsonText.h"
#include "io/case/KeySuggestion.h"

namespace keelson {
namespace {

JsonParseFailure failureOf(std::string_view text)
{
    auto parsed = parseJsonText(text);
    EXPECT_TRUE(std::holds_alternative<JsonParseFailure>(parsed)) << text << " parsed";
    return std::holds_alternative<JsonParseFailure>(parsed) ? std::get<JsonParseFailure>(parsed)
                                                            : JsonParseFailure{};
}

TEST(CaseText, ParseFailuresNameLineAndColumnOfTheOffendingCharacter)
{
    const JsonParseFailure brace = failureOf("{\n  \"a\": 1,\n  }\n");
    EXPECT_EQ(brace.line, 3);
    EXPECT_EQ(brace.column, 3);
    EXPECT_EQ(brace.reason, "unexpected '}'; expected string literal");

    const JsonParseFailure missingComma = failureOf("{\"a\": 1\n \"b\": 2}");
    EXPECT_EQ(missingComma.line, 2);
    EXPECT_EQ(missingComma.column, 2);
    EXPECT_EQ(missingComma.reason, "unexpected string literal; expected '}'");

    const JsonParseFailure comment = failureOf("{\"a\": 1 // one\n}");
    EXPECT_EQ(comment.line, 1);
    EXPECT_EQ(comment.column, 9);

    const JsonParseFailure empty = failureOf("");
    EXPECT_EQ(empty.line, 1);
    EXPECT_EQ(empty.column, 1);
    EXPECT_EQ(empty.reason, "unexpected end of input; expected '[', '{', or a literal");
}

TEST(CaseText, DuplicateKeysAreFoundWithTheObjectHoldingThem)
{
    const JsonParseFailure nested = failureOf(R"({"a": [1, {"x": 1}, {"y": {"z": 1, "z": 2}}]})");
    EXPECT_EQ(nested.jsonPointer, "/a/2/y");
    EXPECT_EQ(nested.reason, "duplicate key 'z'");
    EXPECT_EQ(nested.line, 0);

    const JsonParseFailure top = failureOf(R"({"b": {}, "b": 2})");
    EXPECT_EQ(top.jsonPointer, "");

    // The same key in sibling objects is no duplicate.
    EXPECT_TRUE(std::holds_alternative<nlohmann::json>(
        parseJsonText(R"({"p": [{"name": 1}, {"name": 2}], "q": {"name": 3}})")));
}

TEST(CaseText, PointerTokensAreEscaped)
{
    EXPECT_EQ(jsonPointerChild("/boundaryConditions", "a/b~c"), "/boundaryConditions/a~1b~0c");
    EXPECT_EQ(jsonPointerChild("", std::size_t{3}), "/3");
}

// Nesting of at most two levels stays on one line: a block's counts and gradings do, a
// patch with its list of faces (three levels) does not.
TEST(CaseText, ShortShallowValuesStayOnOneLine)
{
    nlohmann::ordered_json value = nlohmann::ordered_json::parse(R"({
        "name": "x",
        "vector": [1, 2.5, -3e-07],
        "blocks": [{"cells": [20, 20, 1], "grading": [1, 1, 1]}],
        "patches": [{"name": "w", "faces": [[0, 1, 2, 3]]}],
        "empty": {},
        "list": []
    })");
    EXPECT_EQ(formatJson(value),
              "{\n"
              "  \"name\": \"x\",\n"
              "  \"vector\": [1, 2.5, -3e-07],\n"
              "  \"blocks\": [\n"
              "    {\"cells\": [20, 20, 1], \"grading\": [1, 1, 1]}\n"
              "  ],\n"
              "  \"patches\": [\n"
              "    {\n"
              "      \"name\": \"w\",\n"
              "      \"faces\": [[0, 1, 2, 3]]\n"
              "    }\n"
              "  ],\n"
              "  \"empty\": {},\n"
              "  \"list\": []\n"
              "}\n");

    // The same array, too wide for the given width, opens one line per item.
    EXPECT_EQ(formatJson(nlohmann::ordered_json{{"v", {1, 2, 3}}}, 12),
              "{\n  \"v\": [\n    1,\n    2,\n    3\n  ]\n}\n");
}

TEST(CaseText, ConversionsBetweenOrderedAndSortedAreExact)
{
    const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(
        R"({"z": 1, "a": [0.1, 18446744073709551615, -9223372036854775808, true, null, "s"]})");
    const nlohmann::json sorted = toSortedJson(ordered);
    EXPECT_EQ(sorted.dump(),
              R"({"a":[0.1,18446744073709551615,-9223372036854775808,true,null,"s"],"z":1})");
    EXPECT_EQ(toOrderedJson(sorted).dump(), sorted.dump());
}

TEST(CaseText, EditDistanceCountsSwapsAsOneAndIgnoresCase)
{
    EXPECT_EQ(editDistance("type", "tpye"), 1u);
    EXPECT_EQ(editDistance("maxCo", "MAXCO"), 0u);
    EXPECT_EQ(editDistance("maxCourant", "maxCo"), 5u);
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(CaseText, SuggestionsAreNearMisspellingsOnly)
{
    const std::vector<std::string> solverKeys{"startTime", "endTime",    "deltaT",
                                              "maxCo",     "maxAlphaCo", "maxDeltaT"};
    EXPECT_EQ(closestMatch("maxCourant", solverKeys), "maxCo");
    EXPECT_EQ(closestMatch("endtime", solverKeys), "endTime");
    EXPECT_EQ(closestMatch("deltat", solverKeys), "deltaT");
    EXPECT_EQ(closestMatch("writeFormat", solverKeys), std::nullopt);
    EXPECT_EQ(closestMatch("maxCo", solverKeys), "maxAlphaCo");  // never itself
    EXPECT_EQ(didYouMean("maxAlphaCO", solverKeys), "; did you mean 'maxAlphaCo'?");
    EXPECT_EQ(didYouMean("pressure", solverKeys), "");
}

}  // namespace
}  // namespace keelson
