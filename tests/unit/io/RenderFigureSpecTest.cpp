// Parsing of figure specifications (io/render/FigureSpec.h).
#include <utility>

#include <gtest/gtest.h>

#include "io/render/FigureSpec.h"

namespace keelson::render {
namespace {

std::string errorOf(const std::string& text)
{
    try {
        parseFigureSpec(text);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

TEST(RenderFigureSpec, DefaultsAreAFreeSurfaceAtTheLatestTime)
{
    const FigureSpec spec = parseFigureSpec("");
    EXPECT_EQ(spec.kind, FigureKind::Surface);
    EXPECT_TRUE(spec.dampingZones);
    EXPECT_FALSE(parseFigureSpec("damping=off").dampingZones);
    EXPECT_NE(errorOf("damping=maybe"), "");
    EXPECT_FALSE(spec.time.has_value());
    EXPECT_FALSE(spec.camera.has_value());
    EXPECT_EQ(spec.width, 1600);
    EXPECT_EQ(spec.height, 1000);
}

TEST(RenderFigureSpec, ASurfaceIsColouredByElevationOrByAField)
{
    EXPECT_EQ(parseFigureSpec("").surfaceField, "");
    EXPECT_EQ(parseFigureSpec("surfaceColour=p_rgh").surfaceField, "p_rgh");
    EXPECT_EQ(parseFigureSpec("surfaceColour=|U|").surfaceField, "U");
    EXPECT_EQ(parseFigureSpec("surfaceColour=U,surfaceColour=elevation").surfaceField, "");
    EXPECT_NE(errorOf("surfaceColour=alpha").find("expected elevation, U, p or p_rgh"),
              std::string::npos);
    EXPECT_NE(errorOf("surfaceColour=T"), "");
}

// The wall patches of a surface figure are plain or coloured by a boundary field; a slice
// keeps the colour bar for its own field, so walls=... is refused with one.
TEST(RenderFigureSpec, TheWallsOfASurfaceAreColouredByYPlusOrTheirShear)
{
    EXPECT_EQ(parseFigureSpec("").wallField, "");
    EXPECT_EQ(parseFigureSpec("walls=yPlus").wallField, "yPlus");
    EXPECT_EQ(parseFigureSpec("walls=wallShearStress").wallField, "wallShearStress");
    EXPECT_EQ(parseFigureSpec("walls=yPlus,walls=plain").wallField, "");
    EXPECT_NE(errorOf("walls=tau").find("expected plain, yPlus or wallShearStress"),
              std::string::npos);
    EXPECT_NE(errorOf("kind=slice,walls=yPlus").find("a slice's colour bar is its field's"),
              std::string::npos);
}

TEST(RenderFigureSpec, AValueInDoubleQuotesMayHoldCommas)
{
    const FigureSpec spec =
        parseFigureSpec(R"(kind=slice, title="KCS, Fn = 0.26, drift 10 deg" ,field=U)");
    EXPECT_EQ(spec.title, "KCS, Fn = 0.26, drift 10 deg");
    EXPECT_EQ(spec.field, "U");
    EXPECT_EQ(parseFigureSpec("title=\"plain\"").title, "plain");
    EXPECT_NE(errorOf(R"(kind=slice,title="open, never closed)").find("not closed"),
              std::string::npos);
}

TEST(RenderFigureSpec, ReadsEveryKey)
{
    const FigureSpec spec = parseFigureSpec(
        " kind=slice, field=p_rgh,vectors=on,camera=top,time=0.35,size=800x500,"
        "origin=0;0.5;-1e-3,normal=y,title=Dam break");
    EXPECT_EQ(spec.kind, FigureKind::Slice);
    EXPECT_EQ(spec.field, "p_rgh");
    EXPECT_TRUE(spec.vectors);
    EXPECT_EQ(spec.camera, CameraPreset::Top);
    EXPECT_EQ(spec.time, 0.35);
    EXPECT_EQ(spec.width, 800);
    EXPECT_EQ(spec.height, 500);
    EXPECT_EQ(*spec.sliceOrigin, Vec3(0, 0.5, -1e-3));
    EXPECT_EQ(*spec.sliceNormal, Vec3::UnitY());
    EXPECT_EQ(spec.title, "Dam break");
    EXPECT_EQ(parseFigureSpec("kind=slice,field=|U|").field, "U");
    EXPECT_EQ(defaultFigureName(spec), "slice_p_rgh_t0.35");
}

TEST(RenderFigureSpec, ReadsAColourRangeAndAnIsoValue)
{
    const FigureSpec spec = parseFigureSpec("kind=surface,range=-0.1;0.25,iso=0.3");
    EXPECT_EQ(spec.colourRange, std::make_pair(-0.1, 0.25));
    EXPECT_EQ(spec.isoValue, 0.3);
    EXPECT_EQ(parseFigureSpec("kind=surface").isoValue, 0.5);
    EXPECT_FALSE(parseFigureSpec("kind=slice").colourRange.has_value());
    EXPECT_EQ(errorOf("range=1;0"),
              "figure 'range=1;0': the lowest value must lie below the highest");
    EXPECT_EQ(errorOf("range=1"),
              "figure 'range=1': expected the lowest and highest value separated by ';'");
    EXPECT_EQ(errorOf("iso=1"),
              "figure 'iso=1': the free surface's volume fraction must lie between 0 and 1");
}

TEST(RenderFigureSpec, ComparisonNeedsItsColumnsAndDefaultsTheReferenceOnes)
{
    const FigureSpec spec = parseFigureSpec(
        "kind=comparison,computed=front.csv,x=T,y=Z,reference=/data/mm.csv,where=a_inch=2.25");
    EXPECT_EQ(spec.comparison.referenceX, "T");
    EXPECT_EQ(spec.comparison.referenceY, "Z");
    EXPECT_TRUE(spec.comparison.hasWhere);
    EXPECT_EQ(spec.comparison.whereColumn, "a_inch");
    EXPECT_EQ(spec.comparison.whereValue, 2.25);
    EXPECT_NE(errorOf("kind=comparison,computed=front.csv,x=T").find("y=COLUMN"),
              std::string::npos);
}

TEST(RenderFigureSpec, ErrorsNameTheItemAndTheReason)
{
    EXPECT_NE(errorOf("kind=slice,size=800").find("figure 'size=800'"), std::string::npos);
    EXPECT_NE(errorOf("kind=slices").find("unknown kind"), std::string::npos);
    EXPECT_NE(errorOf("field=T").find("unknown field 'T'"), std::string::npos);
    EXPECT_NE(errorOf("camera=front").find("unknown camera"), std::string::npos);
    EXPECT_NE(errorOf("time=soon").find("'soon' is not a number"), std::string::npos);
    EXPECT_NE(errorOf("colour=red").find("unknown key 'colour'"), std::string::npos);
    EXPECT_NE(errorOf("normal=0;0;0").find("zero"), std::string::npos);
    EXPECT_NE(errorOf("size=8x5").find("between 16 and 16384"), std::string::npos);
    EXPECT_NE(errorOf("kind=monitors").find("columns="), std::string::npos);
}

}  // namespace
}  // namespace keelson::render
