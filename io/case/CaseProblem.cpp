#include "io/case/CaseProblem.h"

namespace keelson {

const char* toString(CaseErrorKind kind)
{
    switch (kind) {
        case CaseErrorKind::FileAccess:
            return "FileAccess";
        case CaseErrorKind::Malformed:
            return "Malformed";
        case CaseErrorKind::UnsupportedVersion:
            return "UnsupportedVersion";
        case CaseErrorKind::MissingKey:
            return "MissingKey";
        case CaseErrorKind::UnknownKey:
            return "UnknownKey";
        case CaseErrorKind::WrongType:
            return "WrongType";
        case CaseErrorKind::OutOfRange:
            return "OutOfRange";
        case CaseErrorKind::InvalidValue:
            return "InvalidValue";
        case CaseErrorKind::Inconsistent:
            return "Inconsistent";
        case CaseErrorKind::Other:
            return "Other";
    }
    return "Other";
}

std::string CaseProblem::message() const
{
    // Appended piece by piece: g++ 12 at -O3 warns falsely (-Wrestrict) about
    // "literal" + std::to_string(...).
    std::string text = file;
    if (line > 0) {
        text.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
    }
    if (!jsonPointer.empty()) {
        text.append(": ").append(jsonPointer);
    }
    return text.append(": ").append(reason);
}

CaseError::CaseError(const CaseProblem& problem)
    : std::runtime_error(problem.message()),
      file(problem.file),
      jsonPointer(problem.jsonPointer),
      reason(problem.reason),
      kind(problem.kind),
      line(problem.line),
      column(problem.column)
{
}

}  // namespace keelson
