// Boundary values of a cell field (solver/fields/VolField.h): the conditions' patches follow
// the cells at every correction; empty patches, which take no part in the discretisation,
// keep no values where they end the face list and are set once elsewhere, and are filled
// from the cells for output; a condition set anew is applied.

#include <memory>

#include <gtest/gtest.h>

#include "solver/fields/VolField.h"
#include "tests/support/UnitSquareMesh.h"

namespace keelson {
namespace {

VolScalarField fieldWithEmptyFrontAndBack(const PolyMesh& mesh)
{
    VolScalarField field("T", mesh, 0.0);
    field.setCondition(mesh.findPatch("sides"), std::make_unique<ZeroGradientCondition<Scalar>>());
    field.setCondition(mesh.findPatch("frontAndBack"), std::make_unique<EmptyCondition<Scalar>>());
    for (Label c = 0; c < mesh.nCells(); ++c) field[c] = 1.0 + c;
    field.correctBoundaryConditions();
    return field;
}

// The unit square with its empty front and back moved before the sides: an empty patch
// that does not end the face list.
PolyMesh emptyPatchFirst(const PolyMesh& mesh)
{
    const Patch sides = mesh.patches()[mesh.findPatch("sides")];
    const Patch empty = mesh.patches()[mesh.findPatch("frontAndBack")];
    const std::vector<PolyMesh::Face> all = mesh.faceLists();
    std::vector<PolyMesh::Face> faces(all.begin(), all.begin() + mesh.nInternalFaces());
    LabelList owner(mesh.owner().begin(), mesh.owner().begin() + mesh.nInternalFaces());
    for (const Patch* p : {&empty, &sides}) {
        for (Label f = p->start; f < p->start + p->size; ++f) {
            faces.push_back(all[f]);
            owner.push_back(mesh.owner()[f]);
        }
    }
    const Label nInternal = mesh.nInternalFaces();
    std::vector<Patch> patches = {
        {"frontAndBack", PatchType::Empty, nInternal, empty.size},
        {"sides", PatchType::Wall, nInternal + empty.size, sides.size}};
    return PolyMesh(mesh.points(), faces, owner, mesh.neighbour(), patches);
}

TEST(VolField, EmptyPatchesThatEndTheFacesKeepNoValuesAndAreFilledFromTheCellsForOutput)
{
    const PolyMesh mesh = test::unitSquareMesh(4);
    const Patch& sides = mesh.patches()[mesh.findPatch("sides")];
    const Patch& empty = mesh.patches()[mesh.findPatch("frontAndBack")];
    ASSERT_EQ(empty.start + empty.size, mesh.nFaces());
    EXPECT_EQ(mesh.nFacesWithValues(), empty.start);
    EXPECT_TRUE(mesh.holdsNoValues(empty));
    EXPECT_FALSE(mesh.holdsNoValues(sides));
    VolScalarField field = fieldWithEmptyFrontAndBack(mesh);
    EXPECT_EQ(static_cast<Label>(field.boundaryValues().size()), sides.size);
    const auto& owner = mesh.owner();
    for (Label c = 0; c < mesh.nCells(); ++c) field[c] = -2.0 * c;
    field.correctBoundaryConditions();
    EXPECT_EQ(field.boundaryValue(sides.start), -2.0 * owner[sides.start]);
    // What is written has a value on every boundary face, the present cell's on empty ones.
    const ScalarList output = field.boundaryValuesForOutput();
    const Label nInternal = mesh.nInternalFaces();
    ASSERT_EQ(static_cast<Label>(output.size()), mesh.nFaces() - nInternal);
    for (Label f = empty.start; f < empty.start + empty.size; ++f) {
        EXPECT_EQ(output[f - nInternal], -2.0 * owner[f]) << "face " << f;
    }
    for (Label f = sides.start; f < sides.start + sides.size; ++f) {
        EXPECT_EQ(output[f - nInternal], field.boundaryValue(f));
    }
    // Such a patch takes no other condition: there is nowhere to keep its values.
    EXPECT_THROW(field.setCondition(mesh.findPatch("frontAndBack"),
                                    std::make_unique<FixedValueCondition<Scalar>>(5.0)),
                 std::invalid_argument);
}

TEST(VolField, AnEmptyPatchBetweenOthersIsSetOnceAndFilledFromTheCellsForOutput)
{
    const PolyMesh mesh = emptyPatchFirst(test::unitSquareMesh(4));
    EXPECT_EQ(mesh.nFacesWithValues(), mesh.nFaces());
    VolScalarField field = fieldWithEmptyFrontAndBack(mesh);
    const Patch& sides = mesh.patches()[mesh.findPatch("sides")];
    const Patch& empty = mesh.patches()[mesh.findPatch("frontAndBack")];
    const auto& owner = mesh.owner();
    // First correction: every patch holds its owners' values.
    EXPECT_EQ(field.boundaryValue(empty.start), 1.0 + owner[empty.start]);
    for (Label c = 0; c < mesh.nCells(); ++c) field[c] = -2.0 * c;
    field.correctBoundaryConditions();
    // The zero-gradient sides follow the cells; the empty faces keep their first values...
    EXPECT_EQ(field.boundaryValue(sides.start), -2.0 * owner[sides.start]);
    EXPECT_EQ(field.boundaryValue(empty.start), 1.0 + owner[empty.start]);
    // ...and are the present cell values in what is written.
    const ScalarList output = field.boundaryValuesForOutput();
    const Label nInternal = mesh.nInternalFaces();
    for (Label f = empty.start; f < empty.start + empty.size; ++f) {
        EXPECT_EQ(output[f - nInternal], -2.0 * owner[f]) << "face " << f;
    }
    for (Label f = sides.start; f < sides.start + sides.size; ++f) {
        EXPECT_EQ(output[f - nInternal], field.boundaryValue(f));
    }
}

TEST(VolField, AConditionSetAnewIsAppliedAtTheNextCorrection)
{
    const PolyMesh mesh = emptyPatchFirst(test::unitSquareMesh(4));
    VolScalarField field = fieldWithEmptyFrontAndBack(mesh);
    const Label emptyPatch = mesh.findPatch("frontAndBack");
    const Patch& empty = mesh.patches()[emptyPatch];
    field.setCondition(emptyPatch, std::make_unique<FixedValueCondition<Scalar>>(5.0));
    field.correctBoundaryConditions();
    EXPECT_EQ(field.boundaryValue(empty.start), 5.0);
    EXPECT_EQ(field.coefficients(emptyPatch).boundary.front(), 5.0);
    // Back to empty: the fixed value's coefficients are dropped (an empty patch keeps none)
    // and the faces mirror the cells once more.
    field.setCondition(emptyPatch, std::make_unique<EmptyCondition<Scalar>>());
    field.correctBoundaryConditions();
    EXPECT_TRUE(field.coefficients(emptyPatch).internal.empty());
    EXPECT_TRUE(field.coefficients(emptyPatch).boundary.empty());
    for (Label f = empty.start; f < empty.start + empty.size; ++f) {
        EXPECT_EQ(field.boundaryValue(f), field[mesh.owner()[f]]) << "face " << f;
    }
}

}  // namespace
}  // namespace keelson
