#pragma once
// What can be wrong with a case file, in words a user can act on.
//
// Every problem names the file, the place in the document as an RFC 6901 JSON pointer
// ("/solver/maxCo"; "" is the whole document) and the reason. Parse errors name a line
// and a column instead of a pointer. message() joins them the way compilers do:
//   damBreak.json: /solver/maxCo: -1 must be greater than 0
//   damBreak.json:12:5: malformed JSON: unexpected '}'; expected string literal
//
// Each kind has a distinct number, which keelson-batch uses as its exit status
// (0 = success and 1 = any other failure are left to the program):
//   2  FileAccess          the file cannot be read or written
//   3  Malformed           not JSON: a syntax error or a key given twice in one object
//   4  UnsupportedVersion  the "keelson" format version is newer than this build reads
//   5  MissingKey          a required key is absent
//   6  UnknownKey          a key the schema does not know (a typo, usually)
//   7  WrongType           a value of the wrong JSON type or of the wrong length
//   8  OutOfRange          a number outside its limits, or too few or too many items
//   9  InvalidValue        a word that is not one of the allowed ones, a name that does
//                          not match its pattern, an item given twice
//   10 Inconsistent        each part is valid, but two parts contradict each other
//                          (a condition for a patch the mesh lacks, endTime <= startTime)
//   11 Other               a schema rule without a more specific kind

#include <stdexcept>
#include <string>

namespace keelson {

enum class CaseErrorKind : int {
    FileAccess = 2,
    Malformed = 3,
    UnsupportedVersion = 4,
    MissingKey = 5,
    UnknownKey = 6,
    WrongType = 7,
    OutOfRange = 8,
    InvalidValue = 9,
    Inconsistent = 10,
    Other = 11,
};

// "MissingKey" etc., for logs and the GUI's problem list.
const char* toString(CaseErrorKind kind);

struct CaseProblem {
    std::string file;         // as the caller named it
    std::string jsonPointer;  // RFC 6901; "" for the whole document or a parse error
    std::string reason;       // one sentence, no trailing period
    CaseErrorKind kind = CaseErrorKind::Other;
    int line = 0;    // 1-based, parse errors only (0 otherwise)
    int column = 0;  // 1-based, parse errors only

    std::string message() const;
};

class CaseError : public std::runtime_error {
public:
    explicit CaseError(const CaseProblem& problem);

    std::string file;
    std::string jsonPointer;
    std::string reason;
    CaseErrorKind kind;
    int line;
    int column;

    // The process exit status keelson-batch reports for this error.
    int exitCode() const { return static_cast<int>(kind); }
    CaseProblem problem() const { return {file, jsonPointer, reason, kind, line, column}; }
};

}  // namespace keelson
