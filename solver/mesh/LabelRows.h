#pragma once
// Rows of labels of different lengths kept in two lists (compressed rows): row i is
// entries[start[i]] ... entries[start[i + 1] − 1]. One list of lists holds a heap block and
// a 24-byte header per row: for the cells around each point of a 145,152-cell 2D mesh
// 25.6 MB, in this form 5.9 MB; for its 581,440 faces 23.3 MB against 11.6 MB.

#include <span>
#include <vector>

#include "solver/core/Types.h"

namespace keelson {

struct LabelRows {
    LabelList start;    // size() + 1 offsets (empty when there are no rows)
    LabelList entries;

    // Declared so that a braced list of lists cannot be taken for the two members.
    LabelRows() = default;
    static LabelRows fromLists(const std::vector<LabelList>& lists)
    {
        LabelRows rows;
        rows.start.reserve(lists.size() + 1);
        rows.start.push_back(0);
        std::size_t total = 0;
        for (const LabelList& list : lists) total += list.size();
        rows.entries.reserve(total);
        for (const LabelList& list : lists) {
            rows.entries.insert(rows.entries.end(), list.begin(), list.end());
            rows.start.push_back(static_cast<Label>(rows.entries.size()));
        }
        return rows;
    }
    std::vector<LabelList> toLists() const
    {
        std::vector<LabelList> lists;
        lists.reserve(static_cast<std::size_t>(size()));
        for (Label i = 0; i < size(); ++i) lists.emplace_back((*this)[i].begin(), (*this)[i].end());
        return lists;
    }

    Label size() const { return start.empty() ? 0 : static_cast<Label>(start.size()) - 1; }
    bool empty() const { return size() == 0; }
    std::span<const Label> operator[](Label row) const
    {
        return {entries.data() + start[row], entries.data() + start[row + 1]};
    }
};

}  // namespace keelson
