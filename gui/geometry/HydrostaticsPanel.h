#pragma once
// The hydrostatics panel (issue 8, item 3), under the property editor while the Geometry,
// Hydrostatics or Towing tank part of the case is open: the hull's state (closed, open
// edges, mirrored half model), its principal dimensions (L_oa, B, depth from the bounding
// box; L_wl, B_wl, T at /hydrostatics/draft), the towing-tank domain (U, Fr, Re, the box)
// and the hydrostatic curves against draft with the columns and units of
// keelson-batch hydrostatics, exported as the same CSV.

#include <QWidget>

#include "gui/geometry/ShipPreview.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace keelson::gui {

class HydrostaticsPanel : public QWidget {
    Q_OBJECT
public:
    explicit HydrostaticsPanel(QWidget* parent = nullptr);

    void showResult(const ShipPreviewResultPtr& result);
    // While the first result is computed.
    void showBusy(const QString& what);

    // Writes the table shown (writeHydrostaticsCsv); throws std::runtime_error naming the
    // file when there is no table or it cannot be written.
    void exportCsv(const QString& file) const;

    QTableWidget* table() const { return table_; }
    QString stateText() const;
    QString dimensionsText() const;
    QString domainText() const;

signals:
    void message(const QString& text);  // for the log (export done, export failed)

private:
    void fillTable(const ShipPreviewResult& r);
    void askAndExport();

    QLabel* state_ = nullptr;
    QLabel* dimensions_ = nullptr;
    QLabel* domain_ = nullptr;
    QTableWidget* table_ = nullptr;
    QPushButton* export_ = nullptr;
    ShipPreviewResultPtr result_;
};

}  // namespace keelson::gui
