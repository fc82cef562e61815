#pragma once
// The preview of the case's actuator disks (issue 7): the radial distributions of the
// Hough–Ordway body force, f_bx(r) and f_bθ(r) of reference eqs. (15)–(18), for each disk
// at its operating point (prescribed T and Q, or the open-water table at the middle of its
// J range), shown under the property editor while the Propulsion part of the case is open.

#include <filesystem>

#include <QWidget>

#include <nlohmann/json_fwd.hpp>

class QCustomPlot;
class QLabel;

namespace keelson::gui {

class DiskPreview : public QWidget {
    Q_OBJECT
public:
    explicit DiskPreview(QWidget* parent = nullptr);

    // Redraws from the case, read as the run reads it (io/setup/PropulsionFromCase.h); when
    // that refuses the disks the note gives the reason (naming `caseFile`).
    void showCase(const nlohmann::json& caseDocument,
                  const std::filesystem::path& caseFile = "case.json");
    // Number of disks drawn by the last showCase.
    int diskCount() const { return diskCount_; }
    QCustomPlot* plot() const { return plot_; }
    QString note() const;

private:
    QCustomPlot* plot_ = nullptr;
    QLabel* note_ = nullptr;
    int diskCount_ = 0;
};

}  // namespace keelson::gui
