#pragma once
// The boundary-condition editor: a table of patch x field (BoundaryConditionTypes.h),
// each cell a choice among the types that make sense for that field on that patch, and
// under it the parameters of the selected cell's condition in a property editor. Choosing
// a type replaces the condition in one undoable command (parameters the new type needs
// are kept or added); a refused choice shows its reason and the cell returns to the
// document's type.

#include <string>
#include <vector>

#include <QStringList>
#include <QWidget>

#include "gui/editors/BoundaryConditionTypes.h"

class QLabel;
class QTableWidget;

namespace keelson::gui {

class CaseDocument;
class PropertyEditor;

class BoundaryConditionEditor : public QWidget {
    Q_OBJECT
public:
    explicit BoundaryConditionEditor(CaseDocument& document, QWidget* parent = nullptr);

    // Patch types of a mesh built from the case (an OpenFOAM mesh types its patches itself).
    void setMeshPatches(std::vector<Patch> patches);

    // What the cell's list does when a type is chosen.
    bool chooseType(const std::string& patch, const std::string& field, const std::string& type);
    // The types the cell offers (for tests and tooltips).
    QStringList offeredTypes(const std::string& patch, const std::string& field) const;
    // Shows the parameters of one condition below the table.
    void selectCondition(const std::string& patch, const std::string& field);

    QTableWidget* table() const { return table_; }
    PropertyEditor* parameters() const { return parameters_; }

signals:
    void editRefused(const QString& reason);

private:
    void rebuild();
    void showRefusal(const QString& reason);

    CaseDocument& document_;
    std::vector<Patch> meshPatches_;
    std::vector<CasePatch> patches_;
    std::vector<std::string> fields_;
    QTableWidget* table_;
    QLabel* message_;
    PropertyEditor* parameters_;
    bool rebuilding_ = false;
};

}  // namespace keelson::gui
