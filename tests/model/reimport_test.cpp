// Re-importing a revised model (reimport.h): a generated valve with one part moved, one
// reshaped and one removed keeps the notes and constraints of the unchanged parts, says what
// changed and what it could not keep, and is one undo step.
#include "project_fixtures.h"

#include "unbolt/model/document_commands.h"
#include "unbolt/model/project.h"
#include "unbolt/model/reimport.h"

#include <gtest/gtest.h>

namespace unbolt::model {
namespace {

std::uint32_t named(const Assembly& assembly, const QString& name)
{
    for (std::uint32_t p = 0; p < assembly.parts.size(); ++p)
        if (assembly.parts[p].name == name)
            return p;
    ADD_FAILURE() << "no part " << name.toStdString();
    return 0;
}

struct Revision {
    ProjectData project;  // the valve with the author's work on it
    Assembly revised;     // the valve file, revised
    QString moved, reshaped, removed;
    std::vector<QString> kept;  // names of parts with notes or constraints that should survive
};

Revision revision()
{
    Revision r;
    ProjectData& d = r.project;
    d = test::exampleProject("valve");
    const Assembly& a = d.assembly;
    const auto n = std::uint32_t(a.parts.size());
    // Pick parts by position: the last three change, three others carry the author's work.
    r.removed = a.parts[n - 1].name;
    r.moved = a.parts[n - 2].name;
    r.reshaped = a.parts[n - 3].name;
    r.kept = {a.parts[1].name, a.parts[2].name, a.parts[3].name};
    d.partitions.push_back({QStringLiteral("kept pair"), {1, 2}});
    d.partitions.push_back({QStringLiteral("lost pair"), {3, n - 1}});
    d.constraints.designated.push_back(
        {{3}, translationMotion(MotionSource::Principal, 4, Eigen::Vector3d(0, 0, 1)), true});
    d.constraints.designated.push_back(
        {{n - 1}, translationMotion(MotionSource::Principal, 4, Eigen::Vector3d(0, 0, 1)), true});
    d.constraints.excluded.push_back({Eigen::Vector3d(0, -1, 0), 0.1});
    d.constraints.targets = {2, n - 1};
    d.planning.base = 0;
    d.annotations[{1, 2}] = {QStringLiteral("Lift the pair"), QStringLiteral("Gently.")};
    d.annotations[{3}] = {QStringLiteral("Third"), QString()};
    d.annotations[{n - 1}] = {QStringLiteral("Gone"), QString()};
    d.stepEdits.steps = {{{3}, {1, 2}}, {{n - 1}}};
    d.stepTools[{3}] = {{{StepTool::HexKey, QStringLiteral("4 mm")}}, {Eigen::Vector3d::UnitZ()}};
    d.assembly.parts[1].colour = {1.0f, 0.0f, 0.0f, 1.0f};

    // The revision: the parts in another order (the last first), one moved, one with a new
    // geometry, one gone.
    Assembly& v = r.revised;
    v = test::exampleProject("valve").assembly;
    v.parts[n - 2].transform.translation += Eigen::Vector3d(0.01, 0, 0);
    Geometry reshaped = v.geometries[std::size_t(v.parts[n - 3].geometry)];
    for (Eigen::Vector3d& x : reshaped.mesh.vertices)
        x *= 1.1;
    v.geometries.push_back(std::move(reshaped));
    v.parts[n - 3].geometry = int(v.geometries.size() - 1);
    v.parts.pop_back();
    std::rotate(v.parts.begin(), v.parts.end() - 1, v.parts.end());
    return r;
}

TEST(Reimport, KeepsWhatTheUnchangedPartsCarryAndReportsTheRest)
{
    const Revision r = revision();
    ReimportReport report;
    const ProjectData d = reimported(r.project, r.revised, &report);
    const Assembly& v = d.assembly;
    EXPECT_EQ(report.removed, QStringList{r.removed});
    EXPECT_EQ(report.moved, QStringList{r.moved});
    EXPECT_EQ(report.geometryChanged, QStringList{r.reshaped});
    EXPECT_TRUE(report.added.isEmpty());
    EXPECT_TRUE(report.renamed.isEmpty());
    EXPECT_EQ(std::size_t(report.unchanged.size()), r.project.assembly.parts.size() - 3);
    EXPECT_TRUE(report.changed());
    // Indices follow the names.
    ASSERT_EQ(report.newIndexOfOld.size(), r.project.assembly.parts.size());
    EXPECT_FALSE(report.newIndexOfOld.back());
    for (std::uint32_t p = 0; p + 1 < r.project.assembly.parts.size(); ++p) {
        ASSERT_TRUE(report.newIndexOfOld[p]);
        EXPECT_EQ(v.parts[*report.newIndexOfOld[p]].name, r.project.assembly.parts[p].name);
    }
    const std::uint32_t a = named(v, r.kept[0]), b = named(v, r.kept[1]), c = named(v, r.kept[2]);
    StepKey pair{a, b};
    std::sort(pair.begin(), pair.end());
    // Notes, constraints, tools and the arrangement of the unchanged parts, renumbered.
    ASSERT_EQ(d.annotations.size(), 2u);
    EXPECT_EQ(d.annotations.at(pair).title, QStringLiteral("Lift the pair"));
    EXPECT_EQ(d.annotations.at(pair).notes, QStringLiteral("Gently."));
    EXPECT_EQ(d.annotations.at({c}).title, QStringLiteral("Third"));
    ASSERT_EQ(d.partitions.size(), 1u);
    EXPECT_EQ(d.partitions[0].name, QStringLiteral("kept pair"));
    EXPECT_EQ(d.partitions[0].parts, pair);
    ASSERT_EQ(d.constraints.designated.size(), 1u);
    EXPECT_EQ(d.constraints.designated[0].parts, std::vector<std::uint32_t>{c});
    EXPECT_EQ(d.constraints.designated[0].motion, r.project.constraints.designated[0].motion);
    EXPECT_EQ(d.constraints.excluded.size(), 1u);
    EXPECT_EQ(d.constraints.targets, std::vector<std::uint32_t>{b});
    ASSERT_TRUE(d.planning.base);
    EXPECT_EQ(v.parts[*d.planning.base].name, r.project.assembly.parts[0].name);
    EXPECT_EQ(d.stepTools.count({c}), 1u);
    ASSERT_EQ(d.stepEdits.steps.size(), 1u);
    EXPECT_EQ(d.stepEdits.steps[0], (std::vector<StepKey>{{c}, pair}));
    EXPECT_EQ(v.parts[a].colour, (std::array<float, 4>{1.0f, 0.0f, 0.0f, 1.0f}));
    // What went with the removed part is reported.
    EXPECT_EQ(report.notKept.size(), 4);  // the partition, the motion, the target, the notes
    const QString summary = report.summary();
    EXPECT_TRUE(summary.contains(r.removed));
    EXPECT_TRUE(summary.contains(QStringLiteral("lost pair")));
    // Blocking data and sequence belong to the old geometry.
    EXPECT_FALSE(d.blocking);
    EXPECT_FALSE(d.sequence);
    EXPECT_NE(d.modelRevision, r.project.modelRevision);
}

TEST(Reimport, TheSameFileChangesNothing)
{
    const ProjectData d = test::exampleProject("press");
    ReimportReport report;
    const ProjectData again = reimported(d, test::exampleProject("press").assembly, &report);
    EXPECT_FALSE(report.changed());
    EXPECT_TRUE(report.notKept.isEmpty());
    EXPECT_TRUE(sameAssembly(again.assembly, d.assembly));
}

TEST(Reimport, IsOneUndoStep)
{
    const Revision r = revision();
    Project project;
    project.reset(r.project);
    project.undoStack()->push(new ReimportModelCommand(&project, reimported(r.project, r.revised)));
    EXPECT_EQ(project.assembly().parts.size(), r.project.assembly.parts.size() - 1);
    project.undoStack()->undo();
    EXPECT_TRUE(sameProject(project.data(), r.project));
    project.undoStack()->redo();
    EXPECT_EQ(project.assembly().parts.size(), r.project.assembly.parts.size() - 1);
}

}  // namespace
}  // namespace unbolt::model
