// The web manual's folder: its files are there, its data scripts hold JSON with one step per
// presented step in both orders (assembly the reverse of disassembly), the model is a GLB with
// every part tagged by its index, and the author's titles, notes and tools (with their icons)
// reach the page. The page
// itself is driven in a browser by tests/web.
#include "project_fixtures.h"

#include "unbolt/model/planning_context.h"
#include "unbolt/model/step_authoring.h"
#include "unbolt/model/step_presentation.h"
#include "unbolt/model/web_manual.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <algorithm>

namespace unbolt::model {
namespace {

ProjectData plannedContainer()
{
    ProjectData d = test::preprocessedContainer();
    const PlanningContext context(d.assembly, *d.blocking);
    d.sequence = context.planner().plan(d.planConstraints());
    return d;
}

// The JSON a data script ("window.NAME = JSON;") assigns.
QJsonDocument scriptJson(const QString& path, const char* name)
{
    QByteArray text = test::fileBytes(path).trimmed();
    const QByteArray prefix = QByteArray("window.") + name + " = ";
    EXPECT_TRUE(text.startsWith(prefix)) << path.toStdString();
    EXPECT_TRUE(text.endsWith(';')) << path.toStdString();
    text = text.mid(prefix.size(), text.size() - prefix.size() - 1);
    text.replace("<\\/", "</");
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(text, &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << error.errorString().toStdString();
    return document;
}

std::vector<QJsonArray> stepParts(const QJsonObject& data, const char* order)
{
    std::vector<QJsonArray> parts;
    for (const QJsonValue& step : data[QLatin1String("orders")][QLatin1String(order)][QLatin1String("steps")].toArray())
        parts.push_back(step[QLatin1String("parts")].toArray());
    return parts;
}

TEST(WebManual, DataHasEveryPresentedStepInBothOrders)
{
    ProjectData d = plannedContainer();
    const AuthoredSequence authored = authoredSequence(d);
    const StepPresentation presentation(d.assembly, authored.plan, PresentationOrder::Disassembly);
    ASSERT_GT(presentation.size(), 1u);
    const StepKey firstKey = stepSheets(d, authored).front().parts;
    d.annotations[firstKey].title = QStringLiteral("Lift the <lid>");
    d.annotations[firstKey].notes = QStringLiteral("Mind the hinge.");
    d.stepTools[firstKey] = {{{StepTool::HexKey, QStringLiteral("4 mm")}}, {}};
    d.stepViews[firstKey].callouts.push_back({firstKey.front(), QStringLiteral("Grip here"), 0.2, -0.1});
    StepCamera camera;
    camera.pivot = {0.1, 0.2, 0.3};
    camera.back = Eigen::Vector3d(1, 1, 1).normalized();
    camera.distance = 2.5;
    camera.fieldOfView = M_PI / 6;
    d.stepViews[firstKey].camera = camera;

    const QJsonObject data = webManualData(d, {QStringLiteral("Container"), QStringLiteral("en")});
    EXPECT_EQ(data[QLatin1String("format")].toString(), QStringLiteral("unbolt-web-manual"));
    EXPECT_EQ(data[QLatin1String("partCount")].toInt(), int(d.assembly.parts.size()));
    const std::vector<QJsonArray> disassembly = stepParts(data, "disassembly");
    std::vector<QJsonArray> assembly = stepParts(data, "assembly");
    ASSERT_EQ(disassembly.size(), presentation.size());
    std::reverse(assembly.begin(), assembly.end());
    EXPECT_EQ(assembly, disassembly);

    const QJsonObject first =
        data[QLatin1String("orders")][QLatin1String("disassembly")][QLatin1String("steps")][0].toObject();
    EXPECT_EQ(first[QLatin1String("title")].toString(), QStringLiteral("Lift the <lid>"));
    EXPECT_EQ(first[QLatin1String("notes")].toString(), QStringLiteral("Mind the hinge."));
    EXPECT_EQ(first[QLatin1String("number")].toInt(), 1);
    const QJsonArray tools = first[QLatin1String("tools")].toArray();
    ASSERT_EQ(tools.size(), 1);
    EXPECT_EQ(tools[0][QLatin1String("id")].toString(), QStringLiteral("hex_key"));
    EXPECT_EQ(tools[0][QLatin1String("label")].toString(), QStringLiteral("Hex key 4 mm"));
    // The author's callout, anchored at the centre of its part's bounds as on the pages.
    const QJsonArray callouts = first[QLatin1String("callouts")].toArray();
    ASSERT_EQ(callouts.size(), 1);
    EXPECT_EQ(callouts[0][QLatin1String("text")].toString(), QStringLiteral("Grip here"));
    EXPECT_EQ(callouts[0][QLatin1String("part")].toInt(), int(firstKey.front()));
    const gpu::BoundingBox box = worldBoundingBox(d.assembly, d.assembly.parts[firstKey.front()]);
    const QJsonArray anchor = callouts[0][QLatin1String("anchor")].toArray();
    ASSERT_EQ(anchor.size(), 3);
    for (int k = 0; k < 3; ++k)
        EXPECT_DOUBLE_EQ(anchor[k].toDouble(), 0.5 * (box.min[k] + box.max[k]));
    EXPECT_EQ(callouts[0][QLatin1String("offset")].toArray(), (QJsonArray{0.2, -0.1}));
    EXPECT_TRUE(data[QLatin1String("orders")][QLatin1String("disassembly")][QLatin1String("steps")][1]
                    [QLatin1String("callouts")]
                        .toArray()
                        .isEmpty());
    // Its saved camera (degrees for the page's three.js camera); other steps have none.
    const QJsonObject view = first[QLatin1String("camera")].toObject();
    EXPECT_EQ(view[QLatin1String("pivot")].toArray(), (QJsonArray{0.1, 0.2, 0.3}));
    EXPECT_DOUBLE_EQ(view[QLatin1String("distance")].toDouble(), 2.5);
    EXPECT_NEAR(view[QLatin1String("fov")].toDouble(), 30.0, 1e-12);
    EXPECT_TRUE(
        data[QLatin1String("orders")][QLatin1String("disassembly")][QLatin1String("steps")][1][QLatin1String("camera")]
            .isNull());
    EXPECT_FALSE(first[QLatin1String("partsList")].toArray().isEmpty());
    EXPECT_GE(first[QLatin1String("path")].toArray().size(), 2);
    // Every part is present at the first step of a disassembly.
    const QString mask = first[QLatin1String("present")].toString();
    EXPECT_EQ(mask.size(), qsizetype((d.assembly.parts.size() + 3) / 4));
}

TEST(WebManual, FolderHoldsPageScriptsModelAndSequence)
{
    ProjectData d = plannedContainer();
    d.stepTools[authoredSequence(d).steps.front().key] = {{{StepTool::Screwdriver, QString()}}, {}};
    QTemporaryDir dir;
    const QString folder = dir.filePath(QStringLiteral("manual"));
    if (!webManualAvailable()) {
        EXPECT_THROW(writeWebManual(d, folder, {}), WebManualError);
        GTEST_SKIP() << "built without three.js (resources/web/node_modules)";
    }
    writeWebManual(d, folder, {QStringLiteral("Box & lid"), QStringLiteral("en")});
    for (const char* name : {"index.html", "unbolt-manual.js", "unbolt-manual.css", "manual-data.js", "model-data.js",
                             "model.glb", "sequence.json", "three-LICENSE.txt", "tools/screwdriver.svg"})
        EXPECT_TRUE(QFile::exists(folder + QLatin1Char('/') + QLatin1String(name))) << name;

    const QByteArray page = test::fileBytes(folder + QStringLiteral("/index.html"));
    EXPECT_TRUE(page.contains("<title>Box &amp; lid</title>"));
    EXPECT_FALSE(page.contains("type=\"module\""));  // file:// refuses module scripts

    const QJsonObject data = scriptJson(folder + QStringLiteral("/manual-data.js"), "unboltManualData").object();
    EXPECT_EQ(stepParts(data, "disassembly").size(),
              StepPresentation(d.assembly, authoredSequence(d).plan, PresentationOrder::Disassembly).size());
    const QByteArray glb = test::fileBytes(folder + QStringLiteral("/model.glb"));
    const QByteArray modelScript = test::fileBytes(folder + QStringLiteral("/model-data.js"));
    const qsizetype open = modelScript.indexOf('"'), close = modelScript.lastIndexOf('"');
    ASSERT_LT(open, close);
    EXPECT_EQ(QByteArray::fromBase64(modelScript.mid(open + 1, close - open - 1)), glb);
    EXPECT_TRUE(glb.startsWith("glTF"));
    EXPECT_TRUE(glb.contains("\"unboltPart\":" + QByteArray::number(qint64(d.assembly.parts.size() - 1))));

    const QJsonDocument sequence = QJsonDocument::fromJson(test::fileBytes(folder + QStringLiteral("/sequence.json")));
    EXPECT_EQ(sequence[QLatin1String("format")].toString(), QStringLiteral("unbolt-sequence"));
}

}  // namespace
}  // namespace unbolt::model
