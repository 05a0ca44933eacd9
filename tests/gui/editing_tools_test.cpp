// The constraint tools of the editor, driven on generated examples: the removal arrows
// (hovering a blocked one highlights its blockers, clicking one chooses it, designating it
// steers the plan), a typed vector and an excluded direction, the cascaded path tool (handles
// clicked in the viewport, collisions, the unit following the path), targets and the base
// part from the viewport's context menu, recurrences with a fuse propagated to them, Split
// Stack, and the tools in German. Reference images of the arrows, the path and the German
// window are compared (UNBOLT_UPDATE_REFERENCES=1 rewrites them).
#include "auto_planner.h"
#include "gui_test_support.h"
#include "language.h"
#include "reference_images.h"
#include "split_stack_dialog.h"

#include "unbolt/model/example_assembly.h"
#include "unbolt/views/motion_arrows.h"
#include "unbolt/views/offscreen_view.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/path_panel.h"
#include "unbolt/views/path_preview.h"
#include "unbolt/views/removal_panel.h"
#include "unbolt/views/timeline_panel.h"
#include "unbolt/views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QContextMenuEvent>
#include <QDockWidget>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableWidget>
#include <QTest>
#include <QTimer>
#include <QTreeWidget>

#include <cmath>
#include <functional>
#include <memory>

using unbolt::app::MainWindow;
using unbolt::test::plannedWindow;
namespace model = unbolt::model;
namespace views = unbolt::views;

namespace {

void showDock(MainWindow& window, const char* name)
{
    auto* dock = window.findChild<QDockWidget*>(QLatin1String(name));
    dock->show();
    dock->raise();
    QCoreApplication::processEvents();
}

views::ViewportWidget* viewportOf(MainWindow& window)
{
    return window.findChild<views::ViewportWidget*>(QStringLiteral("viewport"));
}

// The step that moves exactly `unit`, or null.
const model::PlanStep* stepOf(const model::ProjectData& data, const std::vector<std::uint32_t>& unit)
{
    if (!data.sequence)
        return nullptr;
    for (const model::PlanStep& step : data.sequence->steps)
        if (step.parts == unit)
            return &step;
    return nullptr;
}

// The designated removal action of `unit` is the one the plan now takes; undo removes it.
void expectPlanTakesAndUndo(MainWindow& window, const std::vector<std::uint32_t>& unit, const model::Motion& motion)
{
    const model::ProjectData& data = window.project()->data();
    QCOMPARE(data.constraints.designated.size(), std::size_t(1));
    QCOMPARE(data.constraints.designated.front().parts, unit);
    QVERIFY(data.constraints.designated.front().motion == motion);
    QVERIFY(unbolt::test::waitForPlan(window));
    const model::PlanStep* step = stepOf(data, unit);
    QVERIFY(step);
    QVERIFY(step->motion == motion);
    window.project()->undoStack()->undo();
    QVERIFY(data.constraints.designated.empty());
    QVERIFY(unbolt::test::waitForPlan(window));
}

// A part the plan removes on its own with blocked candidates as well as free ones: the tools
// then have both colours to show.
std::optional<std::uint32_t> partWithBothColours(MainWindow& window, views::RemovalPanel& panel)
{
    for (const model::PlanStep& step : window.project()->data().sequence->steps) {
        if (step.parts.size() != 1)
            continue;
        window.partSelection()->select(step.parts);
        bool free = false, blocked = false;
        for (const views::MotionArrow& arrow : panel.arrows()->arrows()) {
            free = free || arrow.state == views::MotionArrow::State::Free;
            blocked = blocked || arrow.state == views::MotionArrow::State::Blocked;
        }
        if (free && blocked)
            return step.parts.front();
    }
    return std::nullopt;
}

// The press, planned, with the Removal panel showing a part that has free and blocked motions.
struct RemovalSetup {
    std::unique_ptr<MainWindow> window;
    views::RemovalPanel* panel = nullptr;
    std::uint32_t part = 0;
};

std::optional<RemovalSetup> pressWithRemovalPanel(const QTemporaryDir& dir)
{
    RemovalSetup setup;
    setup.window = plannedWindow(dir, "press");
    if (!setup.window)
        return std::nullopt;
    showDock(*setup.window, "removalDock");
    setup.panel = setup.window->findChild<views::RemovalPanel*>();
    const std::optional<std::uint32_t> part = partWithBothColours(*setup.window, *setup.panel);
    if (!part)
        return std::nullopt;
    setup.part = *part;
    return setup;
}

// Where arrow `index` is on the viewport: three quarters along its first leg.
QPoint onArrow(const views::MotionArrow& arrow, const views::Camera& camera)
{
    const Eigen::Vector3d p = camera.project(arrow.points[0] + 0.75 * (arrow.points[1] - arrow.points[0]));
    return QPoint(int(std::lround(p.x())), int(std::lround(p.y())));
}

std::optional<int> rowWhere(const views::RemovalPanel& panel, views::MotionArrow::State state,
                            std::optional<model::MotionSource> source = std::nullopt)
{
    for (std::size_t i = 0; i < panel.arrows()->arrows().size(); ++i)
        if (panel.arrows()->arrows()[i].state == state && (!source || panel.motionOfRow(int(i))->source == *source))
            return int(i);
    return std::nullopt;
}

// Triggers the action `name` of the next popup menu that opens, then closes it.
void triggerInNextMenu(const QString& name, bool* found)
{
    *found = false;
    auto* poll = new QTimer;
    poll->setInterval(20);
    QObject::connect(poll, &QTimer::timeout, [poll, name, found] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu)
            return;
        poll->stop();
        poll->deleteLater();
        for (QAction* action : menu->actions())
            if (action->objectName() == name && action->isEnabled()) {
                *found = true;
                menu->close();
                action->trigger();
                return;
            }
        menu->close();
    });
    poll->start();
}

std::vector<std::uint32_t> partsNamed(const MainWindow& window, const std::function<bool(const QString&)>& chosen)
{
    std::vector<std::uint32_t> parts;
    const model::Assembly& assembly = *window.assembly();
    for (std::uint32_t p = 0; p < assembly.parts.size(); ++p)
        if (chosen(assembly.parts[p].name))
            parts.push_back(p);
    return parts;
}

bool matches(const QImage& image, const char* name)
{
    QString message;
    const bool ok = unbolt::views::test::matchesReference(image, QStringLiteral(UNBOLT_GUI_REFERENCE_DIR),
                                                          QLatin1String(name), &message);
    if (!ok)
        qWarning("%s", qPrintable(message));
    return ok;
}

class EditingToolsTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("UnboltTests"));
        QCoreApplication::setApplicationName(QStringLiteral("UnboltGuiEditingToolsTests"));
        QSettings().clear();
        unbolt::app::applyStoredLanguage();
    }

    void removalArrowsShowBlockersAndDesignate()
    {
        QTemporaryDir dir;
        std::optional<RemovalSetup> setup = pressWithRemovalPanel(dir);
        QVERIFY(setup);
        MainWindow* window = setup->window.get();
        views::RemovalPanel* panel = setup->panel;
        const std::optional<std::uint32_t> part = setup->part;
        QCOMPARE(panel->motionList()->topLevelItemCount(), int(panel->arrows()->arrows().size()));

        // Hovering a red arrow highlights its blockers; the pointer goes through the viewport.
        views::ViewportWidget* viewport = viewportOf(*window);
        const views::Camera& camera = viewport->view().camera();
        bool hoveredBlocked = false;
        for (const views::MotionArrow& arrow : panel->arrows()->arrows()) {
            if (arrow.state != views::MotionArrow::State::Blocked)
                continue;
            // A move event of its own, not the pointer of a display other tests may share.
            const QPoint at = onArrow(arrow, camera);
            QMouseEvent move(QEvent::MouseMove, QPointF(at), QPointF(viewport->mapToGlobal(at)), Qt::NoButton,
                             Qt::NoButton, Qt::NoModifier);
            QCoreApplication::sendEvent(viewport, &move);
            const std::optional<std::size_t> hovered = panel->arrows()->hovered();
            if (hovered && panel->arrows()->arrows()[*hovered].state == views::MotionArrow::State::Blocked) {
                QCOMPARE(window->partSelection()->highlighted(), panel->arrows()->arrows()[*hovered].blockers);
                QVERIFY(!window->partSelection()->highlighted().empty());
                hoveredBlocked = true;
                break;
            }
        }
        QVERIFY(hoveredBlocked);

        // The arrows, rendered offscreen as the viewport shows them, against their reference.
        views::OffscreenView offscreen(window->project(), window->partSelection());
        QVERIFY(offscreen.isValid());
        offscreen.view().addOverlay(panel->arrows());
        const QImage arrowsImage = offscreen.renderImage(QSize(640, 480));
        QVERIFY(matches(arrowsImage, "removal-arrows-press"));
        unbolt::test::saveScreenshot(*window, QStringLiteral("editing-removal-window"));
        unbolt::test::saveScreenshot(*viewport, QStringLiteral("viewport-removal-arrows"));

        // Clicking a free arrow chooses its motion; designating it steers the plan.
        const std::optional<int> free = rowWhere(*panel, views::MotionArrow::State::Free);
        QVERIFY(free);
        const views::MotionArrow freeArrow = panel->arrows()->arrows()[std::size_t(*free)];
        QTest::mouseClick(viewport, Qt::LeftButton, {}, onArrow(freeArrow, camera));
        QVERIFY(panel->arrows()->current().has_value());
        const int chosen = int(*panel->arrows()->current());
        const model::Motion motion = *panel->motionOfRow(chosen);
        QVERIFY(panel->designateChosen());
        expectPlanTakesAndUndo(*window, {*part}, motion);
    }

    void typedVectorAndExcludedDirection()
    {
        QTemporaryDir dir;
        std::optional<RemovalSetup> setup = pressWithRemovalPanel(dir);
        QVERIFY(setup);
        MainWindow* window = setup->window.get();
        views::RemovalPanel* panel = setup->panel;
        const std::optional<std::uint32_t> part = setup->part;
        const model::ProjectData& data = window->project()->data();

        // "No tool from below": excluding −up keeps every motion of the plan off it.
        const Eigen::Vector3d down = -data.assembly.up;
        panel->setTypedVector(down);
        QVERIFY(panel->excludeTyped());
        QCOMPARE(data.constraints.excluded.size(), std::size_t(1));
        QVERIFY(data.constraints.excluded.front().direction.isApprox(down.normalized()));
        QVERIFY(unbolt::test::waitForPlan(*window));
        for (const model::PlanStep& step : data.sequence->steps)
            for (const unbolt::gpu::PathSegment& segment : step.motion.segments)
                QVERIFY(!data.constraints.excluded.front().excludes(segment.direction));
        QVERIFY(rowWhere(*panel, views::MotionArrow::State::Excluded).has_value());
        window->project()->undoStack()->undo();
        QVERIFY(data.constraints.excluded.empty());

        // A typed vector along a free world axis becomes a custom straight removal.
        const std::optional<int> free =
            rowWhere(*panel, views::MotionArrow::State::Free, model::MotionSource::WorldAxis);
        QVERIFY(free);
        const Eigen::Vector3d direction = panel->motionOfRow(*free)->segments.front().direction;
        panel->setTypedVector(direction * 2.0);
        QVERIFY(panel->designateTyped());
        QCOMPARE(data.constraints.designated.size(), std::size_t(1));
        const model::Motion typed = data.constraints.designated.front().motion;
        QCOMPARE(typed.source, model::MotionSource::Path);
        QVERIFY(typed.isTranslation());
        QVERIFY(typed.segments.front().direction.isApprox(direction.normalized()));
        expectPlanTakesAndUndo(*window, {*part}, typed);
    }

    void pathToolFollowsAndCollides()
    {
        QTemporaryDir dir;
        std::optional<RemovalSetup> setup = pressWithRemovalPanel(dir);
        QVERIFY(setup);
        MainWindow* window = setup->window.get();
        views::RemovalPanel* removal = setup->panel;
        const std::optional<std::uint32_t> part = setup->part;
        const std::optional<int> freeRow =
            rowWhere(*removal, views::MotionArrow::State::Free, model::MotionSource::WorldAxis);
        const std::optional<int> blockedRow =
            rowWhere(*removal, views::MotionArrow::State::Blocked, model::MotionSource::WorldAxis);
        QVERIFY(freeRow && blockedRow);
        const Eigen::Vector3d free = removal->motionOfRow(*freeRow)->segments.front().direction;
        const Eigen::Vector3d blocked = removal->motionOfRow(*blockedRow)->segments.front().direction;
        const double r = removal->inspection().radius;  // lengths in the part's own size
        showDock(*window, "pathDock");
        auto* panel = window->findChild<views::PathPanel*>();
        QCOMPARE(panel->unit(), std::vector<std::uint32_t>{*part});

        // Clicking the blue handle along the free axis adds a segment that way.
        views::ViewportWidget* viewport = viewportOf(*window);
        std::optional<std::size_t> handle;
        for (std::size_t i = 0; i < panel->handles()->arrows().size(); ++i) {
            const auto& points = panel->handles()->arrows()[i].points;
            if ((points.back() - points.front()).normalized().dot(free) > 0.999)
                handle = i;
        }
        QVERIFY(handle);
        QTest::mouseClick(viewport, Qt::LeftButton, {},
                          onArrow(panel->handles()->arrows()[*handle], viewport->view().camera()));
        QCOMPARE(panel->segmentTable()->rowCount(), 1);
        QVERIFY(panel->path().front().direction.isApprox(free));
        panel->setEndsAtInfinity(true);
        QCOMPARE(panel->collisions().size(), std::size_t(1));
        QVERIFY(panel->collisions().front().empty());

        // Into the blocked direction, the path collides and its blockers light up.
        panel->clearPath();
        panel->addSegment(blocked, r);
        bool collides = false;
        for (const std::vector<std::uint32_t>& hits : panel->collisions())
            collides = collides || !hits.empty();
        QVERIFY(collides);
        QVERIFY(!window->partSelection()->highlighted().empty());

        // A cascade: a finite leg along the free axis, then on to infinity; the part follows.
        panel->clearPath();
        panel->addSegment(free, 3 * r);
        panel->addSegment(free, 2 * r);
        panel->setSegmentLength(0, 4 * r);
        QCOMPARE(panel->segmentTable()->item(0, 1)->text(), QString::number(4 * r, 'g', 4));
        panel->followSlider()->setValue(panel->followSlider()->maximum() / 2);
        QCOMPARE(viewport->view().previewParts(), std::vector<std::uint32_t>{*part});
        QVERIFY(viewport->view().previewOffset().dot(free) > r);
        views::OffscreenView offscreen(window->project(), window->partSelection());
        QVERIFY(offscreen.isValid());
        offscreen.view().addOverlay(panel->preview());
        offscreen.view().addOverlay(panel->handles());
        offscreen.view().setPreviewOffset({*part}, viewport->view().previewOffset());
        QVERIFY(matches(offscreen.renderImage(QSize(640, 480)), "path-tool-press"));
        unbolt::test::saveScreenshot(*window, QStringLiteral("editing-path-window"));
        unbolt::test::saveScreenshot(*viewport, QStringLiteral("viewport-path"));

        QVERIFY(panel->designatePath());
        const model::ProjectData& data = window->project()->data();
        QCOMPARE(data.constraints.designated.size(), std::size_t(1));
        const model::Motion path = data.constraints.designated.front().motion;
        QCOMPARE(path.segments.size(), std::size_t(2));
        QCOMPARE(path.segments[0].length, 4 * r);
        QVERIFY(std::isinf(path.segments[1].length));
        expectPlanTakesAndUndo(*window, {*part}, path);
    }

    void targetsAndBaseFromTheViewportMenu()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        const model::ProjectData& data = window->project()->data();
        views::ViewportWidget* viewport = viewportOf(*window);
        // A part the full plan removes, seen nearest the middle of the view.
        std::vector<std::uint32_t> removable;
        for (const model::PlanStep& step : data.sequence->steps)
            removable.insert(removable.end(), step.parts.begin(), step.parts.end());
        std::sort(removable.begin(), removable.end());
        std::optional<QPoint> pixel;
        std::optional<std::uint32_t> seen;
        const QPoint middle = viewport->rect().center();
        for (int r = 0; r < 400 && !seen; r += 6)
            for (const QPoint d : {QPoint(r, 0), QPoint(-r, 0), QPoint(0, r), QPoint(0, -r)}) {
                const std::optional<std::uint32_t> part = seen ? seen : viewport->view().partAt(middle + d);
                if (!seen && part && std::binary_search(removable.begin(), removable.end(), *part)) {
                    seen = part;
                    pixel = middle + d;
                }
            }
        QVERIFY(seen);
        const std::uint32_t target = *seen;

        // A right click on the part selects it and offers "Set as Targets".
        bool found = false;
        triggerInNextMenu(QStringLiteral("setTargetsAction"), &found);
        QTest::mouseClick(viewport, Qt::RightButton, {}, *pixel);
        QTRY_VERIFY(found);
        QCOMPARE(window->partSelection()->selected(), std::vector<std::uint32_t>{target});
        QCOMPARE(data.constraints.targets, std::vector<std::uint32_t>{target});
        QVERIFY(unbolt::test::waitForPlan(*window));
        QVERIFY(data.sequence->reachedTargets());
        bool removed = false;
        for (const model::PlanStep& step : data.sequence->steps)
            removed = removed || std::binary_search(step.parts.begin(), step.parts.end(), target);
        QVERIFY(removed);

        // The menu key opens the same menu; the base part never moves.
        window->project()->undoStack()->undo();
        QVERIFY(data.constraints.targets.empty());
        QVERIFY(unbolt::test::waitForPlan(*window));
        const std::uint32_t base = data.sequence->steps.front().parts.front();
        window->partSelection()->select({base});
        triggerInNextMenu(QStringLiteral("setBaseAction"), &found);
        QContextMenuEvent key(QContextMenuEvent::Keyboard, viewport->rect().center(),
                              viewport->mapToGlobal(viewport->rect().center()));
        QCoreApplication::sendEvent(viewport, &key);
        QTRY_VERIFY(found);
        QCOMPARE(data.planning.base, std::optional<std::uint32_t>(base));
        QVERIFY(unbolt::test::waitForPlan(*window));
        for (const model::PlanStep& step : data.sequence->steps)
            QVERIFY(!std::binary_search(step.parts.begin(), step.parts.end(), base));
        window->project()->undoStack()->undo();
        QVERIFY(!data.planning.base);
        window->project()->undoStack()->redo();
        QCOMPARE(data.planning.base, std::optional<std::uint32_t>(base));
        window->findChild<QAction*>(QStringLiteral("clearBaseAction"))->trigger();
        QVERIFY(!data.planning.base);
    }

    void recurrencesAndPropagatedFuse()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "radial", {{"cylinders", 5}});
        QVERIFY(window);
        const unbolt::examples::Assembly example = unbolt::examples::generate("radial", {{"cylinders", 5}});
        const std::vector<std::vector<int>>& groups = example.facts.recurringGroups;
        QCOMPARE(groups.size(), std::size_t(5));
        std::vector<QString> names;
        for (int p : groups.front())
            names.push_back(QString::fromStdString(example.parts[std::size_t(p)].name));
        const std::vector<std::uint32_t> group = partsNamed(
            *window, [&](const QString& name) { return std::find(names.begin(), names.end(), name) != names.end(); });
        QCOMPARE(group.size(), groups.front().size());

        window->partSelection()->select(group);
        window->findChild<QAction*>(QStringLiteral("findRecurrencesAction"))->trigger();
        QCOMPARE(window->lastRecurrenceCount(), 5);
        QCOMPARE(window->partSelection()->highlighted().size(), 5 * group.size());
        QVERIFY(window->statusBar()->currentMessage().contains(QLatin1String("5")));

        // Fuse the group, then carry the fuse to the other four.
        const model::ProjectData& data = window->project()->data();
        window->findChild<QAction*>(QStringLiteral("fuseAction"))->trigger();
        QCOMPARE(data.partitions.size(), std::size_t(1));
        QVERIFY(window->propagateLastConstraint());
        QCOMPARE(data.partitions.size(), std::size_t(5));
        for (const model::Partition& partition : data.partitions)
            QCOMPARE(partition.parts.size(), group.size());
        QVERIFY(unbolt::test::waitForPlan(*window));
        QVERIFY(!window->propagateLastConstraint());  // nothing left to carry it to
        window->project()->undoStack()->undo();
        QCOMPARE(data.partitions.size(), std::size_t(1));
        // Collapse takes the fuse back apart.
        window->partSelection()->select(group);
        window->findChild<QAction*>(QStringLiteral("collapseAction"))->trigger();
        QVERIFY(data.partitions.empty());
        QVERIFY(unbolt::test::waitForPlan(*window));
    }

    void splitStackPreviewsAndApplies()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "studs", {{"columns", 1}, {"rows", 1}, {"layers", 8}});
        QVERIFY(window);
        const std::vector<std::uint32_t> separators = partsNamed(*window, [](const QString& name) {
            return name.startsWith(QLatin1String("brick.L2.")) || name.startsWith(QLatin1String("brick.L5."));
        });
        QCOMPARE(separators.size(), std::size_t(2));
        window->partSelection()->select(separators);
        unbolt::app::SplitStackDialog dialog(window->project(), window->partSelection(), window.get());
        dialog.show();
        QCOMPARE(dialog.separators(), separators);
        const std::vector<model::Partition> preview = dialog.partitions();
        QCOMPARE(preview.size(), std::size_t(3));  // below, between, above
        QCOMPARE(dialog.previewList()->topLevelItemCount(), 3);
        std::size_t previewed = 0;
        for (const model::Partition& p : preview)
            previewed += p.parts.size();
        QCOMPARE(window->partSelection()->highlighted().size(), previewed);
        unbolt::test::saveScreenshot(dialog, QStringLiteral("dialog-split-stack"));

        QVERIFY(dialog.apply());
        const model::ProjectData& data = window->project()->data();
        QCOMPARE(data.partitions.size(), std::size_t(3));
        QVERIFY(unbolt::test::waitForPlan(*window));
        QVERIFY(data.sequence->reachedTargets());
        window->project()->undoStack()->undo();
        QVERIFY(data.partitions.empty());
    }

    void toolsInGerman()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        unbolt::app::chooseLanguage(QStringLiteral("de"));
        QCoreApplication::processEvents();
        showDock(*window, "removalDock");
        auto* panel = window->findChild<views::RemovalPanel*>();
        QVERIFY(partWithBothColours(*window, *panel));
        QCOMPARE(window->findChild<QDockWidget*>(QStringLiteral("removalDock"))->windowTitle(),
                 QStringLiteral("Ausbau"));
        QCOMPARE(window->findChild<QAction*>(QStringLiteral("setTargetsAction"))->text(),
                 QStringLiteral("Als &Ziele festlegen"));
        QCOMPARE(panel->motionList()->headerItem()->text(1), QStringLiteral("Blockiert durch"));
        // The timeline's thumbnails are drawn in the background: all of them, for the reference.
        window->findChild<views::TimelinePanel*>()->renderAll();
        QCoreApplication::processEvents();
        QImage image = window->grab().toImage().convertToFormat(QImage::Format_RGB32);
        QPainter(&image).fillRect(window->statusBar()->geometry(), Qt::black);
        unbolt::test::saveScreenshot(*window, QStringLiteral("editing-tools-german"));
        const bool same = matches(image, "editing-tools-german");
        unbolt::app::chooseLanguage(QStringLiteral("en"));
        QCoreApplication::processEvents();
        QCOMPARE(window->findChild<QDockWidget*>(QStringLiteral("removalDock"))->windowTitle(),
                 QStringLiteral("Removal"));
        QVERIFY(same);
    }
};

}  // namespace

QTEST_MAIN(EditingToolsTest)
#include "editing_tools_test.moc"
