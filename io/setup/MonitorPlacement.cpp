#include "io/setup/MonitorPlacement.h"

#include <algorithm>
#include <sstream>
#include <string>

#include "io/setup/CaseRun.h"

namespace keelson {

using nlohmann::json;

namespace {

std::string formatPoint(const Vec3& p)
{
    std::ostringstream out;
    out << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
    return out.str();
}

}  // namespace

void checkMonitorsInsideMesh(const json& monitors, const PolyMesh& mesh,
                             const std::filesystem::path& caseFile)
{
    if (!monitors.is_object() || mesh.nPoints() == 0) return;
    Vec3 low = mesh.points().front(), high = low;
    for (const Vec3& p : mesh.points()) {
        low = low.cwiseMin(p);
        high = high.cwiseMax(p);
    }
    const Scalar tolerance = 1e-6 * (high - low).maxCoeff();
    const Vec3& solved = mesh.solutionDirections();
    static const char* axes = "xyz";

    const auto check = [&](const json& point, const std::string& pointer) {
        if (!point.is_array() || point.size() != 3) return;  // the schema names that
        const Vec3 p(point[0].get<double>(), point[1].get<double>(), point[2].get<double>());
        for (int k = 0; k < 3; ++k) {
            if (solved[k] == 0) continue;
            if (p[k] >= low[k] - tolerance && p[k] <= high[k] + tolerance) continue;
            std::ostringstream reason;
            reason << formatPoint(p) << " lies outside the mesh (its " << axes[k] << " is " << p[k]
                   << " m; the mesh spans " << axes[k] << " = " << low[k] << " to " << high[k]
                   << " m), where the monitor would report the nearest cell's "
                   << "value as if measured there";
            throwCaseSetupError(caseFile, pointer, reason.str());
        }
    };
    const json probes = monitors.value("probes", json::array());
    for (std::size_t i = 0; i < probes.size(); ++i) {
        check(probes[i].value("location", json()),
              "/monitors/probes/" + std::to_string(i) + "/location");
    }
    for (const char* kind : {"gauges", "fronts"}) {
        const json lines = monitors.value(kind, json::array());
        for (std::size_t i = 0; i < lines.size(); ++i) {
            for (const char* end : {"start", "end"}) {
                check(lines[i].value(end, json()),
                      "/monitors/" + std::string(kind) + "/" + std::to_string(i) + "/" + end);
            }
        }
    }
}

}  // namespace keelson
