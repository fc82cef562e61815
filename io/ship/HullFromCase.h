#pragma once
// The case's ship surfaces (issue 8): the import options of a /geometry/surfaces entry,
// which surface is the hull, and the hull made ready for hydrostatics. keelson-batch
// (hydrostatics, domain) and the GUI (import, the hydrostatics panel, the domain box) use
// the same functions, so they read a case the same way.
//
// Which surface is the hull: /hydrostatics/hull when the case names one, else the surface
// named "hull", else the only surface.
//
// Errors are HullSetupError: the message names the case file, the JSON pointer and the
// reason; reason() tells the callers apart (keelson-batch maps it to its exit status).

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "io/geometry/GeometryImport.h"
#include "solver/geometry/HydrostaticHull.h"

namespace keelson {

class HullSetupError : public std::runtime_error {
public:
    enum class Reason {
        NoGeometry,    // the case has no /geometry/surfaces
        NoSuchSurface, // the hull named is not among the surfaces (or none can be chosen)
        MissingFile,   // the surface file does not exist
        ImportFailed,  // assimp or the checks refused the file
        NotClosed,     // the hull does not enclose a volume
    };
    HullSetupError(Reason reason, const std::string& message)
        : std::runtime_error(message), reason_(reason)
    {
    }
    Reason reason() const { return reason_; }

private:
    Reason reason_;
};

// The import options of one /geometry/surfaces entry (unit, axes, transform; schema
// defaults for absent keys).
GeometryImportOptions geometryImportOptionsFromCase(const nlohmann::json& surfaceEntry);

// The index in /geometry/surfaces of the hull; `wanted` overrides /hydrostatics/hull when
// not empty. `caseFile` names the case in messages.
std::size_t hullSurfaceIndex(const nlohmann::json& caseDocument, const std::string& wanted,
                             const std::filesystem::path& caseFile);

// Imports /geometry/surfaces/<index> (its file relative to the case file's folder).
ImportedSurface importCaseSurface(const nlohmann::json& caseDocument, std::size_t index,
                                  const std::filesystem::path& caseFile);

// The closed hull of an imported surface for hydrostatics, with the case's water density
// (/fluids/water/density, default 1025 kg/m^3). Throws HullSetupError (NotClosed) naming
// the surface's pointer and file.
HydrostaticHull hydrostaticHullFromCase(const nlohmann::json& caseDocument, std::size_t index,
                                        const ImportedSurface& surface,
                                        const std::filesystem::path& caseFile);

}  // namespace keelson
