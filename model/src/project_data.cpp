// The project's plain data (see project_data.h).
#include "unbolt/model/project_data.h"

#include <QUuid>

#include <algorithm>

namespace unbolt::model {

BlockingData blockingData(const gpu::BlockingModel& model)
{
    BlockingData data;
    data.epsilon = model.epsilon;
    data.contactDelta = model.contactDelta;
    data.broadResolution = model.settings.broadResolution;
    data.denseResolution = model.settings.denseResolution;
    data.coneAngle = model.settings.coneAngle;
    data.dualMidpoints = model.settings.dualMidpoints;
    data.catalog = model.settings.catalog;
    data.filter = model.settings.primitives.filter;
    data.statistics = model.statistics;
    data.store = model.store;
    data.contacts = model.contacts;
    data.overlaps = model.overlaps;
    data.geometryReports = model.geometryReports;
    return data;
}

gpu::BlockingSettings PreprocessingSettings::blockingSettings() const
{
    gpu::BlockingSettings s;
    s.epsilon = epsilon;
    s.broadResolution = broadResolution;
    s.denseResolution = denseResolution;
    s.coneAngle = coneAngle;
    s.dualMidpoints = dualMidpoints;
    s.catalog = catalog;
    s.primitives.filter = filter;
    s.contactDelta = contactDelta;
    return s;
}

PlanConstraints ProjectData::planConstraints() const
{
    PlanConstraints c;
    for (const Partition& p : partitions)
        if (p.enabled)
            c.partitions.push_back(p.parts);
    for (const DesignatedMotion& d : constraints.designated)
        if (d.enabled)
            c.designated.push_back(d);
    for (const ExcludedDirection& e : constraints.excluded)
        if (e.enabled)
            c.excluded.push_back(e);
    if (constraints.targetsEnabled)
        c.targets = constraints.targets;
    if (planning.baseEnabled)
        c.base = planning.base;
    c.dualMotions = planning.dualMotions;
    for (const auto& [parts, tools] : stepTools) {
        const bool unavailable = std::any_of(tools.uses.begin(), tools.uses.end(), [&](const ToolUse& use) {
            return std::binary_search(unavailableTools.begin(), unavailableTools.end(), use.tool);
        });
        if (unavailable)
            for (const Eigen::Vector3d& d : tools.directions)
                c.partExcluded.push_back({parts, {d, kToolExclusionTolerance, true}});
    }
    return c;
}

QString newRevision()
{
    return QUuid::createUuid().toString(QUuid::WithoutBraces);
}

bool operator==(const DesignatedMotion& a, const DesignatedMotion& b)
{
    return a.parts == b.parts && a.motion == b.motion && a.enabled == b.enabled;
}

bool operator==(const ExcludedDirection& a, const ExcludedDirection& b)
{
    return a.direction == b.direction && a.tolerance == b.tolerance && a.enabled == b.enabled;
}

bool sameAssembly(const Assembly& a, const Assembly& b)
{
    if (a.sourcePath != b.sourcePath || a.format != b.format || a.units != b.units || a.up != b.up ||
        a.warnings != b.warnings || a.instancing.fileInstances != b.instancing.fileInstances ||
        a.instancing.detectedInstances != b.instancing.detectedInstances || a.parts.size() != b.parts.size() ||
        a.geometries.size() != b.geometries.size() || a.dropped.size() != b.dropped.size() ||
        a.importErosion != b.importErosion)
        return false;
    for (std::size_t i = 0; i < a.dropped.size(); ++i)
        if (a.dropped[i].nodePath != b.dropped[i].nodePath || a.dropped[i].reason != b.dropped[i].reason)
            return false;
    for (std::size_t g = 0; g < a.geometries.size(); ++g) {
        const Geometry &x = a.geometries[g], &y = b.geometries[g];
        if (x.name != y.name || x.mesh.vertices != y.mesh.vertices || x.mesh.triangles != y.mesh.triangles ||
            x.preparation.closed != y.preparation.closed || x.preparation.shells != y.preparation.shells ||
            x.preparation.boundaryEdges != y.preparation.boundaryEdges ||
            x.preparation.nonManifoldEdges != y.preparation.nonManifoldEdges ||
            x.blockingMesh.vertices != y.blockingMesh.vertices ||
            x.blockingMesh.triangles != y.blockingMesh.triangles || x.closingVoxel != y.closingVoxel ||
            x.closingDeviation != y.closingDeviation || x.closingErosion != y.closingErosion)
            return false;
    }
    for (std::size_t p = 0; p < a.parts.size(); ++p) {
        const Part &x = a.parts[p], &y = b.parts[p];
        if (x.name != y.name || x.nodePath != y.nodePath || x.geometry != y.geometry || x.transform != y.transform ||
            x.colour != y.colour || x.visible != y.visible || x.officialStep != y.officialStep)
            return false;
    }
    return true;
}

namespace {

bool sameCounts(const gpu::PrimitiveCounts& a, const gpu::PrimitiveCounts& b)
{
    return a.faceVertex == b.faceVertex && a.vertexFace == b.vertexFace && a.edgeEdge == b.edgeEdge;
}

bool sameStatistics(const gpu::PreprocessStatistics& a, const gpu::PreprocessStatistics& b)
{
    return a.parts == b.parts && a.placedTriangles == b.placedTriangles && a.catalogEntries == b.catalogEntries &&
           a.pairs == b.pairs && a.exhaustion == b.exhaustion && a.entriesWithPrimitives == b.entriesWithPrimitives &&
           a.pairsSampled == b.pairsSampled && sameCounts(a.primitivesCandidates, b.primitivesCandidates) &&
           sameCounts(a.primitivesKept, b.primitivesKept) && a.secondsPreparation == b.secondsPreparation &&
           a.secondsCatalog == b.secondsCatalog && a.secondsContacts == b.secondsContacts &&
           a.secondsSampling == b.secondsSampling && a.secondsTotal == b.secondsTotal && a.backend == b.backend;
}

bool sameContacts(const gpu::ContactGraph& a, const gpu::ContactGraph& b)
{
    if (a.partCount != b.partCount || a.contacts.size() != b.contacts.size() || a.neighbours != b.neighbours)
        return false;
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
        const gpu::Contact &x = a.contacts[i], &y = b.contacts[i];
        if (x.a != y.a || x.b != y.b || x.distance != y.distance || x.area != y.area || x.normals != y.normals)
            return false;
    }
    return true;
}

bool sameCandidate(const std::optional<CandidateMotion>& a, const std::optional<CandidateMotion>& b)
{
    return a.has_value() == b.has_value() && (!a || (a->motion == b->motion && a->blockers == b->blockers));
}

}  // namespace

bool sameBlocking(const BlockingData& a, const BlockingData& b)
{
    if (a.epsilon != b.epsilon || a.contactDelta != b.contactDelta || a.broadResolution != b.broadResolution ||
        a.denseResolution != b.denseResolution || a.coneAngle != b.coneAngle || a.dualMidpoints != b.dualMidpoints ||
        a.catalog != b.catalog || a.filter != b.filter || !sameStatistics(a.statistics, b.statistics) ||
        !(a.store == b.store) || !sameContacts(a.contacts, b.contacts) || a.overlaps.size() != b.overlaps.size() ||
        a.geometryReports.size() != b.geometryReports.size())
        return false;
    for (std::size_t i = 0; i < a.overlaps.size(); ++i)
        if (a.overlaps[i].a != b.overlaps[i].a || a.overlaps[i].b != b.overlaps[i].b ||
            a.overlaps[i].depth != b.overlaps[i].depth)
            return false;
    for (std::size_t i = 0; i < a.geometryReports.size(); ++i) {
        const gpu::GeometryReport &x = a.geometryReports[i], &y = b.geometryReports[i];
        if (x.geometry != y.geometry || x.epsilon != y.epsilon || x.status != y.status || x.thin != y.thin ||
            x.problem != y.problem || x.simplification != y.simplification)
            return false;
    }
    return true;
}

bool samePlan(const PlanResult& a, const PlanResult& b)
{
    if (a.steps.size() != b.steps.size() || a.remaining != b.remaining || a.stuck.size() != b.stuck.size() ||
        a.addedForStability != b.addedForStability || a.notes != b.notes || a.peelRounds != b.peelRounds ||
        a.interlocking.has_value() != b.interlocking.has_value())
        return false;
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
        const PlanStep &x = a.steps[i], &y = b.steps[i];
        if (x.parts != y.parts || !(x.motion == y.motion) || x.blockers != y.blockers || x.parent != y.parent ||
            x.depth != y.depth)
            return false;
    }
    for (std::size_t i = 0; i < a.stuck.size(); ++i) {
        const StuckUnit &x = a.stuck[i], &y = b.stuck[i];
        if (x.parts != y.parts || x.blockedBy != y.blockedBy || x.reason != y.reason || x.parent != y.parent ||
            !sameCandidate(x.best, y.best))
            return false;
    }
    return !a.interlocking ||
           (a.interlocking->parts == b.interlocking->parts && a.interlocking->verified == b.interlocking->verified);
}

bool sameProject(const ProjectData& a, const ProjectData& b)
{
    if (!sameAssembly(a.assembly, b.assembly) || a.modelRevision != b.modelRevision || a.partitions != b.partitions ||
        a.constraints.designated != b.constraints.designated || a.constraints.excluded != b.constraints.excluded ||
        a.constraints.targets != b.constraints.targets ||
        a.constraints.targetsEnabled != b.constraints.targetsEnabled || !(a.preprocessing == b.preprocessing) ||
        !(a.planning == b.planning) || a.blockingRevision != b.blockingRevision ||
        a.blocking.has_value() != b.blocking.has_value() || a.sequence.has_value() != b.sequence.has_value() ||
        a.annotations != b.annotations || a.stepEdits != b.stepEdits || a.stepTools != b.stepTools ||
        a.unavailableTools != b.unavailableTools || a.stepViews != b.stepViews || !(a.stepDisplay == b.stepDisplay))
        return false;
    if (a.blocking && !sameBlocking(*a.blocking, *b.blocking))
        return false;
    return !a.sequence || samePlan(*a.sequence, *b.sequence);
}

}  // namespace unbolt::model
