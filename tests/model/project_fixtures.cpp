// Projects for the document and file tests (see project_fixtures.h).
#include "project_fixtures.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/example_assembly.h"

#include <QFile>

#include <stdexcept>

namespace unbolt::model::test {

ProjectData exampleProject(const char* kind)
{
    ProjectData data;
    data.assembly = assemblyFromExample(examples::generate(kind));
    data.modelRevision = newRevision();
    return data;
}

ProjectData preprocessed(ProjectData d, int broadResolution)
{
    d.preprocessing.broadResolution = broadResolution;
    d.preprocessing.denseResolution = 5;
    d.preprocessing.dualMidpoints = 8;
    gpu::BlockingSettings settings = d.preprocessing.blockingSettings();
    settings.backend = gpu::BackendRequest::Cpu;
    d.blocking = blockingData(gpu::preprocess(blockingScene(d.assembly), settings));
    d.blockingRevision = newRevision();
    return d;
}

const ProjectData& preprocessedContainer()
{
    static const ProjectData data = preprocessed(exampleProject("container"));
    return data;
}

ProjectData richContainer()
{
    ProjectData d = preprocessedContainer();
    const auto n = std::uint32_t(d.assembly.parts.size());
    d.assembly.parts[0].name = QStringLiteral("Gehäuse «base»");
    d.assembly.parts[1].colour = {0.1f, 0.2f, 0.3f, 0.5f};
    d.assembly.parts[n - 1].visible = false;
    d.partitions.push_back({QStringLiteral("lid group"), {1, 2}});
    Motion up = translationMotion(MotionSource::Principal, 7, Eigen::Vector3d(0, 1, 0));
    d.constraints.designated.push_back({{n - 1}, up});
    Motion path;
    path.source = MotionSource::Path;
    path.segments = {{Eigen::Vector3d(1, 0, 0), 0.25},
                     {Eigen::Vector3d(0, 0, 1), std::numeric_limits<double>::infinity()}};
    d.constraints.designated.push_back({{n - 2}, path});
    d.constraints.excluded.push_back({Eigen::Vector3d(0, -1, 0), 0.1});
    d.constraints.designated[1].enabled = false;  // switched off: saved, but not planned with
    d.constraints.targets = {n - 1};
    d.preprocessing.epsilon = 1e-4;
    d.planning.base = 0;
    d.planning.dualMotions = false;
    PlanResult plan;
    plan.steps.push_back({{n - 1}, up, {2}, -1, 0});
    plan.steps.push_back({{1, 2}, path, {}, -1, 0});
    plan.steps.push_back({{2}, up, {}, 1, 1});
    plan.remaining = {0};
    plan.stuck.push_back({{n - 2}, {0, 1}, StuckReason::Blocked, CandidateMotion{up, {0}}, -1});
    plan.interlocking = InterlockingGroup{{n - 2, 0}, true};
    plan.addedForStability = {3};
    plan.notes = {{NoteKind::Other, "a note", {}, {}},
                  {NoteKind::InseparablePairs, "", {0, 1, n - 1}, {{{0}, {n - 1}}, {{1}, {n - 1}}}}};
    plan.peelRounds = 4;
    d.sequence = plan;
    d.annotations[{n - 1}] = {QStringLiteral("Lift the lid"), QStringLiteral("Mind the hinge.\nTwo hands.")};
    d.annotations[{1, 2}] = {QString(), QStringLiteral("notes only")};
    return d;
}

QByteArray fileBytes(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw std::runtime_error("cannot read " + path.toStdString());
    return file.readAll();
}

void writeBytes(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size())
        throw std::runtime_error("cannot write " + path.toStdString());
}

}  // namespace unbolt::model::test
