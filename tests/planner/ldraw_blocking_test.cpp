// LDraw bricks through the whole pipeline (issue 18): imported from a file the test writes,
// closed for blocking by the importer (eroded there, not again by the engine, and simplified
// inward), sampled by the engine, and checked with the exact oracle: a brick may slide along
// the side it shares with its neighbour, a brick locked on studs comes out only upward, a cap
// pressed on a stud does not overlap it and comes off only upward, and the planned sequence
// passes the validator.
#include "agreement.h"
#include "ldraw_test_models.h"
#include "planned_example.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/official_order.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>

namespace unbolt::planner_tests {
namespace {

using model::test::ldrawReference;

const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();

// A model file written, imported with its parts closed, preprocessed and planned, with the
// oracle's solids of the parts as the engine eroded them.
struct ImportedLDraw {
    model::Assembly assembly;
    std::unique_ptr<PlannedExample> planned;
    std::vector<oracle::OracleSolid> solids;

    explicit ImportedLDraw(const QString& text)
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("model.mpd"));
        model::test::writeLDraw(path, text);
        assembly = model::importAssembly(path);
        planned =
            planScene(model::blockingScene(assembly), assembly.up, model::blockingSettings(assembly, coarseSettings()));
        solids = oracle::placedSolids(planned->scene, planned->model);
    }
    bool isFree(std::uint32_t moving, std::uint32_t fixed, const Eigen::Vector3d& d) const
    {
        return !oracle::translationCollision(solids[moving], solids[fixed], d.normalized());
    }
};

// A (0) and C (1) side by side on the same level, touching on the plane x = 20; B (2) on top
// of A, its hollow underside over A's studs. Official steps: A and C, then B.
QString bricks()
{
    QString text = QStringLiteral("0 FILE bricks.ldr\n0 Bricks\n0 !LDRAW_ORG Model\n");
    text += ldrawReference(4, {0, 0, 0}, I, QStringLiteral("brick2x2.dat"));
    text += ldrawReference(1, {40, 0, 0}, I, QStringLiteral("brick2x2.dat"));
    text += QStringLiteral("0 STEP\n");
    text += ldrawReference(14, {0, -24, 0}, I, QStringLiteral("brick2x2.dat"));
    text += QStringLiteral("0 STEP\n0 NOFILE\n");
    return text + model::test::ldrawBrick2x2() + model::test::ldrawBoxPrimitive() + model::test::ldrawStudPrimitive();
}

class LDrawBricks : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        if (model::volumetricRepairAvailable())
            s_bricks = new ImportedLDraw(bricks());
    }
    static void TearDownTestSuite() { delete s_bricks; }
    void SetUp() override
    {
        if (!model::volumetricRepairAvailable())
            GTEST_SKIP() << "built without OpenVDB: LDraw parts stay open";
        s_assembly = &s_bricks->assembly;
        s_planned = s_bricks->planned.get();
    }
    static bool isFree(std::uint32_t moving, std::uint32_t fixed, const Eigen::Vector3d& d)
    {
        return s_bricks->isFree(moving, fixed, d);
    }

    static ImportedLDraw* s_bricks;
    static const model::Assembly* s_assembly;
    static const PlannedExample* s_planned;
};

ImportedLDraw* LDrawBricks::s_bricks = nullptr;
const model::Assembly* LDrawBricks::s_assembly = nullptr;
const PlannedExample* LDrawBricks::s_planned = nullptr;

constexpr std::uint32_t A = 0, C = 1, B = 2;
const Eigen::Vector3d up(0, -1, 0);

TEST_F(LDrawBricks, TheImportedBricksAreClosedAndEroded)
{
    ASSERT_EQ(s_assembly->parts.size(), 3u);
    ASSERT_EQ(s_assembly->geometries.size(), 1u);
    const model::Geometry& brick = s_assembly->geometries[0];
    EXPECT_FALSE(brick.preparation.closed && brick.preparation.shells == 1) << "shown: the faces of the part file";
    EXPECT_TRUE(gpu::isClosedManifold(model::blockingMesh(brick))) << "blocking: the closed copy";
    EXPECT_LT(model::blockingMesh(brick).triangles.size(), 1500u) << "simplified inward (8,280 triangles before)";
    // Eroded once, by the closing's erosion in the volume (more than the engine's ε), not again
    // by the engine, whose per-vertex offset folds on remeshed surfaces.
    EXPECT_GT(brick.closingErosion, s_planned->model.epsilon);
    for (const gpu::GeometryReport& g : s_planned->model.geometryReports) {
        EXPECT_EQ(g.status, gpu::ErosionStatus::Eroded) << g.problem;
        EXPECT_DOUBLE_EQ(g.epsilon, brick.closingErosion);
    }
    EXPECT_EQ(s_planned->model.geometries[0].mesh.vertices, brick.blockingMesh.vertices) << "not eroded again";
    EXPECT_TRUE(s_planned->model.overlaps.empty()) << "touching bricks must not overlap after erosion";
}

TEST_F(LDrawBricks, SlidingAlongTheSharedSideIsFree)
{
    for (const Eigen::Vector3d& d :
         {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1), up, Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 0)})
        EXPECT_TRUE(isFree(C, A, d)) << "C along " << d.transpose();
    EXPECT_FALSE(isFree(C, A, Eigen::Vector3d(-1, 0, 0))) << "C moves into A";
    EXPECT_FALSE(isFree(C, A, Eigen::Vector3d(-1, 0, 0.3)));
}

TEST_F(LDrawBricks, AStudLockedBrickComesOutOnlyUpward)
{
    EXPECT_TRUE(isFree(B, A, up));
    EXPECT_TRUE(isFree(B, A, Eigen::Vector3d(0.05, -1, 0))) << "the cavity leaves a little play";
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, 1),
                                     Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, 1),
                                     Eigen::Vector3d(1, -0.2, 0), Eigen::Vector3d(0, -0.3, -1)})
        EXPECT_FALSE(isFree(B, A, d)) << "B along " << d.transpose();
}

TEST_F(LDrawBricks, ThePlanLiftsTheLockedBrickUpAndPassesTheValidator)
{
    const model::PlanResult result = s_planned->plan();
    ASSERT_EQ(result.steps.size(), 2u) << describe(result);
    EXPECT_EQ(result.remaining, std::vector<std::uint32_t>{A}) << describe(result);
    for (const model::PlanStep& step : result.steps) {
        ASSERT_EQ(step.parts.size(), 1u) << describe(result);
        if (step.parts[0] == B) {
            EXPECT_GT(step.motion.segments.front().direction.dot(up), 0.95) << describe(result);
        }
    }
    const ValidationReport report = s_planned->validator->validate(result);
    EXPECT_TRUE(report.ok()) << report.summary() << describe(result);
    // A before B agrees with the official steps; C and B are either way round.
    const std::optional<model::OfficialOrderAgreement> order = model::compareWithOfficialOrder(*s_assembly, result);
    ASSERT_TRUE(order);
    EXPECT_EQ(order->steps, 2u);
    EXPECT_EQ(order->pairs(), 2u);
    EXPECT_GE(order->agreeing, 1u);
}

TEST_F(LDrawBricks, TouchingRepairedBricksStayInContact)
{
    // The closing erodes each brick by its closingErosion, so A and C are twice that apart; the
    // pair's contact tolerance allows for it, and the stability check finds B resting on A.
    const double erosion = s_assembly->geometries[0].closingErosion;
    ASSERT_GT(erosion, 0);
    EXPECT_LT(s_planned->model.contactDelta, 2 * erosion) << "the tolerance is widened per pair, not for all";
    EXPECT_GE(gpu::pairDelta(s_planned->scene, {s_planned->model.contactDelta}, A, C), 2 * erosion);
    auto touching = [&](std::uint32_t a, std::uint32_t b) {
        for (const gpu::Contact& c : s_planned->model.contacts.contacts)
            if ((c.a == a && c.b == b) || (c.a == b && c.b == a))
                return true;
        return false;
    };
    EXPECT_TRUE(touching(A, C));
    EXPECT_TRUE(touching(A, B));
}

// A cap (1) pressed on the stud of a knob (0), as a minifigure's cap on its head: both parts
// are open and closed by the volumetric repair, stud and socket of equal radius, off the voxel
// grid. Official steps: the knob, then the cap.
QString capOnKnob()
{
    const Eigen::Vector2d stud(1.3, 0.7);
    QString text = QStringLiteral("0 FILE head.ldr\n0 Cap on head\n0 !LDRAW_ORG Model\n");
    text += ldrawReference(14, {0, 0, 0}, I, QStringLiteral("knob.dat"));
    text += QStringLiteral("0 STEP\n");
    text += ldrawReference(4, {0, 0, 0}, I, QStringLiteral("cap.dat"));
    text += QStringLiteral("0 STEP\n0 NOFILE\n");
    return text + model::test::ldrawKnob(stud) + model::test::ldrawCap(stud) + model::test::ldrawBoxPrimitive() +
           model::test::ldrawStudPrimitive();
}

class LDrawPressFit : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        if (model::volumetricRepairAvailable())
            s_fit = new ImportedLDraw(capOnKnob());
    }
    static void TearDownTestSuite() { delete s_fit; }
    void SetUp() override
    {
        if (!model::volumetricRepairAvailable())
            GTEST_SKIP() << "built without OpenVDB: LDraw parts stay open";
    }

    static ImportedLDraw* s_fit;
};

ImportedLDraw* LDrawPressFit::s_fit = nullptr;

constexpr std::uint32_t knob = 0, cap = 1;

TEST_F(LDrawPressFit, BothPartsAreRepairedAndDoNotOverlap)
{
    ASSERT_EQ(s_fit->assembly.parts.size(), 2u);
    ASSERT_EQ(s_fit->assembly.geometries.size(), 2u);
    EXPECT_TRUE(s_fit->assembly.warnings.join(QLatin1Char('\n')).contains(QStringLiteral("2 open part(s) closed")))
        << s_fit->assembly.warnings.join(QLatin1Char('\n')).toStdString();
    for (const model::Geometry& g : s_fit->assembly.geometries) {
        const gpu::MeshPreparationReport copy = gpu::prepareMesh(model::blockingMesh(g)).report;
        EXPECT_TRUE(copy.closed) << g.name.toStdString();
        EXPECT_EQ(copy.shells, 1u) << g.name.toStdString();
    }
    EXPECT_TRUE(s_fit->planned->model.overlaps.empty()) << "the stud's base must not fill the socket's mouth";
    EXPECT_FALSE(s_fit->planned->model.contacts.contacts.empty()) << "the cap rests on the knob";
}

TEST_F(LDrawPressFit, TheCapComesOffOnlyUpward)
{
    EXPECT_TRUE(s_fit->isFree(cap, knob, up));
    for (const Eigen::Vector3d& d : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, 1),
                                     Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 0, -1),
                                     Eigen::Vector3d(1, -0.2, 0), Eigen::Vector3d(0, -0.3, 1)})
        EXPECT_FALSE(s_fit->isFree(cap, knob, d)) << "cap along " << d.transpose();
}

TEST_F(LDrawPressFit, ThePlanLiftsTheCapOffAndPassesTheValidator)
{
    const model::PlanResult result = s_fit->planned->plan();
    ASSERT_EQ(result.steps.size(), 1u) << describe(result);
    ASSERT_EQ(result.steps[0].parts, std::vector<std::uint32_t>{cap}) << describe(result);
    EXPECT_GT(result.steps[0].motion.segments.front().direction.dot(up), 0.95) << describe(result);
    EXPECT_TRUE(result.stuck.empty()) << describe(result);
    const ValidationReport report = s_fit->planned->validator->validate(result);
    EXPECT_TRUE(report.ok()) << report.summary() << describe(result);
}

}  // namespace
}  // namespace unbolt::planner_tests
