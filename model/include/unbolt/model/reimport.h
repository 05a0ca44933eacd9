// Re-importing a revised model (issue 15): the same file, updated. Parts of the revision are
// matched to the project's parts, and what the author made for the matched ones is kept.
//
// Matching, in this order, each part matched at most once:
//  1. the same node path (else the same name) and the same geometry at the same placement:
//     unchanged;
//  2. the same node path or name, the same geometry, another placement: moved;
//  3. the same node path or name, another geometry: geometry changed;
//  4. of the rest, the same geometry at the same placement under another name: renamed (kept as
//     unchanged);
// everything else is removed (old) or added (new). Geometries are the same when their vertex
// and triangle counts agree and every vertex lies within 1e-6 of the model's diagonal of its
// counterpart; placements when rotations agree within 1e-6 and translations within 1e-6 of the
// diagonal.
//
// Kept, with part indices renumbered: partitions, designated motions, targets and the base
// whose parts all still exist; excluded directions and settings; step titles and notes, the
// step arrangement, the steps' tools and the steps' views (camera, display, and each callout
// whose part still exists) whose parts all still exist; colours and visibility of matched
// parts. The blocking data and the sequence belong to the old geometry and go (the
// editor preprocesses again).
#pragma once

#include "unbolt/model/project_data.h"

#include <QStringList>

#include <optional>

namespace unbolt::model {

struct ReimportReport {
    std::vector<std::optional<std::uint32_t>> newIndexOfOld;                 // per old part
    QStringList unchanged, renamed, moved, geometryChanged, added, removed;  // part names
    QStringList notKept;  // sentences: the constraints and notes that lost a part
    bool changed() const
    {
        return !renamed.isEmpty() || !moved.isEmpty() || !geometryChanged.isEmpty() || !added.isEmpty() ||
               !removed.isEmpty();
    }
    // The report as a few lines for the user.
    QString summary() const;
};

// The project `old` with its model replaced by `revised` and what can be kept kept.
ProjectData reimported(const ProjectData& old, Assembly revised, ReimportReport* report = nullptr);

}  // namespace unbolt::model
