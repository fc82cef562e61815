#pragma once
// The case tree on the left of the workbench: the sections a naval architect works
// through, each mapped to the part of the case document it edits:
//   Geometry              /geometry (one child per imported surface), Hydrostatics
//                         (/hydrostatics: the hull, its draft, the curves' range)
//   Domain & Mesh         /mesh (blocks, patches), Towing tank (/domain)
//   Fluids & Physics      /fluids, /turbulence, /initialConditions
//   Boundary Conditions   the patch x field table (one child per patch)
//   Motion                /motion
//   Propulsion            /propulsion
//   Solver                /solver, /output
//   Monitors              /monitors, /figures
//   Results               the results folder and its written times; /output
// Sections the case does not have yet (no motion) are shown, greyed, so they can be set.

#include <string>

#include <QTreeWidget>

namespace keelson::gui {

class CaseDocument;

enum class CaseSection { Properties, BoundaryConditions, Results };

struct CaseTreeSelection {
    CaseSection section = CaseSection::Properties;
    std::string pointer;  // the part of the case to edit
    std::string patch;    // Boundary Conditions: the patch, "" for the whole table
    QString title;
};

class CaseTree : public QTreeWidget {
    Q_OBJECT
public:
    explicit CaseTree(CaseDocument& document, QWidget* parent = nullptr);

    // Selects the tree item that edits `pointer` (or the patch's item); false when none does.
    bool selectPointer(const std::string& pointer);
    bool selectPatch(const std::string& patch);
    CaseTreeSelection selection() const;

    // Wide enough for every title without eliding (within 160-360 px), so the dock opens
    // showing "Boundary Conditions" and the patch names whole.
    QSize sizeHint() const override;

signals:
    void selected(const keelson::gui::CaseTreeSelection& selection);

private:
    void rebuild();
    QTreeWidgetItem* addItem(QTreeWidgetItem* parent, const QString& title, CaseSection section,
                             const std::string& pointer, const std::string& patch = {});

    CaseDocument& document_;
};

}  // namespace keelson::gui

Q_DECLARE_METATYPE(keelson::gui::CaseTreeSelection)
