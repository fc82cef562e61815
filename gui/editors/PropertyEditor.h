#pragma once
// The property editor: the part of the case under one JSON pointer as a tree of
// property / value / unit, generic and driven by the schema (SchemaProperty.h): every
// key the schema lists appears, absent optional ones with their default in grey; the
// tooltip of each row gives the description, unit, range and default. A value is edited
// in place (a list of words for enums and booleans, a line otherwise); the edit goes to
// the CaseDocument as one undoable command, and a refused edit shows its reason under
// the tree and in editRefused(). Array entries are added and removed from the context
// menu.

#include <map>
#include <string>

#include <QWidget>

class QLabel;
class QTreeWidget;
class QTreeWidgetItem;

namespace keelson::gui {

class CaseDocument;

class PropertyEditor : public QWidget {
    Q_OBJECT
public:
    explicit PropertyEditor(CaseDocument& document, QWidget* parent = nullptr);

    // Shows the part of the case at `pointer` ("" for the whole case) under `title`.
    void showPointer(const std::string& pointer, const QString& title);
    const std::string& pointer() const { return pointer_; }

    // Applies `text` typed for the value at `pointer` (what the in-place editor does).
    // Returns false, shows the reason and emits editRefused() when it is refused.
    bool commitText(const std::string& pointer, const QString& text);
    QString refusal() const;
    QTreeWidget* tree() const { return tree_; }
    // Whether optional keys the case leaves out, and that have no default, get a row (on by
    // default; the boundary-condition parameters show only what the chosen type uses).
    void setShowsUnsetKeys(bool show) { showsUnsetKeys_ = show; }

signals:
    void editRefused(const QString& reason);

private:
    void rebuild();
    void addObjectRows(QTreeWidgetItem* parent, const std::string& pointer, int depth);
    QTreeWidgetItem* addRow(QTreeWidgetItem* parent, const std::string& pointer,
                            const QString& name, int depth);
    void showContextMenu(const QPoint& position);
    void showOutcome(bool accepted, const QString& reason);
    void onDocumentChanged(const QString& pointer);

    CaseDocument& document_;
    std::string pointer_;
    QLabel* title_;
    QLabel* description_;
    QTreeWidget* tree_;
    QLabel* message_;
    std::map<std::string, bool> expanded_;
    bool showsUnsetKeys_ = true;  // rows the user opened or closed
};

}  // namespace keelson::gui
