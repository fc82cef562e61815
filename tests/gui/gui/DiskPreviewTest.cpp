// The actuator-disk preview (issue 7, item 3): each disk's f_bx(r) and f_bθ(r) at its
// operating point, which integrate over the annulus to the thrust and torque.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>
#include <qcustomplot.h>

#include "GuiTestSupport.h"
#include "gui/editors/DiskPreview.h"

using namespace keelson::gui;

namespace {

// ∫ f 2π r Δ dr (axial) or ∫ f r 2π r Δ dr (tangential, the torque) by the trapezoidal rule.
double integrate(QCPGraph* graph, double thickness, bool moment)
{
    const QCPGraphDataContainer& data = *graph->data();
    double sum = 0;
    for (auto it = data.constBegin(); it + 1 != data.constEnd(); ++it) {
        const auto next = it + 1;
        const double f0 = it->value * it->key * (moment ? it->key : 1.0);
        const double f1 = next->value * next->key * (moment ? next->key : 1.0);
        sum += 0.5 * (f0 + f1) * (next->key - it->key);
    }
    return 2 * std::acos(-1.0) * thickness * sum;
}

}  // namespace

TEST(DiskPreview, DrawsEachDiskAtItsOperatingPointAndSaysWhyWhenItCannot)
{
    test::application();
    const nlohmann::json prescribed = {
        {"name", "prop"}, {"centre", {0, 0, 0}}, {"axis", {1, 0, 0}}, {"rotation", "right"},
        {"hubRadius", 0.02}, {"tipRadius", 0.1}, {"thickness", 0.01},
        {"operatingPoint", {{"thrust", 40.0}, {"torque", 0.8}}}};
    const nlohmann::json openWater = {
        {"name", "pod"}, {"centre", {1, 0, 0}}, {"axis", {1, 0, 0}}, {"rotation", "left"},
        {"hubRadius", 0.01}, {"tipRadius", 0.05}, {"thickness", 0.005},
        {"operatingPoint",
         {{"openWaterTable", {{"J", {0.2, 0.6}}, {"KT", {0.4, 0.2}}, {"KQ", {0.05, 0.03}}}},
          {"diameter", 0.1}, {"revolutionsPerSecond", 10.0},
          {"inflow", {{"upstreamDistance", 0.05}, {"length", 0.05}}}}}};
    const nlohmann::json doc = {{"fluids", {{"water", {{"density", 1000.0}}}}},
                                {"propulsion", {{"actuatorDisks", {prescribed, openWater}}}}};
    DiskPreview preview;
    preview.showCase(doc);
    ASSERT_EQ(preview.diskCount(), 2);
    ASSERT_EQ(preview.plot()->graphCount(), 4);
    // The drawn profiles integrate to T and Q (200 samples; the √(1 − r*) edge limits the
    // trapezoidal rule to about 0.1 %).
    EXPECT_NEAR(integrate(preview.plot()->graph(0), 0.01, false), 40.0, 0.005 * 40.0);
    EXPECT_NEAR(integrate(preview.plot()->graph(1), 0.01, true), 0.8, 0.005 * 0.8);
    // Open water at the middle of the J range (J = 0.4: K_T 0.3, K_Q 0.04):
    // T = ρ n² D⁴ K_T = 1000 × 10² × 0.1⁴ × 0.3 = 3 N, Q = ρ n² D⁵ K_Q = 0.04 N m.
    EXPECT_NEAR(integrate(preview.plot()->graph(2), 0.005, false), 3.0, 0.005 * 3.0);
    EXPECT_NEAR(integrate(preview.plot()->graph(3), 0.005, true), 0.04, 0.005 * 0.04);
    ASSERT_TRUE(preview.advanceRatio().has_value());
    EXPECT_DOUBLE_EQ(*preview.advanceRatio(), 0.4);
    // At the J the user picks, J = 0.5: K_T 0.25, K_Q 0.035, so T = 2.5 N, Q = 0.035 N m.
    preview.setAdvanceRatio(0.5);
    EXPECT_NEAR(integrate(preview.plot()->graph(2), 0.005, false), 2.5, 0.005 * 2.5);
    EXPECT_NEAR(integrate(preview.plot()->graph(3), 0.005, true), 0.035, 0.005 * 0.035);
    EXPECT_TRUE(preview.note().contains("open water at J = 0.5")) << preview.note().toStdString();
    // The pick survives a redraw of the same case (an edit elsewhere in the document).
    preview.showCase(doc);
    EXPECT_DOUBLE_EQ(*preview.advanceRatio(), 0.5);
    // For a look by eye: the build folder gets the picture.
    preview.resize(700, 420);
    preview.grab().save(QStringLiteral(KEELSON_BINARY_DIR "/disk-preview.png"));
    preview.showCase(nlohmann::json::object());
    EXPECT_EQ(preview.diskCount(), 0);
    EXPECT_FALSE(preview.advanceRatio().has_value());

    // A disk the run would refuse (hub beyond tip): nothing drawn, the run's reason shown.
    nlohmann::json broken = doc;
    broken["propulsion"]["actuatorDisks"][1]["hubRadius"] = 0.06;
    preview.showCase(broken, "ship.json");
    EXPECT_EQ(preview.diskCount(), 0);
    EXPECT_TRUE(preview.note().contains("ship.json: /propulsion/actuatorDisks/1")) << preview.note().toStdString();
}
