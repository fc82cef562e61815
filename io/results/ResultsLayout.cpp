#include "io/results/ResultsLayout.h"

#include <cstdio>
#include <stdexcept>
#include <vector>

namespace keelson::results {

namespace {
constexpr const char* boundarySuffix = ".boundary";

std::string numbered(const std::string& stem, int writeIndex, const char* extension)
{
    if (writeIndex < 0) {
        throw std::invalid_argument("results: write number " + std::to_string(writeIndex) +
                                    " is negative");
    }
    char number[16];
    std::snprintf(number, sizeof number, "%06d", writeIndex);
    return stem + "_" + number + extension;
}
}  // namespace

std::filesystem::path fieldsDirectory(const std::filesystem::path& resultsDir)
{
    return resultsDir / "fields";
}

std::filesystem::path cellCollectionFile(const std::filesystem::path& resultsDir,
                                         const std::string& caseName)
{
    return fieldsDirectory(resultsDir) / (caseName + ".pvd");
}

std::filesystem::path boundaryCollectionFile(const std::filesystem::path& resultsDir,
                                             const std::string& caseName)
{
    return fieldsDirectory(resultsDir) / (caseName + boundarySuffix + ".pvd");
}

std::string cellFileName(const std::string& caseName, int writeIndex)
{
    return numbered(caseName, writeIndex, ".vtu");
}

std::string boundaryFileName(const std::string& caseName, int writeIndex)
{
    return numbered(caseName + boundarySuffix, writeIndex, ".vtp");
}

std::filesystem::path monitorsFile(const std::filesystem::path& resultsDir)
{
    return resultsDir / "monitors.csv";
}

std::filesystem::path figuresDirectory(const std::filesystem::path& resultsDir)
{
    return resultsDir / "figures";
}

std::string findCaseName(const std::filesystem::path& resultsDir)
{
    const std::filesystem::path fields = fieldsDirectory(resultsDir);
    if (!std::filesystem::is_directory(fields)) {
        throw std::runtime_error("results folder " + resultsDir.string() +
                                 " has no fields/ folder (is it a Keelson results folder?)");
    }
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(fields)) {
        if (entry.path().extension() != ".pvd") continue;
        const std::string stem = entry.path().stem().string();
        if (stem.ends_with(boundarySuffix)) continue;
        names.push_back(stem);
    }
    if (names.empty()) {
        throw std::runtime_error("results folder " + resultsDir.string() +
                                 ": fields/ holds no <case>.pvd collection");
    }
    if (names.size() > 1) {
        throw std::runtime_error("results folder " + resultsDir.string() +
                                 ": fields/ holds collections of several cases ('" + names[0] +
                                 "', '" + names[1] + "'); keep one case per results folder");
    }
    return names.front();
}

}  // namespace keelson::results
