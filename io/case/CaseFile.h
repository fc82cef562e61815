#pragma once
// Keelson case files: JSON documents, versioned by the top-level key "keelson", validated
// against the one schema resources/schema/keelson-case.schema.json (JSON Schema
// draft-07, which documents every key, its SI unit, its limits and its default).
//
//   {"keelson": 1, "name": "damBreak", "mesh": {...}, "fluids": {...}, ...}
//
// An example is resources/cases/damBreak/damBreak.json (OpenFOAM's damBreak tutorial).
//
// Validation runs in three stages and reports, in document order within each stage:
//   1. the format version: a newer one than kCaseFormatVersion is reported alone, since
//      its keys may mean things this build does not know;
//   2. the schema: unknown keys with the nearest valid one, missing keys, wrong types,
//      out-of-range numbers, words not in their list (valijson decides validity; the
//      messages are Keelson's own);
//   3. consistency between parts (CaseConsistency.h), on a copy with defaults filled.
// Problems are CaseProblem values (CaseProblem.h); loading throws the first as CaseError.
//
// Relative paths inside a case (mesh.path, output.directory, geometry files) are relative
// to the folder of the case file: resolveCasePath().

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/case/CaseProblem.h"

namespace keelson {

// The case-file format this build reads and writes.
inline constexpr int kCaseFormatVersion = 1;

// Reads, parses and validates `file`, then fills in the schema's defaults for absent
// optional keys (solver.maxCo, solver.pressure.tolerance, ...), so that code reading the
// case can rely on them. Throws CaseError with the first problem.
nlohmann::json loadCase(const std::filesystem::path& file);

// Reads and parses `file` without validating it or filling defaults, for an editor that
// opens a case in order to fix it. Throws CaseError (FileAccess or Malformed).
nlohmann::json readCase(const std::filesystem::path& file);

// As loadCase, from text already in memory; `fileName` names it in messages.
nlohmann::json loadCaseFromText(std::string_view text, const std::string& fileName);

// Every problem of a case file, for a list in the GUI; empty when it loads. A file that
// cannot be read or parsed has exactly one problem.
std::vector<CaseProblem> findCaseProblems(const std::filesystem::path& file);

// Every problem of an in-memory document (one the GUI edits); empty when it is valid.
std::vector<CaseProblem> validateCase(const nlohmann::json& document, const std::string& fileName);

// Adds the schema's defaults for absent optional keys (what loadCase does after
// validation). For a valid document the result is valid too.
void fillCaseDefaults(nlohmann::json& document);

// The text saveCase writes: keys in the schema's order (patch names alphabetically), two
// spaces of indentation, short arrays on one line, numbers that read back exactly.
std::string formatCase(const nlohmann::json& document);

// Writes formatCase(document) to `file` atomically: to a temporary file in the same
// folder, flushed to disk, then renamed over `file`, so a reader sees the old case or the
// new one, never a part. Does not validate (the GUI may save work in progress). Throws
// CaseError (FileAccess) when the file cannot be written; `file` is then left untouched.
void saveCase(const nlohmann::json& document, const std::filesystem::path& file);

// `path` as given when absolute, else relative to the folder of `caseFile`.
std::filesystem::path resolveCasePath(const std::filesystem::path& caseFile,
                                      const std::filesystem::path& path);

}  // namespace keelson
