#pragma once
// A case file's figure entry (/figures/i) in the text form of render::FigureSpec
// (io/render/FigureSpec.h), which `keelson-batch run --figures` hands to keelson-figures.
// Every setting of the entry that a figure can show is carried over: the kind, field,
// camera and size, a slice's plane, the colour range, the free surface's iso value, a plot's
// series (as the monitors' column names), and for a comparison the monitors' time against
// its series with the reference data's file (relative to the case file), columns and label.
//
// Text form: comma-separated key=value pairs, a value with a comma in it (a file name, a
// label) in double quotes; a value with a double quote cannot be carried, and such an
// entry is refused with std::invalid_argument naming it.

#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace keelson::results {

// `time`: the written time a 3D view draws; `monitorsFile`: the run's monitors.csv, whose
// header names a series' column; `caseFile`: locates a comparison's reference file.
std::string caseFigureSpecText(const nlohmann::json& figure, double time,
                               const std::filesystem::path& monitorsFile,
                               const std::filesystem::path& caseFile);

// A comparison's reference file as the figure reads it: relative paths are taken from the
// case file's folder.
std::filesystem::path comparisonReferenceFile(const nlohmann::json& figure,
                                              const std::filesystem::path& caseFile);

// Whether the entry draws a 3D view of the fields (freeSurface, slice) rather than a plot.
bool isFieldView(const nlohmann::json& figure);

}  // namespace keelson::results
