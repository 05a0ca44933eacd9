// The sequence views on the planned press and valve: each view's picture rendered offscreen
// against a reference (exploded, fast-forward, action diagram in both orders, progressive
// animation with the close-up of a small part, the timeline's thumbnails); the timeline makes one
// thumbnail per step; assembly order reverses the steps and the arrows; and the views, the
// timeline and the steps panel follow one current step.
#include "view_fixtures.h"

#include "unbolt/views/action_diagram_panel.h"
#include "unbolt/views/current_step.h"
#include "unbolt/views/exploded_view_panel.h"
#include "unbolt/views/fast_forward_panel.h"
#include "unbolt/views/progressive_animation_panel.h"
#include "unbolt/views/sequence_picture.h"
#include "unbolt/views/steps_panel.h"
#include "unbolt/views/timeline_panel.h"

#include <QApplication>
#include <QComboBox>
#include <QListWidget>
#include <QPainter>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QToolButton>

namespace unbolt::views::test {
namespace {

const QSize kImageSize(480, 360);
constexpr std::size_t kDiagramSteps = 3;

QImage render(SequenceRenderer& renderer, const SequencePicture& picture, const gpu::BoundingBox& frame)
{
    renderer.view().resize(kImageSize);
    renderer.frame(frame.isEmpty() ? picture.bounds : frame);
    return renderer.render(picture, kImageSize);
}

// The first step that moves a small unit, else the first step.
std::size_t smallStep(const model::StepPresentation& presentation)
{
    for (std::size_t i = 0; i < presentation.size(); ++i)
        if (presentation.step(i).small)
            return i;
    return 0;
}

// Thumbnails side by side, as the timeline shows them.
QImage strip(const TimelinePanel& timeline, std::size_t count)
{
    const QSize size = TimelinePanel::kThumbnailSize;
    QImage image(int(count) * (size.width() + 4), size.height(), QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    for (std::size_t i = 0; i < count; ++i)
        painter.drawImage(int(i) * (size.width() + 4), 0, timeline.thumbnail(i));
    return image;
}

class SequenceViewsTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void viewsMatchTheirReferences_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::newRow("press") << QStringLiteral("press");
        QTest::newRow("valve") << QStringLiteral("valve");
    }

    void viewsMatchTheirReferences()
    {
        QFETCH(QString, kind);
        auto project = plannedExampleProject(kind.toStdString());
        const model::Assembly& assembly = project->assembly();
        QVERIFY(project->data().sequence);
        const model::StepPresentation presentation(assembly, *project->data().sequence,
                                                   model::PresentationOrder::Disassembly);
        QVERIFY(presentation.size() >= kDiagramSteps);
        SequenceRenderer renderer(project.get());
        QVERIFY2(renderer.isValid(), qPrintable(renderer.offscreen().errorString()));

        const auto check = [&](const QImage& image, const QString& view) {
            QString message;
            return matchesReference(image, kind + QLatin1Char('-') + view, &message) ? QString() : message;
        };
        QString failed;
        failed += check(render(renderer, explodedPicture(assembly, presentation, 1.0), {}), QStringLiteral("exploded"));
        const double middle = 0.5 * double(presentation.size()) + 0.4;
        failed += check(
            render(renderer, fastForwardPicture(assembly, presentation, middle), model::worldBoundingBox(assembly)),
            QStringLiteral("fast-forward"));
        const SequencePicture diagram = actionDiagramPicture(assembly, presentation, 0, kDiagramSteps);
        QCOMPARE(diagram.guides.size(), kDiagramSteps);
        QVERIFY(!diagram.faded.empty());
        failed += check(render(renderer, diagram, {}), QStringLiteral("action-diagram"));
        const std::size_t small = smallStep(presentation);
        const SequencePicture progressive = progressivePicture(assembly, presentation, small, 0.6);
        gpu::BoundingBox motion = progressivePicture(assembly, presentation, small, 0.0).bounds;
        motion.extend(progressivePicture(assembly, presentation, small, 1.0).bounds);
        failed += check(render(renderer, progressive, motion), QStringLiteral("progressive"));
        saveScreenshot(renderer.render(progressive, 2 * kImageSize), kind + QStringLiteral("-progressive-large"));

        const model::StepPresentation assemblyOrder(assembly, *project->data().sequence,
                                                    model::PresentationOrder::Assembly);
        failed += check(render(renderer, actionDiagramPicture(assembly, assemblyOrder, 0, kDiagramSteps), {}),
                        QStringLiteral("assembly-diagram"));
        QVERIFY2(failed.isEmpty(), qPrintable(failed));
    }

    void smallPartsGetAHaloAndACloseUp()
    {
        auto project = plannedExampleProject("press");
        const model::Assembly& assembly = project->assembly();
        const model::StepPresentation presentation(assembly, *project->data().sequence,
                                                   model::PresentationOrder::Disassembly);
        const std::size_t small = smallStep(presentation);
        QVERIFY2(presentation.step(small).small, "the press has a small part (a screw or a pin)");
        const SequencePicture picture = progressivePicture(assembly, presentation, small, 0.6);
        QCOMPARE(picture.closeUp, presentation.step(small).parts);
        // Without the close-up the corner where the inset goes shows only background.
        SequenceRenderer renderer(project.get());
        SequencePicture plain = picture;
        plain.closeUp.clear();
        const QImage with = render(renderer, picture, {});
        const QImage without = render(renderer, plain, {});
        const QRect inset(kImageSize.width() - 130, 10, 120, 120);
        QVERIFY(!closeEnough(compareImages(with.copy(inset), without.copy(inset), kChannelTolerance)));
    }

    void timelineMakesOneThumbnailPerStep()
    {
        for (const char* kind : {"press", "valve"}) {
            auto project = plannedExampleProject(kind);
            CurrentStep current(project.get());
            TimelinePanel timeline(&current);
            const std::size_t steps = project->data().sequence->steps.size();
            QCOMPARE(std::size_t(timeline.listWidget()->count()), steps);
            // In the background, one per pass of the event loop.
            QSignalSpy complete(&timeline, &TimelinePanel::thumbnailsComplete);
            QVERIFY(complete.wait(120000));
            QCOMPARE(timeline.thumbnailCount(), steps);
            for (std::size_t i = 0; i < steps; ++i) {
                QCOMPARE(timeline.thumbnail(i).size(), TimelinePanel::kThumbnailSize);
                QVERIFY(!timeline.listWidget()->item(int(i))->icon().isNull());
            }
            // Each thumbnail frames its own step's region of change.
            QVERIFY(timeline.thumbnail(0) != timeline.thumbnail(1));
            QString message;
            QVERIFY2(matchesReference(strip(timeline, std::min<std::size_t>(steps, 6)),
                                      QLatin1String(kind) + QStringLiteral("-timeline"), &message),
                     qPrintable(message));
            // Cached: switching the order and back renders nothing again.
            timeline.orderBox()->setCurrentIndex(1);
            QCOMPARE(current.order(), model::PresentationOrder::Assembly);
            timeline.renderAll();
            QCOMPARE(timeline.thumbnailCount(), steps);
            const QImage firstAssembled = timeline.thumbnail(0);
            timeline.orderBox()->setCurrentIndex(0);
            QVERIFY(timeline.isComplete());
            // The first step assembled is the last one taken off, its arrows reversed.
            QVERIFY(firstAssembled != timeline.thumbnail(steps - 1));
            QVERIFY(
                compareImages(firstAssembled, timeline.thumbnail(steps - 1), kChannelTolerance).fractionOverTolerance <
                0.15);
        }
    }

    void assemblyModeReversesOrderAndArrows()
    {
        auto project = plannedExampleProject("valve");
        const model::Assembly& assembly = project->assembly();
        const model::PlanResult& plan = *project->data().sequence;
        const model::StepPresentation out(assembly, plan, model::PresentationOrder::Disassembly);
        const model::StepPresentation in(assembly, plan, model::PresentationOrder::Assembly);
        const std::size_t n = out.size();
        for (std::size_t i = 0; i < n; ++i) {
            QCOMPARE(in.step(i).planStep, out.step(n - 1 - i).planStep);
            const auto arrowsIn = actionDiagramPicture(assembly, in, i, 1).guides;
            const auto arrowsOut = actionDiagramPicture(assembly, out, n - 1 - i, 1).guides;
            QCOMPARE(arrowsIn.size(), 1u);
            QCOMPARE(arrowsOut.size(), 1u);
            const std::vector<Eigen::Vector3d>& a = arrowsIn.front().points;
            const std::vector<Eigen::Vector3d>& b = arrowsOut.front().points;
            QCOMPARE(a.size(), b.size());
            for (std::size_t k = 0; k < a.size(); ++k)
                QVERIFY((a[k] - b[b.size() - 1 - k]).norm() < 1e-9);
            // An assembly guide ends where the part is assembled.
            QVERIFY((a.back() - in.step(i).anchor).norm() < 1e-9);
        }
        // The same step stays current when the order switches, at its new place.
        CurrentStep current(project.get());
        current.setIndex(1);
        current.setOrder(model::PresentationOrder::Assembly);
        QCOMPARE(current.index(), std::optional<std::size_t>(n - 2));
        QCOMPARE(current.presentation().step(n - 2).planStep, 1u);
    }

    void viewsFollowOneCurrentStep()
    {
        auto project = plannedExampleProject("press");
        PartSelection selection;
        CurrentStep current(project.get());
        StepsPanel steps(project.get(), &selection);
        steps.setCurrentStep(&current);
        TimelinePanel timeline(&current);
        ActionDiagramPanel diagram(&current);
        FastForwardPanel fastForward(&current);
        const model::StepPresentation& presentation = current.presentation();
        QVERIFY(presentation.size() >= 4);

        // The timeline sets the step: the steps panel selects its row, and so its parts.
        timeline.listWidget()->setCurrentRow(2);
        QCOMPARE(current.index(), std::optional<std::size_t>(2));
        QCOMPARE(steps.tableView()->selectionModel()->selectedRows().size(), 1);
        QCOMPARE(steps.tableView()->selectionModel()->selectedRows().front().row(), 2);
        QCOMPARE(selection.selected(), presentation.step(2).parts);
        QCOMPARE(diagram.firstStep(), 0u);
        QCOMPARE(diagram.stepCount(), kDiagramSteps);
        // The steps panel sets it: the timeline follows; the diagram shows the next group.
        steps.tableView()->selectRow(3);
        QCOMPARE(current.index(), std::optional<std::size_t>(3));
        QCOMPARE(timeline.listWidget()->currentRow(), 3);
        QCOMPARE(diagram.firstStep(), 3u);
        QCOMPARE(fastForward.time(), 3.0);

        // Pausing fast-forward makes the step shown current and asks for its action diagram.
        QSignalSpy diagramWanted(&fastForward, &FastForwardPanel::actionDiagramRequested);
        fastForward.setTime(1.5);
        fastForward.play();
        QVERIFY(fastForward.isPlaying());
        fastForward.pause();
        QCOMPARE(diagramWanted.count(), 1);
        QCOMPARE(current.index(), std::optional<std::size_t>(1));
        QCOMPARE(timeline.listWidget()->currentRow(), 1);
        // Played to the end, it stops there by itself.
        fastForward.setTime(double(presentation.size()) - 0.05);
        fastForward.play();
        QTRY_VERIFY_WITH_TIMEOUT(!fastForward.isPlaying(), 5000);
        QCOMPARE(current.index(), std::optional<std::size_t>(presentation.size() - 1));
    }

    void clickingAnExplodedPartOpensItsActionDiagram()
    {
        auto project = plannedExampleProject("press");
        CurrentStep current(project.get());
        ExplodedViewPanel exploded(&current);
        exploded.resize(520, 440);
        exploded.show();
        QVERIFY(QTest::qWaitForWindowExposed(&exploded));
        QVERIFY(!exploded.isTooLarge());
        SequenceCanvas* canvas = exploded.canvas();
        canvas->frame();
        QApplication::processEvents();
        canvas->renderPicture();  // stages the picture the clicks pick from
        const model::StepPresentation& presentation = current.presentation();
        const std::vector<Eigen::Vector3d> offsets = presentation.explodedOffsets(1.0);
        // A step whose unit is seen at its centre in the exploded view.
        std::optional<std::pair<std::size_t, QPoint>> target;
        for (std::size_t i = presentation.size(); i-- > 0 && !target;) {
            const model::PresentedStep& step = presentation.step(i);
            const Eigen::Vector3d centre = step.anchor + offsets[step.parts.front()];
            const Eigen::Vector3d pixel = canvas->renderer().view().camera().project(centre);
            const QPoint point(int(pixel.x()), int(pixel.y()));
            const std::optional<std::uint32_t> part = canvas->renderer().view().partAt(point);
            if (part && presentation.stepMoving(*part) == i)
                target = {{i, point}};
        }
        QVERIFY(target);
        QSignalSpy diagramWanted(&exploded, &ExplodedViewPanel::actionDiagramRequested);
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, target->second);
        QCOMPARE(diagramWanted.count(), 1);
        QCOMPARE(current.index(), std::optional<std::size_t>(target->first));
        saveScreenshot(canvas->grab().toImage(), QStringLiteral("exploded-panel-press"));
        // Collapsing puts every part back.
        exploded.setAmount(0.0);
        for (const model::PartPose& pose : canvas->picture().poses)
            QVERIFY(pose.offset.norm() == 0.0);
    }

    void anExplodedViewOfTooManyDirectionsOffersFastForward()
    {
        auto project = plannedExampleProject("press");
        model::PlanResult plan;
        const Eigen::Vector3d directions[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0},
                                              {0, 0, 1}, {0, 0, -1}, {1, 1, 0}};
        for (std::uint32_t p = 0; p < 7; ++p) {
            model::PlanStep step;
            step.parts = {p};
            step.motion = model::translationMotion(model::MotionSource::Broad, 0, directions[p].normalized());
            plan.steps.push_back(step);
        }
        project->installComputedSequence(plan);
        CurrentStep current(project.get());
        ExplodedViewPanel exploded(&current);
        QVERIFY(exploded.isTooLarge());
        auto* button = exploded.findChild<QPushButton*>(QStringLiteral("useFastForwardButton"));
        QVERIFY(button);
        QVERIFY(button->isVisibleTo(&exploded));
        QVERIFY(!exploded.canvas()->isVisibleTo(&exploded));
        QSignalSpy fastForwardWanted(&exploded, &ExplodedViewPanel::fastForwardRequested);
        button->click();
        QCOMPARE(fastForwardWanted.count(), 1);
    }

    void progressiveAnimationLoopsUntilTheUserGoesOn()
    {
        auto project = plannedExampleProject("press");
        CurrentStep current(project.get());
        ProgressiveAnimationPanel progressive(&current);
        progressive.resize(480, 400);
        progressive.show();
        QVERIFY(QTest::qWaitForWindowExposed(&progressive));
        QVERIFY(progressive.isPlaying());
        // It runs through the motion and starts again, staying on the step.
        QTRY_VERIFY_WITH_TIMEOUT(progressive.motionTime() > 0.5, 10000);
        QTRY_VERIFY_WITH_TIMEOUT(progressive.motionTime() < 0.2, 10000);
        QCOMPARE(current.index(), std::nullopt);
        auto* next = progressive.findChild<QToolButton*>(QStringLiteral("nextStepButton"));
        QVERIFY(next);
        next->click();
        QCOMPARE(current.index(), std::optional<std::size_t>(1));
        next->click();
        QCOMPARE(current.index(), std::optional<std::size_t>(2));
        progressive.setPlaying(false);
        progressive.setMotionTime(0.5);
        saveScreenshot(progressive.grab().toImage(), QStringLiteral("progressive-panel-press"));
    }
};

}  // namespace
}  // namespace unbolt::views::test

QTEST_MAIN(unbolt::views::test::SequenceViewsTest)
#include "sequence_views_test.moc"
