// The case document and its undo commands: every edit is undone exactly (the JSON and the
// saved text are identical to before), redone exactly, marks the document modified, and an
// edit that makes the case invalid is refused with the validator's reason.
#include <gtest/gtest.h>

#include "GuiTestSupport.h"
#include "io/case/CaseFile.h"

namespace keelson::gui {
namespace {

using nlohmann::json;

class CaseDocumentTest : public ::testing::Test {
protected:
    void SetUp() override
    {
        test::application();
        document.reset(test::exampleCase(), "/tmp/damBreak.json");
        original = document.caseJson();
    }

    // Undo must restore the document bit for bit, and redo must give the edit back.
    void expectExactUndoRedo(const json& edited)
    {
        ASSERT_TRUE(document.undoStack()->canUndo());
        document.undoStack()->undo();
        EXPECT_EQ(document.caseJson(), original);
        EXPECT_EQ(formatCase(document.caseJson()), formatCase(original));
        EXPECT_FALSE(document.isModified());
        document.undoStack()->redo();
        EXPECT_EQ(document.caseJson(), edited);
        EXPECT_TRUE(document.isModified());
    }

    CaseDocument document;
    json original;
};

TEST_F(CaseDocumentTest, SetValueIsUndoneExactly)
{
    ASSERT_TRUE(document.setValue("/solver/maxCo", 0.5));
    EXPECT_EQ(document.caseJson()["solver"]["maxCo"], 0.5);
    EXPECT_EQ(document.undoStack()->count(), 1);
    expectExactUndoRedo(document.caseJson());
}

TEST_F(CaseDocumentTest, SettingAnAbsentNestedKeyIsUndoneToAbsence)
{
    ASSERT_TRUE(document.removeValue("/solver/alpha"));
    original = document.caseJson();
    document.undoStack()->setClean();
    // solver.alpha is absent: the edit creates it, and undo must remove it again, not leave {}.
    ASSERT_TRUE(document.setValue("/solver/alpha/cAlpha", 0.5));
    EXPECT_EQ(document.caseJson()["solver"]["alpha"], json({{"cAlpha", 0.5}}));
    const json edited = document.caseJson();
    document.undoStack()->undo();
    EXPECT_FALSE(document.caseJson()["solver"].contains("alpha"));
    EXPECT_EQ(document.caseJson(), original);
    document.undoStack()->redo();
    EXPECT_EQ(document.caseJson(), edited);
}

TEST_F(CaseDocumentTest, RemoveValueIsUndoneExactly)
{
    ASSERT_TRUE(document.removeValue("/solver/maxCo"));
    EXPECT_FALSE(document.caseJson()["solver"].contains("maxCo"));
    expectExactUndoRedo(document.caseJson());
}

TEST_F(CaseDocumentTest, InsertAndRemoveArrayEntriesAreUndoneExactly)
{
    const json probe = {{"name", "wallProbe"}, {"location", {0.58, 0.05, 0.0073}}, {"fields", {"p"}}};
    ASSERT_TRUE(document.insertEntry("/monitors/probes", 0, probe));
    ASSERT_EQ(document.caseJson()["monitors"]["probes"].size(), 2u);
    EXPECT_EQ(document.caseJson()["monitors"]["probes"][0], probe);
    expectExactUndoRedo(document.caseJson());

    document.undoStack()->undo();
    ASSERT_TRUE(document.removeEntry("/monitors/probes", 0));
    EXPECT_TRUE(document.caseJson()["monitors"]["probes"].empty());
    expectExactUndoRedo(document.caseJson());
}

TEST_F(CaseDocumentTest, RemovingAMonitorAFigureShowsIsRefused)
{
    // The "gauges" figure plots columnGauge: removing the gauge would leave it dangling.
    const EditOutcome outcome = document.removeEntry("/monitors/gauges", 0);
    EXPECT_FALSE(outcome);
    EXPECT_TRUE(outcome.reason.contains("columnGauge")) << outcome.reason.toStdString();
    EXPECT_EQ(document.caseJson(), original);
}

TEST_F(CaseDocumentTest, ReplacingAWholeBoundaryConditionIsOneCommand)
{
    const json inlet = {{"type", "fixedValue"}, {"value", {0.1, 0, 0}}};
    ASSERT_TRUE(document.setValue("/boundaryConditions/leftWall/U", inlet));
    EXPECT_EQ(document.undoStack()->count(), 1);
    expectExactUndoRedo(document.caseJson());
}

TEST_F(CaseDocumentTest, ModifiedFlagFollowsTheCleanState)
{
    std::vector<bool> spy;
    QObject::connect(&document, &CaseDocument::modifiedChanged,
                     [&](bool modified) { spy.push_back(modified); });
    EXPECT_FALSE(document.isModified());
    ASSERT_TRUE(document.setValue("/solver/endTime", 0.5));
    ASSERT_TRUE(document.setValue("/solver/endTime", 0.6));
    EXPECT_TRUE(document.isModified());
    ASSERT_EQ(spy.size(), 1u);  // only the change of state is signalled
    EXPECT_TRUE(spy.at(0));
    document.undoStack()->undo();
    EXPECT_TRUE(document.isModified());
    document.undoStack()->undo();
    EXPECT_FALSE(document.isModified());
    ASSERT_EQ(spy.size(), 2u);
    EXPECT_FALSE(spy.at(1));
}

TEST_F(CaseDocumentTest, SettingTheSameValueAddsNoCommand)
{
    ASSERT_TRUE(document.setValue("/solver/maxCo", 1));
    EXPECT_EQ(document.undoStack()->count(), 0);
    EXPECT_FALSE(document.isModified());
}

TEST_F(CaseDocumentTest, InvalidValuesAreRefusedWithTheReason)
{
    const EditOutcome negative = document.setValue("/solver/maxCo", -1);
    EXPECT_FALSE(negative);
    EXPECT_TRUE(negative.reason.contains("solver.maxCo")) << negative.reason.toStdString();
    EXPECT_TRUE(negative.reason.contains("-1")) << negative.reason.toStdString();

    const EditOutcome word = document.setValue("/solver/endTime", "soon");
    EXPECT_FALSE(word);
    EXPECT_TRUE(word.reason.contains("solver.endTime")) << word.reason.toStdString();

    const EditOutcome badType = document.setValue("/boundaryConditions/leftWall/U/type", "wall");
    EXPECT_FALSE(badType);

    // A required key cannot be removed; an unknown key cannot be added.
    EXPECT_FALSE(document.removeValue("/solver/endTime"));
    EXPECT_FALSE(document.setValue("/solver/maxCourant", 2));
    // Consistency between parts is checked too: endTime must come after startTime.
    EXPECT_FALSE(document.setValue("/solver/startTime", 2));

    EXPECT_EQ(document.caseJson(), original);
    EXPECT_EQ(document.undoStack()->count(), 0);
    EXPECT_FALSE(document.isModified());
}

TEST_F(CaseDocumentTest, AnEditGuardRefusesWithItsReason)
{
    document.setEditGuard([](const std::string& pointer, const json*) {
        return pointer.rfind("/mesh", 0) == 0 ? QString("the mesh is in use by a run") : QString();
    });
    const EditOutcome refused = document.setValue("/mesh/convertToMeters", 0.2);
    EXPECT_FALSE(refused);
    EXPECT_EQ(refused.reason, "the mesh is in use by a run");
    EXPECT_TRUE(document.setValue("/solver/maxCo", 0.8));
}

TEST_F(CaseDocumentTest, EditsUndoAndRedoSignalWhatChanged)
{
    QStringList spy;
    QObject::connect(&document, &CaseDocument::changed,
                     [&](const QString& pointer) { spy.push_back(pointer); });
    ASSERT_TRUE(document.setValue("/solver/maxCo", 0.5));
    document.undoStack()->undo();
    document.undoStack()->redo();
    ASSERT_EQ(spy.size(), 3);
    for (const QString& pointer : spy) EXPECT_EQ(pointer, "/solver/maxCo");
}

TEST_F(CaseDocumentTest, SaveWritesTheCaseAndMarksItClean)
{
    test::TemporaryFolder folder;
    ASSERT_TRUE(document.setValue("/solver/endTime", 0.25));
    const QString path = QString::fromStdString((folder.path() / "edited.json").string());
    document.saveAs(path);
    EXPECT_FALSE(document.isModified());
    EXPECT_EQ(document.filePath(), path);
    // The saved file is what keelson-batch loads: valid, with the edit in it.
    const json loaded = loadCase(path.toStdString());
    EXPECT_EQ(loaded["solver"]["endTime"], 0.25);

    CaseDocument reopened;
    reopened.open(path);
    EXPECT_EQ(reopened.caseJson(), document.caseJson());
    EXPECT_FALSE(reopened.isModified());
    EXPECT_EQ(reopened.caseName(), "damBreak");
}

TEST_F(CaseDocumentTest, OpeningMalformedTextThrowsWithThePlace)
{
    test::TemporaryFolder folder;
    const auto file = folder.path() / "broken.json";
    std::ofstream(file) << "{\n  \"keelson\": 1,\n}\n";
    try {
        document.open(QString::fromStdString(file.string()));
        FAIL() << "a malformed case was opened";
    } catch (const CaseError& e) {
        EXPECT_EQ(e.kind, CaseErrorKind::Malformed);
        EXPECT_EQ(e.line, 3);
    }
    EXPECT_EQ(document.caseJson(), original);  // the open document is kept
}

}  // namespace
}  // namespace keelson::gui
