// LDraw bricks through the whole pipeline (issue 18): imported from a file the test writes,
// closed by the importer, eroded and sampled by the engine, and checked with the exact oracle:
// a brick may slide along the side it shares with its neighbour, a brick locked on studs comes
// out only upward, and the planned sequence passes the validator.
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

// A (0) and C (1) side by side on the same level, touching on the plane x = 20; B (2) on top
// of A, its hollow underside over A's studs. Official steps: A and C, then B.
model::Assembly bricks(QTemporaryDir& dir)
{
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    QString text = QStringLiteral("0 FILE bricks.ldr\n0 Bricks\n0 !LDRAW_ORG Model\n");
    text += ldrawReference(4, {0, 0, 0}, I, QStringLiteral("brick2x2.dat"));
    text += ldrawReference(1, {40, 0, 0}, I, QStringLiteral("brick2x2.dat"));
    text += QStringLiteral("0 STEP\n");
    text += ldrawReference(14, {0, -24, 0}, I, QStringLiteral("brick2x2.dat"));
    text += QStringLiteral("0 STEP\n0 NOFILE\n");
    text += model::test::ldrawBrick2x2() + model::test::ldrawBoxPrimitive() + model::test::ldrawStudPrimitive();
    const QString path = dir.filePath(QStringLiteral("bricks.mpd"));
    model::test::writeLDraw(path, text);
    return model::importAssembly(path);
}

class LDrawBricks : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        if (!model::volumetricRepairAvailable())
            return;
        QTemporaryDir dir;
        s_assembly = new model::Assembly(bricks(dir));
        s_planned = planScene(model::blockingScene(*s_assembly), s_assembly->up).release();
        s_solids = new std::vector<oracle::OracleSolid>(oracle::placedSolids(s_planned->scene, s_planned->model));
    }
    static void TearDownTestSuite()
    {
        delete s_solids;
        delete s_planned;
        delete s_assembly;
    }
    void SetUp() override
    {
        if (!model::volumetricRepairAvailable())
            GTEST_SKIP() << "built without OpenVDB: LDraw parts stay open";
    }
    static bool isFree(std::uint32_t moving, std::uint32_t fixed, const Eigen::Vector3d& d)
    {
        return !oracle::translationCollision((*s_solids)[moving], (*s_solids)[fixed], d.normalized());
    }

    static model::Assembly* s_assembly;
    static PlannedExample* s_planned;
    static std::vector<oracle::OracleSolid>* s_solids;
};

model::Assembly* LDrawBricks::s_assembly = nullptr;
PlannedExample* LDrawBricks::s_planned = nullptr;
std::vector<oracle::OracleSolid>* LDrawBricks::s_solids = nullptr;

constexpr std::uint32_t A = 0, C = 1, B = 2;
const Eigen::Vector3d up(0, -1, 0);

TEST_F(LDrawBricks, TheImportedBricksAreClosedAndEroded)
{
    ASSERT_EQ(s_assembly->parts.size(), 3u);
    ASSERT_EQ(s_assembly->geometries.size(), 1u);
    EXPECT_TRUE(s_assembly->geometries[0].preparation.closed);
    for (const gpu::PreparedGeometry& g : s_planned->model.geometries)
        EXPECT_EQ(g.erosion.status, gpu::ErosionStatus::Eroded) << g.erosion.problem;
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

}  // namespace
}  // namespace unbolt::planner_tests
