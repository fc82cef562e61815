#pragma once
// The preview of the case's actuator disks (issue 7): the radial distributions of the
// Hough–Ordway body force, f_bx(r) and f_bθ(r) of reference eqs. (15)–(18), for each disk
// at its operating point (prescribed T and Q, or the open-water table at an advance ratio J
// the user picks, clamped to each table's range; at first the middle of the tables' common
// range), shown under the property editor while the Propulsion part of the case is open.

#include <filesystem>
#include <optional>

#include <QWidget>

#include <nlohmann/json.hpp>

class QCustomPlot;
class QDoubleSpinBox;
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

    // The advance ratio J [-] the open-water disks are drawn at (null: no open-water disk).
    std::optional<double> advanceRatio() const;
    // Picks J (as the spin box does); clamped to each disk's table when drawn.
    void setAdvanceRatio(double J);

private:
    void redraw();

    QCustomPlot* plot_ = nullptr;
    QLabel* note_ = nullptr;
    QDoubleSpinBox* advanceRatio_ = nullptr;
    QWidget* advanceRow_ = nullptr;
    bool userPickedJ_ = false;
    int diskCount_ = 0;
    nlohmann::json document_;
    std::filesystem::path caseFile_;
};

}  // namespace keelson::gui
