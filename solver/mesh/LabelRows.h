#pragma once
// Rows of labels of different lengths kept in two lists (compressed rows): row i is
// entries[start[i]] ... entries[start[i + 1] − 1]. One list of lists holds a heap block and
// a 24-byte header per row: for the cells around each point of a 145,152-cell 2D mesh
// 25.6 MB, in this form 5.9 MB.

#include <span>

#include "solver/core/Types.h"

namespace keelson {

struct LabelRows {
    LabelList start;    // size() + 1 offsets (empty when there are no rows)
    LabelList entries;

    Label size() const { return start.empty() ? 0 : static_cast<Label>(start.size()) - 1; }
    bool empty() const { return size() == 0; }
    std::span<const Label> operator[](Label row) const
    {
        return {entries.data() + start[row], entries.data() + start[row + 1]};
    }
};

}  // namespace keelson
