// The viewport rendered offscreen against reference images: the press and the wall examples,
// a selection with hover and highlight, faded and hidden parts; and checks that the comparison
// means something (a turned camera or a recoloured part fails it) and that an unchanged second
// frame uploads nothing, also at half a million triangles.
#include "ldraw_test_models.h"
#include "view_fixtures.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/assembly_import.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/part_commands.h"
#include "unbolt/views/offscreen_view.h"
#include "unbolt/views/part_selection.h"

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>

namespace unbolt::views::test {
namespace {

const QSize kImageSize(480, 360);

class ViewportRenderTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void pressMatchesItsReference()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        const QImage image = offscreen.renderImage(kImageSize);
        QCOMPARE(image.size(), kImageSize);
        QString message;
        QVERIFY2(matchesReference(image, QStringLiteral("press-isometric"), &message), qPrintable(message));
    }

    void pressWithSelectionHoverAndHighlightMatchesItsReference()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        const auto index = [&](const char* name) {
            const auto& parts = project->assembly().parts;
            const auto found = std::find_if(parts.begin(), parts.end(),
                                            [&](const model::Part& p) { return p.name == QLatin1String(name); });
            return std::uint32_t(found - parts.begin());
        };
        QVERIFY(index("lever") < project->assembly().parts.size());
        selection.select({index("ram"), index("column")});
        selection.setHovered(index("anvil"));
        selection.highlight({index("front cover"), index("lever")});
        const QImage image = offscreen.renderImage(kImageSize);
        QString message;
        QVERIFY2(matchesReference(image, QStringLiteral("press-selection"), &message), qPrintable(message));
        saveScreenshot(offscreen.renderImage(2 * kImageSize), QStringLiteral("press-selection-large"));
    }

    void wallFadedAndHiddenInOrthographicFrontViewMatchesItsReference()
    {
        OffscreenExample example("wall");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        const auto partCount = std::uint32_t(project->assembly().parts.size());
        QVERIFY(partCount >= 4);
        offscreen.view().setProjection(Projection::Orthographic);
        offscreen.view().setStandardView(StandardView::Front);
        offscreen.view().camera().orbit(0.5, -0.3);  // a little from the side, to see depth
        offscreen.view().fade({0});
        offscreen.view().hide({partCount - 1});
        const QImage image = offscreen.renderImage(kImageSize);
        QString message;
        QVERIFY2(matchesReference(image, QStringLiteral("wall-faded-orthographic"), &message), qPrintable(message));
    }

    void aTurnedCameraFailsTheComparison()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        offscreen.view().camera().orbit(0.05, 0.0);  // about 3 degrees
        const QImage turned = offscreen.renderImage(kImageSize);
        const QImage reference(QStringLiteral(UNBOLT_VIEWS_REFERENCE_DIR "/press-isometric.png"));
        QVERIFY(!reference.isNull());
        QVERIFY(!closeEnough(compareImages(turned, reference, kChannelTolerance)));
    }

    void aRecolouredPartFailsTheComparison()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        const QImage reference(QStringLiteral(UNBOLT_VIEWS_REFERENCE_DIR "/press-isometric.png"));
        QVERIFY(!reference.isNull());
        // Through the document, as the colour picker would: the view follows Project::changed.
        const std::uint32_t largest = largestPart(project->assembly());
        project->undoStack()->push(new model::SetPartColourCommand(project.get(), {largest}, {0.9f, 0.1f, 0.1f, 1.0f}));
        const QImage recoloured = offscreen.renderImage(kImageSize);
        saveScreenshot(recoloured, QStringLiteral("press-recoloured"));
        QVERIFY(!closeEnough(compareImages(recoloured, reference, kChannelTolerance)));
        project->undoStack()->undo();
        QVERIFY(closeEnough(compareImages(offscreen.renderImage(kImageSize), reference, kChannelTolerance)));
    }

    void anUnchangedFrameUploadsNothing()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        offscreen.renderImage(kImageSize);
        QVERIFY(offscreen.view().lastFrame().uploadedBytes > 0);
        offscreen.renderImage(kImageSize);
        QCOMPARE(offscreen.view().lastFrame().uploadedBytes, std::size_t(0));
        // Parts drawn instanced: no more draw calls than geometries twice (fill and edges)
        // plus the background.
        QVERIFY(offscreen.view().lastFrame().drawCalls <= 2 * int(project->assembly().geometries.size()) + 1);
        QCOMPARE(offscreen.view().lastFrame().triangles, model::placedTriangleCount(project->assembly()));
        // Hover changes only the four state bytes of each instance.
        selection.setHovered(0);
        offscreen.renderImage(kImageSize);
        QCOMPARE(offscreen.view().lastFrame().uploadedBytes, 4 * project->assembly().parts.size());
    }

    // Three LDraw bricks (red and blue side by side, yellow on the red one), imported: their own
    // faces are shown (the closed copies serve blocking only), −Y up reads upright, studs on top,
    // the LDraw colours.
    void ldrawBricksMatchTheirReference()
    {
        if (!model::volumetricRepairAvailable())
            QSKIP("built without OpenVDB");
        QTemporaryDir dir;
        const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
        const QString path = dir.filePath(QStringLiteral("bricks.mpd"));
        model::test::writeLDraw(path,
                                QStringLiteral("0 FILE bricks.ldr\n") +
                                    model::test::ldrawReference(4, {0, 0, 0}, I, QStringLiteral("brick2x2.dat")) +
                                    model::test::ldrawReference(1, {40, 0, 0}, I, QStringLiteral("brick2x2.dat")) +
                                    model::test::ldrawReference(14, {0, -24, 0}, I, QStringLiteral("brick2x2.dat")) +
                                    QStringLiteral("0 NOFILE\n") + model::test::ldrawBrick2x2() +
                                    model::test::ldrawBoxPrimitive() + model::test::ldrawStudPrimitive());
        auto project = std::make_unique<model::Project>();
        model::ProjectData data;
        data.assembly = model::importAssembly(path);
        project->reset(std::move(data));
        PartSelection selection;
        OffscreenView offscreen(project.get(), &selection);
        QVERIFY2(offscreen.isValid(), qPrintable(offscreen.errorString()));
        const QImage image = offscreen.renderImage(kImageSize);
        QString message;
        QVERIFY2(matchesReference(image, QStringLiteral("ldraw-bricks"), &message), qPrintable(message));
    }

    void aHalfMillionTrianglesDrawInstancedWithoutUploads()
    {
        auto project = std::make_unique<model::Project>();
        model::ProjectData data;
        data.assembly = model::assemblyFromExample(examples::generate("engine", {{"cylinders", 12}}));
        project->reset(std::move(data));
        const model::Assembly& assembly = project->assembly();
        QVERIFY(model::placedTriangleCount(assembly) >= 500000);
        PartSelection selection;
        OffscreenView offscreen(project.get(), &selection);
        QVERIFY(offscreen.isValid());
        QElapsedTimer timer;
        timer.start();
        offscreen.renderImage(kImageSize);
        const qint64 firstFrame = timer.restart();
        // Turning the camera changes uniforms only: no buffer is sent again.
        offscreen.view().camera().orbit(0.1, 0.05);
        const QImage image = offscreen.renderImage(kImageSize);
        const qint64 secondFrame = timer.elapsed();
        saveScreenshot(image, QStringLiteral("engine-12"));
        const FrameStatistics& frame = offscreen.view().lastFrame();
        QCOMPARE(frame.uploadedBytes, std::size_t(0));
        QCOMPARE(frame.triangles, model::placedTriangleCount(assembly));
        QVERIFY(frame.drawCalls <= 2 * int(assembly.geometries.size()) + 1);
        qInfo("%zu parts, %zu triangles in %d draw calls; first frame (with uploads) %lld ms, next %lld ms "
              "(software rendering)",
              assembly.parts.size(), frame.triangles, frame.drawCalls, firstFrame, secondFrame);
    }

private:
    static std::uint32_t largestPart(const model::Assembly& assembly)
    {
        std::uint32_t best = 0;
        double bestSize = -1;
        for (std::uint32_t i = 0; i < assembly.parts.size(); ++i) {
            const double size = model::worldBoundingBox(assembly, assembly.parts[i]).diagonal();
            if (size > bestSize) {
                bestSize = size;
                best = i;
            }
        }
        return best;
    }
};

}  // namespace

std::unique_ptr<QObject> makeViewportRenderTest()
{
    return std::make_unique<ViewportRenderTest>();
}

}  // namespace unbolt::views::test

#include "viewport_render_test.moc"
