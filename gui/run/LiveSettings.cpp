#include "gui/run/LiveSettings.h"

#include <functional>
#include <map>
#include <stdexcept>

#include "solver/algorithms/TwoPhasePimple.h"

namespace keelson::gui {

namespace {

using Setter = std::function<void(PimpleSettings&, const nlohmann::json&)>;

const std::map<std::string, Setter>& setters()
{
    static const std::map<std::string, Setter> table = {
        {"/solver/nOuterCorrectors", [](PimpleSettings& s, const nlohmann::json& v) { s.nOuterCorrectors = v.get<int>(); }},
        {"/solver/nCorrectors", [](PimpleSettings& s, const nlohmann::json& v) { s.nCorrectors = v.get<int>(); }},
        {"/solver/nNonOrthogonalCorrectors", [](PimpleSettings& s, const nlohmann::json& v) { s.nNonOrthogonalCorrectors = v.get<int>(); }},
        {"/solver/pressure/tolerance", [](PimpleSettings& s, const nlohmann::json& v) { s.pressure.tolerance = v.get<double>(); }},
        {"/solver/pressure/relTol", [](PimpleSettings& s, const nlohmann::json& v) { s.pressure.relTol = v.get<double>(); }},
        {"/solver/pressure/finalTolerance", [](PimpleSettings& s, const nlohmann::json& v) { s.pressureFinal.tolerance = v.get<double>(); }},
        {"/solver/pressure/finalRelTol", [](PimpleSettings& s, const nlohmann::json& v) { s.pressureFinal.relTol = v.get<double>(); }},
        {"/solver/pressure/maxIterations", [](PimpleSettings& s, const nlohmann::json& v) {
             s.pressure.maxIterations = v.get<int>();
             s.pressureFinal.maxIterations = v.get<int>();
         }},
        {"/solver/velocity/tolerance", [](PimpleSettings& s, const nlohmann::json& v) { s.velocity.tolerance = v.get<double>(); }},
        {"/solver/velocity/relTol", [](PimpleSettings& s, const nlohmann::json& v) { s.velocity.relTol = v.get<double>(); }},
        {"/solver/alpha/nAlphaCorr", [](PimpleSettings& s, const nlohmann::json& v) { s.alpha.nAlphaCorr = v.get<int>(); }},
        {"/solver/alpha/nAlphaSubCycles", [](PimpleSettings& s, const nlohmann::json& v) { s.alpha.nAlphaSubCycles = v.get<int>(); }},
        {"/solver/alpha/cAlpha", [](PimpleSettings& s, const nlohmann::json& v) { s.alpha.cAlpha = v.get<double>(); }},
        {"/solver/alpha/nLimiterIter", [](PimpleSettings& s, const nlohmann::json& v) { s.alpha.nLimiterIter = v.get<int>(); }},
    };
    return table;
}

}  // namespace

LiveEdit classifyLiveEdit(const std::string& pointer)
{
    if (pointer == "/description") return LiveEdit::NotForSolver;
    if (setters().count(pointer) != 0) return LiveEdit::NextStep;
    return LiveEdit::Refused;
}

std::vector<std::string> liveSettingsUnder(const std::string& pointer)
{
    std::vector<std::string> under;
    for (const auto& [key, unused] : setters()) {
        if (key == pointer || key.rfind(pointer + "/", 0) == 0) under.push_back(key);
    }
    return under;
}

std::string liveEditRefusal(const std::string& pointer)
{
    if (classifyLiveEdit(pointer) != LiveEdit::Refused) return {};
    return "the case is running and was built from this setting; stop the run to change it "
           "(PIMPLE correctors and solver tolerances can change during a run)";
}

void applyLiveSetting(PimpleSettings& settings, const std::string& pointer,
                      const nlohmann::json& value)
{
    const auto it = setters().find(pointer);
    if (it == setters().end()) {
        throw std::invalid_argument("'" + pointer + "' cannot change during a run");
    }
    try {
        it->second(settings, value);
    } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument("'" + pointer + "': " + e.what());
    }
}

}  // namespace keelson::gui
