// g++ 12 at -O3 warns falsely (-Wrestrict, GCC bug 105329) inside std::string::replace
// as valijson's json_pointer inlines it; the pragma must precede every include to cover
// the inlined library code.
#pragma GCC diagnostic ignored "-Wrestrict"

#include "io/case/CaseSchema.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

// valijson reports a schema it cannot compile by exception rather than by abort().
#define VALIJSON_USE_EXCEPTIONS 1
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "io/case/JsonText.h"

namespace keelson {

namespace {

struct LoadedSchema {
    explicit LoadedSchema(const std::filesystem::path& path) : checker(ordered)
    {
        std::ifstream stream(path, std::ios::binary);
        if (!stream) {
            throw std::runtime_error("cannot read the case schema " + path.string() +
                                     "; set KEELSON_RESOURCE_DIR to the folder that holds "
                                     "schema/keelson-case.schema.json");
        }
        std::ostringstream text;
        text << stream.rdbuf();
        try {
            ordered = nlohmann::ordered_json::parse(text.str());
            sorted = toSortedJson(ordered);
            valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
            valijson::adapters::NlohmannJsonAdapter adapter(sorted);
            parser.populateSchema(adapter, compiled);
        } catch (const std::exception& error) {
            throw std::runtime_error("the case schema " + path.string() +
                                     " is broken: " + error.what());
        }
    }

    nlohmann::ordered_json ordered;
    nlohmann::json sorted;
    valijson::Schema compiled;
    SchemaChecker checker;
};

const LoadedSchema& loadedSchema()
{
    static const LoadedSchema schema(caseSchemaPath());
    return schema;
}

// valijson names a place as {"<root>", "[solver]", "[maxCo]"}; array indices look alike.
std::string pointerOf(const std::vector<std::string>& context)
{
    std::string pointer;
    for (const std::string& element : context) {
        if (element.size() >= 2 && element.front() == '[' && element.back() == ']') {
            pointer = jsonPointerChild(pointer, element.substr(1, element.size() - 2));
        }
    }
    return pointer;
}

}  // namespace

std::filesystem::path caseSchemaPath()
{
    const char* overridden = std::getenv("KEELSON_RESOURCE_DIR");
    const std::filesystem::path resources =
        overridden != nullptr && *overridden != '\0' ? overridden : KEELSON_RESOURCE_DIR;
    return resources / "schema" / "keelson-case.schema.json";
}

const nlohmann::ordered_json& caseSchema()
{
    return loadedSchema().ordered;
}

const SchemaChecker& caseSchemaChecker()
{
    return loadedSchema().checker;
}

std::vector<CaseProblem> validateWithValijson(const nlohmann::json& document)
{
    const LoadedSchema& schema = loadedSchema();
    valijson::Validator validator;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter adapter(document);
    if (validator.validate(schema.compiled, adapter, &results)) {
        return {};
    }
    valijson::ValidationResults::Error error;
    valijson::ValidationResults::Error deepest;
    while (results.popError(error)) {
        if (error.context.size() > deepest.context.size()) {
            deepest = error;
        }
    }
    CaseProblem problem;
    problem.jsonPointer = pointerOf(deepest.context);
    problem.reason = "does not satisfy the case schema: " + deepest.description;
    problem.kind = CaseErrorKind::Other;
    return {problem};
}

}  // namespace keelson
