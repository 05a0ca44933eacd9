// Re-importing a revised model (see reimport.h).
#include "unbolt/model/reimport.h"

#include <QCoreApplication>

#include <algorithm>
#include <functional>
#include <map>

namespace unbolt::model {
namespace {

QString tr(const char* text, int n = -1)
{
    return QCoreApplication::translate("unbolt::model::Reimport", text, nullptr, n);
}

struct Tolerance {
    double length = 0;
    double rotation = 1e-6;
};

bool sameGeometry(const Geometry& a, const Geometry& b, const Tolerance& tolerance)
{
    if (a.mesh.vertices.size() != b.mesh.vertices.size() || a.mesh.triangles != b.mesh.triangles)
        return false;
    for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i)
        if ((a.mesh.vertices[i] - b.mesh.vertices[i]).cwiseAbs().maxCoeff() > tolerance.length)
            return false;
    return true;
}

bool samePlacement(const RigidTransform& a, const RigidTransform& b, const Tolerance& tolerance)
{
    return (a.rotation - b.rotation).cwiseAbs().maxCoeff() <= tolerance.rotation &&
           (a.translation - b.translation).cwiseAbs().maxCoeff() <= tolerance.length;
}

// The part's identity in its file: the node path, else its name.
QString identity(const Part& part)
{
    return part.nodePath.isEmpty() ? part.name : part.nodePath;
}

// `parts` renumbered, sorted; nullopt when one of them is gone.
std::optional<std::vector<std::uint32_t>> renumbered(const std::vector<std::uint32_t>& parts,
                                                     const std::vector<std::optional<std::uint32_t>>& newOfOld)
{
    std::vector<std::uint32_t> result;
    for (std::uint32_t p : parts) {
        if (p >= newOfOld.size() || !newOfOld[p])
            return std::nullopt;
        result.push_back(*newOfOld[p]);
    }
    std::sort(result.begin(), result.end());
    return result;
}

// The views of the steps whose parts all still exist, each with the callouts whose part does;
// `lost` hears of the rest.
template <typename Lost>
void keepStepViews(const std::map<StepKey, StepView>& views, const std::vector<std::optional<std::uint32_t>>& newOfOld,
                   std::map<StepKey, StepView>& kept, const Lost& lost)
{
    for (const auto& [key, view] : views) {
        std::optional<StepKey> parts = renumbered(key, newOfOld);
        if (!parts) {
            lost(tr("View of a step"), key);
            continue;
        }
        StepView now = view;
        now.callouts.clear();
        for (const Callout& callout : view.callouts) {
            if (auto part = renumbered({callout.part}, newOfOld)) {
                now.callouts.push_back(callout);
                now.callouts.back().part = part->front();
            } else {
                lost(tr("Callout \"%1\"").arg(callout.text), {callout.part});
            }
        }
        if (!now.empty())
            kept[std::move(*parts)] = std::move(now);
    }
}

QString names(const Assembly& assembly, const std::vector<std::uint32_t>& parts)
{
    QStringList list;
    for (std::uint32_t p : parts)
        list << (p < assembly.parts.size() ? assembly.parts[p].name : QString::number(p));
    return list.join(QStringLiteral(", "));
}

}  // namespace

QString ReimportReport::summary() const
{
    QStringList lines;
    auto add = [&](const QStringList& list, const char* text) {
        if (!list.isEmpty())
            lines << tr(text, int(list.size())).arg(list.join(QStringLiteral(", ")));
    };
    if (!changed())
        lines << tr("The revised model has the same parts at the same places.");
    add(added, "Added (%n): %1");
    add(removed, "Removed (%n): %1");
    add(moved, "Moved (%n): %1");
    add(geometryChanged, "Geometry changed (%n): %1");
    add(renamed, "Renamed (%n): %1");
    if (!notKept.isEmpty())
        lines << tr("Not kept (%n):", int(notKept.size())) << notKept;
    return lines.join(QLatin1Char('\n'));
}

ProjectData reimported(const ProjectData& old, Assembly revised, ReimportReport* reportOut)
{
    ReimportReport report;
    const Assembly& before = old.assembly;
    const gpu::BoundingBox box = worldBoundingBox(revised);
    const double diagonal = box.isEmpty() ? 1.0 : (box.max - box.min).norm();
    const Tolerance tolerance{1e-6 * diagonal};
    const std::size_t oldCount = before.parts.size(), newCount = revised.parts.size();
    std::vector<std::optional<std::uint32_t>> newOfOld(oldCount);
    std::vector<char> taken(newCount, 0);
    enum class Match { Unchanged, Moved, GeometryChanged, Renamed };
    std::vector<Match> how(oldCount, Match::Unchanged);
    std::multimap<QString, std::uint32_t> byIdentity;
    for (std::uint32_t q = 0; q < newCount; ++q)
        byIdentity.emplace(identity(revised.parts[q]), q);
    auto geometryOf = [](const Assembly& a, const Part& p) -> const Geometry* {
        return p.geometry >= 0 && std::size_t(p.geometry) < a.geometries.size() ? &a.geometries[std::size_t(p.geometry)]
                                                                                : nullptr;
    };
    auto congruent = [&](std::uint32_t p, std::uint32_t q) {
        const Geometry* a = geometryOf(before, before.parts[p]);
        const Geometry* b = geometryOf(revised, revised.parts[q]);
        return a && b && sameGeometry(*a, *b, tolerance);
    };
    auto placed = [&](std::uint32_t p, std::uint32_t q) {
        return samePlacement(before.parts[p].transform, revised.parts[q].transform, tolerance);
    };
    // Tests 1–3 by identity, strictest first; then test 4 by geometry and placement.
    const std::function<bool(std::uint32_t, std::uint32_t)> tests[] = {
        [&](std::uint32_t p, std::uint32_t q) { return congruent(p, q) && placed(p, q); },
        [&](std::uint32_t p, std::uint32_t q) { return congruent(p, q); },
        [&](std::uint32_t, std::uint32_t) { return true; },
    };
    const Match results[] = {Match::Unchanged, Match::Moved, Match::GeometryChanged};
    for (int t = 0; t < 3; ++t)
        for (std::uint32_t p = 0; p < oldCount; ++p) {
            if (newOfOld[p])
                continue;
            const auto [first, last] = byIdentity.equal_range(identity(before.parts[p]));
            for (auto it = first; it != last; ++it)
                if (!taken[it->second] && tests[t](p, it->second)) {
                    newOfOld[p] = it->second;
                    taken[it->second] = 1;
                    how[p] = results[t];
                    break;
                }
        }
    for (std::uint32_t p = 0; p < oldCount; ++p) {
        if (newOfOld[p])
            continue;
        for (std::uint32_t q = 0; q < newCount; ++q)
            if (!taken[q] && congruent(p, q) && placed(p, q)) {
                newOfOld[p] = q;
                taken[q] = 1;
                how[p] = Match::Renamed;
                break;
            }
    }

    ProjectData result;
    result.preprocessing = old.preprocessing;
    result.planning = old.planning;
    result.unavailableTools = old.unavailableTools;
    result.stepDisplay = old.stepDisplay;
    result.modelRevision = newRevision();
    for (std::uint32_t p = 0; p < oldCount; ++p) {
        const Part& part = before.parts[p];
        if (!newOfOld[p]) {
            report.removed << part.name;
            continue;
        }
        Part& now = revised.parts[*newOfOld[p]];
        now.colour = part.colour;  // the author's look of a part stays
        now.visible = part.visible;
        switch (how[p]) {
        case Match::Unchanged:
            report.unchanged << now.name;
            break;
        case Match::Moved:
            report.moved << now.name;
            break;
        case Match::GeometryChanged:
            report.geometryChanged << now.name;
            break;
        case Match::Renamed:
            report.renamed << tr("%1 (now %2)").arg(part.name, now.name);
            break;
        }
    }
    for (std::uint32_t q = 0; q < newCount; ++q)
        if (!taken[q])
            report.added << revised.parts[q].name;

    auto lost = [&](const QString& what, const std::vector<std::uint32_t>& parts) {
        report.notKept << tr("%1 (%2): a part is gone").arg(what, names(before, parts));
    };
    for (const Partition& partition : old.partitions) {
        if (auto parts = renumbered(partition.parts, newOfOld)) {
            Partition kept = partition;
            kept.parts = std::move(*parts);
            result.partitions.push_back(std::move(kept));
        } else {
            lost(tr("Partition \"%1\"").arg(partition.name), partition.parts);
        }
    }
    result.constraints.excluded = old.constraints.excluded;
    result.constraints.targetsEnabled = old.constraints.targetsEnabled;
    for (const DesignatedMotion& d : old.constraints.designated) {
        if (auto parts = renumbered(d.parts, newOfOld)) {
            DesignatedMotion kept = d;
            kept.parts = std::move(*parts);
            result.constraints.designated.push_back(std::move(kept));
        } else {
            lost(tr("Designated motion"), d.parts);
        }
    }
    for (std::uint32_t t : old.constraints.targets) {
        if (auto parts = renumbered({t}, newOfOld))
            result.constraints.targets.push_back(parts->front());
        else
            lost(tr("Target"), {t});
    }
    std::sort(result.constraints.targets.begin(), result.constraints.targets.end());
    if (old.planning.base) {
        if (auto parts = renumbered({*old.planning.base}, newOfOld)) {
            result.planning.base = parts->front();
        } else {
            result.planning.base.reset();
            lost(tr("Base part"), {*old.planning.base});
        }
    }
    for (const auto& [key, annotation] : old.annotations) {
        if (auto parts = renumbered(key, newOfOld))
            result.annotations[std::move(*parts)] = annotation;
        else
            lost(annotation.title.isEmpty() ? tr("Notes of a step") : tr("Step \"%1\"").arg(annotation.title), key);
    }
    for (const auto& [key, tools] : old.stepTools) {
        if (auto parts = renumbered(key, newOfOld))
            result.stepTools[std::move(*parts)] = tools;
        else
            lost(tr("Tools of a step"), key);
    }
    keepStepViews(old.stepViews, newOfOld, result.stepViews, lost);
    for (const std::vector<StepKey>& step : old.stepEdits.steps) {
        std::vector<StepKey> keys;
        for (const StepKey& key : step)
            if (auto parts = renumbered(key, newOfOld))
                keys.push_back(std::move(*parts));
        if (!keys.empty())
            result.stepEdits.steps.push_back(std::move(keys));
    }
    result.assembly = std::move(revised);
    report.newIndexOfOld = std::move(newOfOld);
    if (reportOut)
        *reportOut = std::move(report);
    return result;
}

}  // namespace unbolt::model
