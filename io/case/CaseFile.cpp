#include "io/case/CaseFile.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>
#include <variant>

#include <fcntl.h>
#include <unistd.h>

#include "io/case/CaseConsistency.h"
#include "io/case/CaseSchema.h"
#include "io/case/JsonText.h"
#include "io/case/SchemaDefaults.h"

namespace keelson {

namespace {

CaseProblem fileProblem(const std::string& fileName, std::string reason, CaseErrorKind kind)
{
    CaseProblem problem;
    problem.file = fileName;
    problem.reason = std::move(reason);
    problem.kind = kind;
    return problem;
}

// Reads the whole file, or explains why not.
std::variant<std::string, CaseProblem> readFile(const std::filesystem::path& file)
{
    std::error_code error;
    if (std::filesystem::is_directory(file, error)) {
        return fileProblem(file.string(), "cannot read: it is a folder, not a case file",
                           CaseErrorKind::FileAccess);
    }
    std::ifstream stream(file, std::ios::binary);
    if (!stream) {
        return fileProblem(file.string(), std::string("cannot read: ") + std::strerror(errno),
                           CaseErrorKind::FileAccess);
    }
    std::ostringstream text;
    text << stream.rdbuf();
    if (stream.bad()) {
        return fileProblem(file.string(), "cannot read: input/output error",
                           CaseErrorKind::FileAccess);
    }
    return text.str();
}

std::variant<nlohmann::json, CaseProblem> parseCase(std::string_view text,
                                                    const std::string& fileName)
{
    auto parsed = parseJsonText(text);
    if (auto* failure = std::get_if<JsonParseFailure>(&parsed)) {
        CaseProblem problem =
            fileProblem(fileName, "malformed JSON: " + failure->reason, CaseErrorKind::Malformed);
        problem.jsonPointer = failure->jsonPointer;
        problem.line = failure->line;
        problem.column = failure->column;
        return problem;
    }
    return std::get<nlohmann::json>(std::move(parsed));
}

std::vector<CaseProblem> versionProblems(const nlohmann::json& document)
{
    if (!document.is_object() || !document.contains("keelson")) {
        return {};
    }
    const nlohmann::json& version = document["keelson"];
    if (version.is_number() && version.get<double>() > kCaseFormatVersion) {
        CaseProblem problem;
        problem.jsonPointer = "/keelson";
        problem.reason = "the case is in format version " + version.dump() +
                         ", newer than this Keelson reads (" + std::to_string(kCaseFormatVersion) +
                         "); open it with a newer Keelson";
        problem.kind = CaseErrorKind::UnsupportedVersion;
        return {problem};
    }
    return {};
}

nlohmann::json loadValidated(std::variant<nlohmann::json, CaseProblem> parsed,
                             const std::string& fileName)
{
    if (auto* problem = std::get_if<CaseProblem>(&parsed)) {
        throw CaseError(*problem);
    }
    nlohmann::json document = std::get<nlohmann::json>(std::move(parsed));
    const std::vector<CaseProblem> problems = validateCase(document, fileName);
    if (!problems.empty()) {
        throw CaseError(problems.front());
    }
    fillCaseDefaults(document);
    return document;
}

// fsync so that the rename cannot reach the disk before the data does.
void writeDurably(const std::filesystem::path& file, const std::string& text)
{
    const int descriptor = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (descriptor < 0) {
        throw std::system_error(errno, std::generic_category());
    }
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(descriptor, text.data() + written, text.size() - written);
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n < 0) {
            const int error = errno;
            ::close(descriptor);
            throw std::system_error(error, std::generic_category());
        }
        written += static_cast<std::size_t>(n);
    }
    if (::fsync(descriptor) != 0) {
        const int error = errno;
        ::close(descriptor);
        throw std::system_error(error, std::generic_category());
    }
    if (::close(descriptor) != 0) {
        throw std::system_error(errno, std::generic_category());
    }
}

}  // namespace

std::vector<CaseProblem> validateCase(const nlohmann::json& document, const std::string& fileName)
{
    std::vector<CaseProblem> problems = versionProblems(document);
    if (problems.empty()) {
        // valijson decides; the walker's words are preferred whenever it has found the fault.
        problems = caseSchemaChecker().check(document);
        if (problems.empty()) {
            problems = validateWithValijson(document);
        }
        if (problems.empty()) {
            nlohmann::json filled = document;
            fillCaseDefaults(filled);
            problems = findInconsistencies(filled);
        }
    }
    for (CaseProblem& problem : problems) {
        problem.file = fileName;
    }
    return problems;
}

nlohmann::json loadCase(const std::filesystem::path& file)
{
    auto text = readFile(file);
    if (auto* problem = std::get_if<CaseProblem>(&text)) {
        throw CaseError(*problem);
    }
    return loadValidated(parseCase(std::get<std::string>(text), file.string()), file.string());
}

nlohmann::json readCase(const std::filesystem::path& file)
{
    auto text = readFile(file);
    if (auto* problem = std::get_if<CaseProblem>(&text)) {
        throw CaseError(*problem);
    }
    auto parsed = parseCase(std::get<std::string>(text), file.string());
    if (auto* problem = std::get_if<CaseProblem>(&parsed)) {
        throw CaseError(*problem);
    }
    return std::get<nlohmann::json>(std::move(parsed));
}

nlohmann::json loadCaseFromText(std::string_view text, const std::string& fileName)
{
    return loadValidated(parseCase(text, fileName), fileName);
}

std::vector<CaseProblem> findCaseProblems(const std::filesystem::path& file)
{
    auto text = readFile(file);
    if (auto* problem = std::get_if<CaseProblem>(&text)) {
        return {*problem};
    }
    auto parsed = parseCase(std::get<std::string>(text), file.string());
    if (auto* problem = std::get_if<CaseProblem>(&parsed)) {
        return {*problem};
    }
    return validateCase(std::get<nlohmann::json>(parsed), file.string());
}

void fillCaseDefaults(nlohmann::json& document)
{
    fillDefaults(document, caseSchema(), caseSchemaChecker());
}

std::string formatCase(const nlohmann::json& document)
{
    return formatJson(orderLikeSchema(document, caseSchema(), caseSchemaChecker()));
}

void saveCase(const nlohmann::json& document, const std::filesystem::path& file)
{
    const std::string text = formatCase(document);
    // Unique within the process (counter) and among processes (pid).
    static std::atomic<unsigned> counter{0};
    std::filesystem::path temporary = file;
    temporary += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    try {
        writeDurably(temporary, text);
        std::filesystem::rename(temporary, file);
    } catch (const std::system_error& error) {
        std::error_code ignored;
        std::filesystem::remove(temporary, ignored);
        throw CaseError(fileProblem(file.string(), "cannot write: " + error.code().message(),
                                    CaseErrorKind::FileAccess));
    }
}

std::filesystem::path resolveCasePath(const std::filesystem::path& caseFile,
                                      const std::filesystem::path& path)
{
    return path.is_absolute() ? path : caseFile.parent_path() / path;
}

}  // namespace keelson
