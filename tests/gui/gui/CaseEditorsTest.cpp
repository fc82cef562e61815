// The editors of the case, driven as a person drives them (offscreen): the property
// editor shows units and tooltips from the schema and refuses invalid text with the
// reason; the boundary-condition table offers only the types Table 2 of the reference
// study makes sensible per patch and field, and a choice is one undoable command.
#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QTableWidget>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>

#include "GuiTestSupport.h"
#include "gui/editors/BoundaryConditionEditor.h"
#include "gui/editors/PropertyEditor.h"
#include "gui/window/CaseTree.h"

namespace keelson::gui {
namespace {

using nlohmann::json;

QTreeWidgetItem* findRow(QTreeWidget* tree, const QString& name)
{
    for (QTreeWidgetItemIterator it(tree); *it != nullptr; ++it) {
        if ((*it)->text(0) == name) return *it;
    }
    return nullptr;
}

class CaseEditorsTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::application();
        document.reset(test::exampleCase(), "/tmp/damBreak.json");
        original = document.caseJson();
    }
    CaseDocument document;
    json original;
};

TEST_F(CaseEditorsTest, PropertyRowsCarryUnitsTooltipsAndDefaults)
{
    PropertyEditor editor(document);
    editor.showPointer("/solver", "Solver");
    QTreeWidgetItem* deltaT = findRow(editor.tree(), "deltaT");
    ASSERT_NE(deltaT, nullptr);
    EXPECT_EQ(deltaT->text(1), "0.001");
    EXPECT_EQ(deltaT->text(2), "s");
    EXPECT_TRUE(deltaT->toolTip(1).contains("Range: > 0")) << deltaT->toolTip(1).toStdString();
    // An optional key the file leaves out shows the schema's default.
    QTreeWidgetItem* maxCourant = findRow(editor.tree(), "maxCourant");
    ASSERT_NE(maxCourant, nullptr);
    EXPECT_EQ(maxCourant->text(1), "10");
    EXPECT_TRUE(maxCourant->toolTip(1).contains("not in the file"));
    // Every row the schema knows has a tooltip (its description at least).
    for (QTreeWidgetItemIterator it(editor.tree()); *it != nullptr; ++it) {
        EXPECT_FALSE((*it)->toolTip(0).isEmpty()) << (*it)->text(0).toStdString();
    }
}

TEST_F(CaseEditorsTest, InvalidTextIsRefusedWithTheReasonAndValidTextIsOneCommand)
{
    PropertyEditor editor(document);
    editor.showPointer("/solver", "Solver");
    QStringList refusals;
    QObject::connect(&editor, &PropertyEditor::editRefused, [&](const QString& r) { refusals << r; });

    EXPECT_FALSE(editor.commitText("/solver/maxCo", "-1"));
    EXPECT_FALSE(editor.commitText("/solver/maxCo", "fast"));
    ASSERT_EQ(refusals.size(), 2);
    EXPECT_TRUE(refusals[0].contains("solver.maxCo")) << refusals[0].toStdString();
    EXPECT_TRUE(refusals[1].contains("'fast' is not a number")) << refusals[1].toStdString();
    EXPECT_TRUE(editor.refusal().contains("Not changed")) << editor.refusal().toStdString();
    EXPECT_EQ(document.caseJson(), original);

    EXPECT_TRUE(editor.commitText("/solver/maxCo", "0.5"));
    EXPECT_TRUE(editor.refusal().isEmpty());
    EXPECT_EQ(document.caseJson()["solver"]["maxCo"], 0.5);
    // The tree shows the new value once the event loop has run.
    QCoreApplication::processEvents();
    EXPECT_EQ(findRow(editor.tree(), "maxCo")->text(1), "0.5");
    document.undoStack()->undo();
    EXPECT_EQ(document.caseJson(), original);
}

TEST_F(CaseEditorsTest, BoundaryConditionTypesFollowThePatchType)
{
    BoundaryConditionEditor editor(document);
    ASSERT_EQ(editor.table()->rowCount(), 5);
    ASSERT_EQ(editor.table()->columnCount(), 3);  // U, p_rgh, alpha: the case is laminar
    EXPECT_EQ(editor.offeredTypes("leftWall", "U"),
              (QStringList{"noSlip", "movingWallVelocity", "slip", "fixedValue"}));
    EXPECT_EQ(editor.offeredTypes("leftWall", "p_rgh"), (QStringList{"fixedFluxPressure", "zeroGradient"}));
    EXPECT_EQ(editor.offeredTypes("leftWall", "alpha"), QStringList{"zeroGradient"});
    EXPECT_EQ(editor.offeredTypes("frontAndBack", "U"), QStringList{"empty"});
    const QStringList top = editor.offeredTypes("atmosphere", "U");
    EXPECT_TRUE(top.contains("pressureInletOutletVelocity"));
    EXPECT_FALSE(top.contains("noSlip"));
    EXPECT_TRUE(editor.offeredTypes("atmosphere", "p_rgh").contains("totalPressure"));

    // With k-omega SST the table gains k, omega and nut, with wall functions on walls.
    json sst = original;
    sst["turbulence"]["model"] = "kOmegaSST";
    EXPECT_EQ(conditionFields(sst), (std::vector<std::string>{"U", "p_rgh", "alpha", "k", "omega", "nut"}));
    EXPECT_EQ(sensibleConditionTypes(sst, "k", PatchType::Wall),
              (std::vector<std::string>{"wallFunction", "fixedValue"}));
    EXPECT_EQ(sensibleConditionTypes(sst, "nut", PatchType::Patch),
              (std::vector<std::string>{"calculated", "zeroGradient"}));
    EXPECT_EQ(sensibleConditionTypes(sst, "omega", PatchType::Symmetry), std::vector<std::string>{"symmetry"});
}

TEST_F(CaseEditorsTest, ChoosingATypeIsOneUndoableCommandWithTheParametersItNeeds)
{
    BoundaryConditionEditor editor(document);
    ASSERT_TRUE(editor.chooseType("leftWall", "U", "fixedValue"));
    EXPECT_EQ(document.caseJson()["boundaryConditions"]["leftWall"]["U"],
              json({{"type", "fixedValue"}, {"value", {0.0, 0.0, 0.0}}}));
    EXPECT_EQ(document.undoStack()->count(), 1);
    // The atmosphere's alpha keeps its value when it becomes fixedValue.
    ASSERT_TRUE(editor.chooseType("atmosphere", "alpha", "fixedValue"));
    EXPECT_EQ(document.caseJson()["boundaryConditions"]["atmosphere"]["alpha"],
              json({{"type", "fixedValue"}, {"value", 0}, {"inletValue", 0}}));
    // A wall condition on the empty front and back is refused, with the reason.
    QStringList refusals;
    QObject::connect(&editor, &BoundaryConditionEditor::editRefused, [&](const QString& r) { refusals << r; });
    EXPECT_FALSE(editor.chooseType("frontAndBack", "U", "noSlip"));
    ASSERT_EQ(refusals.size(), 1);
    EXPECT_TRUE(refusals[0].contains("frontAndBack")) << refusals[0].toStdString();
    document.undoStack()->undo();
    document.undoStack()->undo();
    EXPECT_EQ(document.caseJson(), original);
}

TEST_F(CaseEditorsTest, TheCaseTreeMapsItsSectionsToTheCase)
{
    CaseTree tree(document);
    QStringList top;
    for (int i = 0; i < tree.topLevelItemCount(); ++i) top << tree.topLevelItem(i)->text(0);
    EXPECT_EQ(top, (QStringList{"Geometry", "Domain & Mesh", "Fluids & Physics", "Boundary Conditions", "Motion",
                                "Propulsion", "Solver", "Monitors", "Results"}));
    std::vector<CaseTreeSelection> selections;
    QObject::connect(&tree, &CaseTree::selected, [&](const CaseTreeSelection& s) { selections.push_back(s); });
    ASSERT_TRUE(tree.selectPointer("/solver"));
    ASSERT_EQ(selections.size(), 1u);
    EXPECT_EQ(selections.back().section, CaseSection::Properties);
    ASSERT_TRUE(tree.selectPatch("lowerWall"));
    EXPECT_EQ(selections.back().section, CaseSection::BoundaryConditions);
    EXPECT_EQ(selections.back().patch, "lowerWall");
}

}  // namespace
}  // namespace keelson::gui
