#pragma once
// File -> Import geometry (issue 8, item 5): after the file has been read, the user names
// the surface and says its length unit and which of its axes are up and forward; the
// file's bounding box is shown in metres and Keelson's axes as the choices convert it, so
// a hull of 5,720 "metres" shows at once that the file was in millimetres.

#include <QDialog>

#include <nlohmann/json.hpp>

#include "gui/geometry/SurfaceEntry.h"
#include "solver/geometry/TriSurface.h"

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace keelson::gui {

// The bounding box of `box` (file coordinates) after the unit and axis conversion of
// GeometryImportOptions (steps 1 and 2). Throws std::invalid_argument for parallel axes.
BoundingBox convertedBoundingBox(const BoundingBox& box, LengthUnit unit, Axis forward, Axis up);

class GeometryImportDialog : public QDialog {
    Q_OBJECT
public:
    // `fileBox`: the surface's bounding box in the file's coordinates; `triangles` its size.
    GeometryImportDialog(const QString& file, const BoundingBox& fileBox, int triangles,
                         const nlohmann::json& caseDocument, QWidget* parent = nullptr);

    SurfaceImportChoice choice() const;
    // What the box label says (the converted bounding box), and why OK is off ("" when on).
    QString boxText() const;
    QString problem() const;

    // For tests and scripted use.
    void setName(const QString& name);
    void setUnit(LengthUnit unit);
    void setAxes(Axis forward, Axis up);

private:
    void update();

    QString file_;
    BoundingBox fileBox_;
    nlohmann::json caseDocument_;
    QLineEdit* name_ = nullptr;
    QComboBox* unit_ = nullptr;
    QComboBox* up_ = nullptr;
    QComboBox* forward_ = nullptr;
    QLabel* box_ = nullptr;
    QLabel* problem_ = nullptr;
    QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace keelson::gui
