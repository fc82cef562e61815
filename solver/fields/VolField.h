#pragma once
// A cell-centred field with its boundary values: the internal values (one per cell),
// one boundary condition per patch, and the boundary-face values and coefficients those
// conditions produce (indexed by face − nInternalFaces, for the faces up to
// PolyMesh::nFacesWithValues()).
//
// Empty patches take no part in the discretisation. Those that end the face list (the
// front and back of most 2D meshes, half their faces) keep no values at all; one between
// other patches keeps its owners' values from the first correctBoundaryConditions() after
// the condition was set, not kept up to date (mirroring them at every correction cost a
// dam-break run on one thread 3 % and 13 % in two alternating comparisons).
// boundaryValuesForOutput() gives every boundary face a value, those of empty patches
// from the cells.

#include <stdexcept>
#include <string>
#include <vector>

#include "solver/fields/BoundaryCondition.h"
#include "solver/core/ParallelLoops.h"
#include "solver/mesh/PolyMesh.h"

namespace keelson {

template <class T>
class VolField {
public:
    VolField(std::string name, const PolyMesh& mesh, T initial)
        : name_(std::move(name)),
          mesh_(&mesh),
          internal_(mesh.nCells(), initial),
          boundaryValues_(mesh.nBoundaryFacesWithValues(), initial),
          conditions_(mesh.patches().size()),
          coefficients_(mesh.patches().size()),
          emptyPatchSet_(mesh.patches().size(), 0)
    {
    }
    VolField(const VolField& other) { *this = other; }
    VolField& operator=(const VolField& other)
    {
        if (this == &other) return *this;
        name_ = other.name_;
        mesh_ = other.mesh_;
        internal_ = other.internal_;
        boundaryValues_ = other.boundaryValues_;
        coefficients_ = other.coefficients_;
        emptyPatchSet_ = other.emptyPatchSet_;
        conditions_.clear();
        for (const auto& c : other.conditions_) conditions_.push_back(c ? c->clone() : nullptr);
        return *this;
    }
    VolField(VolField&&) noexcept = default;
    VolField& operator=(VolField&&) noexcept = default;

    const std::string& name() const { return name_; }
    const PolyMesh& mesh() const { return *mesh_; }

    std::vector<T>& internal() { return internal_; }
    const std::vector<T>& internal() const { return internal_; }
    T& operator[](Label cell) { return internal_[cell]; }
    const T& operator[](Label cell) const { return internal_[cell]; }

    // Value on boundary face `face` (a global face index from nInternalFaces to
    // nFacesWithValues).
    const T& boundaryValue(Label face) const
    {
        return boundaryValues_[face - mesh_->nInternalFaces()];
    }
    const std::vector<T>& boundaryValues() const { return boundaryValues_; }

    // A value on every boundary face (nFaces − nInternalFaces), those of empty patches
    // their owners' present values, for writing and display.
    std::vector<T> boundaryValuesForOutput() const
    {
        const Label nInternal = mesh_->nInternalFaces();
        std::vector<T> values = boundaryValues_;
        values.resize(static_cast<std::size_t>(mesh_->nFaces() - nInternal));
        for (std::size_t p = 0; p < conditions_.size(); ++p) {
            if (!conditions_[p] || !conditions_[p]->isEmpty()) continue;
            const Patch& patch = mesh_->patches()[p];
            parallelFor(patch.size, [&](Label i) {
                const Label face = patch.start + i;
                values[face - nInternal] = internal_[mesh_->owner()[face]];
            });
        }
        return values;
    }

    // Throws std::invalid_argument for a condition other than empty on an empty patch that
    // keeps no values (PolyMesh::holdsNoValues).
    void setCondition(Label patch, BoundaryConditionPtr<T> condition)
    {
        const Patch& meshPatch = mesh_->patches().at(patch);
        if (condition && !condition->isEmpty() && mesh_->holdsNoValues(meshPatch) &&
            meshPatch.size > 0) {
            throw std::invalid_argument("field '" + name_ + "': patch '" + meshPatch.name +
                                        "' is empty and takes only the empty condition");
        }
        conditions_.at(patch) = std::move(condition);
        emptyPatchSet_.at(patch) = 0;
    }
    BoundaryCondition<T>* condition(Label patch) const { return conditions_.at(patch).get(); }
    // The boundary coefficients of a patch's faces (none on an empty patch).
    const BoundaryCoefficients<T>& coefficients(Label patch) const
    {
        return coefficients_.at(patch);
    }

    // Updates the conditions' coefficients and the boundary values from the current
    // internal field.
    void correctBoundaryConditions(const BoundaryContext& context = {})
    {
        const auto& patches = mesh_->patches();
        const auto& owner = mesh_->owner();
        for (std::size_t p = 0; p < patches.size(); ++p) {
            if (!conditions_[p]) {
                throw std::logic_error("field '" + name_ + "' has no condition on patch '" +
                                       patches[p].name + "'");
            }
            auto& coeffs = coefficients_[p];
            const bool empty = conditions_[p]->isEmpty();
            if (empty) {
                if (emptyPatchSet_[p]) continue;
                emptyPatchSet_[p] = 1;
            }
            conditions_[p]->update(*mesh_, patches[p], internal_, context, coeffs);
            if (mesh_->holdsNoValues(patches[p])) continue;
            // Over an empty patch (half the faces of a 2D mesh) this loop is long enough
            // to share out. Its faces have no coefficients and mirror the cell.
            const Label start = patches[p].start;
            const Label nInternal = mesh_->nInternalFaces();
            parallelFor(patches[p].size, [&](Label i) {
                const Label face = start + i;
                boundaryValues_[face - nInternal] =
                    empty ? internal_[owner[face]]
                          : multiply(coeffs.internal[i], internal_[owner[face]]) +
                                coeffs.boundary[i];
            });
        }
    }

    // True when some patch fixes the value (else an elliptic equation needs a reference).
    bool hasFixedValue() const
    {
        for (const auto& c : conditions_) {
            if (c && c->fixesValue()) return true;
        }
        return false;
    }

    static Scalar multiply(Scalar a, Scalar b)
    {
        return a * b;
    }
    static Vec3 multiply(const Vec3& a, const Vec3& b)
    {
        return a.cwiseProduct(b);
    }

private:
    std::string name_;
    const PolyMesh* mesh_ = nullptr;
    std::vector<T> internal_;
    std::vector<T> boundaryValues_;
    std::vector<BoundaryConditionPtr<T>> conditions_;
    std::vector<BoundaryCoefficients<T>> coefficients_;
    std::vector<char> emptyPatchSet_;  // per patch: its empty condition's values are set
};

using VolScalarField = VolField<Scalar>;
using VolVectorField = VolField<Vec3>;

}  // namespace keelson
