// Picking through the id buffer: a part's projected centre picks that part, a box over the
// whole view selects every visible part, hidden (in the view or in the document) and faded
// parts are not picked; clicks, Ctrl-clicks, background clicks, hover and Shift-drag box
// selection through the view's mouse handling; isolate and show all.
#include "view_fixtures.h"

#include "unbolt/model/part_commands.h"
#include "unbolt/views/offscreen_view.h"
#include "unbolt/views/part_selection.h"

#include <QMouseEvent>
#include <QTest>

#include <algorithm>
#include <numeric>

namespace unbolt::views::test {
namespace {

const QSize kSize(480, 360);

// The pixel of the centroid of the part's largest triangle that faces the camera: with the
// part alone in view, the id buffer there holds the part.
QPoint projectedCentre(const model::Assembly& assembly, std::uint32_t index, const Camera& camera)
{
    const model::Part& part = assembly.parts[index];
    const gpu::TriangleMesh& mesh = assembly.geometries[std::size_t(part.geometry)].mesh;
    double bestArea = 0;
    Eigen::Vector3d best = model::worldBoundingBox(assembly, part).min;
    for (const gpu::Triangle& t : mesh.triangles) {
        const Eigen::Vector3d normal = part.transform.rotation * gpu::triangleAreaVector(mesh, t);
        const Eigen::Vector3d centroid =
            part.transform.apply((mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0);
        const double facing = -normal.dot((centroid - camera.eye()).normalized());
        if (facing > bestArea) {
            bestArea = facing;
            best = centroid;
        }
    }
    const Eigen::Vector3d pixel = camera.project(best);
    return QPoint(int(pixel.x()), int(pixel.y()));
}

std::vector<std::uint32_t> allParts(const model::Assembly& assembly)
{
    std::vector<std::uint32_t> parts(assembly.parts.size());
    std::iota(parts.begin(), parts.end(), 0u);
    return parts;
}

void sendMouse(AssemblyView& view, QEvent::Type type, QPoint at, Qt::MouseButton button,
               Qt::KeyboardModifiers modifiers = {})
{
    const Qt::MouseButtons buttons = type == QEvent::MouseButtonRelease ? Qt::NoButton : Qt::MouseButtons(button);
    QMouseEvent event(type, QPointF(at), QPointF(at), type == QEvent::MouseMove ? Qt::NoButton : button, buttons,
                      modifiers);
    if (type == QEvent::MouseButtonPress)
        view.mousePress(&event);
    else if (type == QEvent::MouseMove)
        view.mouseMove(&event);
    else
        view.mouseRelease(&event);
}

void click(AssemblyView& view, QPoint at, Qt::KeyboardModifiers modifiers = {})
{
    sendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, modifiers);
    sendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, modifiers);
}

class ViewportPickingTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void aPartsProjectedCentrePicksThatPart()
    {
        for (const char* kind : {"press", "container"}) {
            OffscreenExample example(kind);
            QVERIFY(example.offscreen.isValid());
            auto& [project, selection, offscreen] = example;
            AssemblyView& view = offscreen.view();
            offscreen.renderImage(kSize);
            const model::Assembly& assembly = project->assembly();
            for (std::uint32_t part = 0; part < assembly.parts.size(); ++part) {
                view.isolate({part});
                const QPoint at = projectedCentre(assembly, part, view.camera());
                QCOMPARE(view.partAt(at), std::optional<std::uint32_t>(part));
            }
            view.showAll();
            QCOMPARE(view.partAt(QPoint(0, 0)), std::optional<std::uint32_t>());  // a corner: background
        }
    }

    void aBoxOverTheWholeViewFindsEveryVisiblePart()
    {
        // Every part of the wall shows some face in the isometric view (in the press, the
        // pinion and the collar sit inside the head, so no box can find them).
        OffscreenExample example("wall");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        AssemblyView& view = offscreen.view();
        offscreen.renderImage(kSize);
        const model::Assembly& assembly = project->assembly();
        const QRect whole(QPoint(0, 0), kSize);
        QCOMPARE(view.partsIn(whole), allParts(assembly));
        // Hidden parts are not found.
        view.hide({0, 3});
        std::vector<std::uint32_t> shown = allParts(assembly);
        std::erase_if(shown, [](std::uint32_t part) { return part == 0 || part == 3; });
        QCOMPARE(view.partsIn(whole), shown);
        // Through the mouse: Shift + drag from corner to corner.
        sendMouse(view, QEvent::MouseButtonPress, QPoint(0, 0), Qt::LeftButton, Qt::ShiftModifier);
        sendMouse(view, QEvent::MouseMove, QPoint(200, 150), Qt::LeftButton, Qt::ShiftModifier);
        QVERIFY(view.rubberBand().has_value());
        const QPoint corner(kSize.width() - 1, kSize.height() - 1);
        sendMouse(view, QEvent::MouseMove, corner, Qt::LeftButton, Qt::ShiftModifier);
        sendMouse(view, QEvent::MouseButtonRelease, corner, Qt::LeftButton, Qt::ShiftModifier);
        QVERIFY(!view.rubberBand().has_value());
        QCOMPARE(selection.selected(), shown);
        // A box around one part's projected centre finds that part among others.
        view.showAll();
        const QPoint at = projectedCentre(assembly, 5, view.camera());
        view.isolate({5});
        QCOMPARE(view.partsIn(QRect(at - QPoint(2, 2), QSize(5, 5))), std::vector<std::uint32_t>{5});
    }

    void hiddenAndFadedPartsAreNotPicked()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        AssemblyView& view = offscreen.view();
        offscreen.renderImage(kSize);
        const QRect whole(QPoint(0, 0), kSize);
        const QPoint centre(kSize.width() / 2, kSize.height() / 2);
        const std::vector<std::uint32_t> seen = view.partsIn(whole);
        const std::optional<std::uint32_t> front = view.partAt(centre);
        QVERIFY(front.has_value());
        // Hiding a part may uncover others; it never keeps or loses anything else.
        const auto seenWithout = [&](std::uint32_t hidden) {
            std::vector<std::uint32_t> parts = view.partsIn(whole);
            const bool lost = std::any_of(seen.begin(), seen.end(), [&](std::uint32_t p) {
                return p != hidden && !std::binary_search(parts.begin(), parts.end(), p);
            });
            return !lost && !std::binary_search(parts.begin(), parts.end(), hidden);
        };
        view.hide({*front});
        QVERIFY(view.partAt(centre) != front);
        QVERIFY(seenWithout(*front));
        // Faded parts are context: what they cover stays pickable.
        view.showAll();
        view.fade({*front});
        QVERIFY(view.partAt(centre) != front);
        QVERIFY(seenWithout(*front));
        // Hidden in the document (SetPartVisibilityCommand), whatever the view says.
        view.showAll();
        project->undoStack()->push(new model::SetPartVisibilityCommand(project.get(), {*front}, false));
        QVERIFY(!view.isDrawn(*front));
        QVERIFY(view.partAt(centre) != front);
        QVERIFY(seenWithout(*front));
        project->undoStack()->undo();
        QCOMPARE(view.partAt(centre), front);
        QCOMPARE(view.partsIn(whole), seen);
    }

    void clicksSelectToggleAndClear()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        AssemblyView& view = offscreen.view();
        offscreen.renderImage(kSize);
        const model::Assembly& assembly = project->assembly();
        // Two parts and where each shows (found with the other parts out of view).
        std::vector<std::pair<std::uint32_t, QPoint>> targets;
        for (std::uint32_t part = 0; part < assembly.parts.size() && targets.size() < 2; ++part) {
            view.showAll();
            const QPoint at = projectedCentre(assembly, part, view.camera());
            if (view.partAt(at) == part)
                targets.push_back({part, at});
        }
        view.showAll();
        QCOMPARE(targets.size(), std::size_t(2));
        const auto [a, atA] = targets[0];
        const auto [b, atB] = targets[1];

        sendMouse(view, QEvent::MouseMove, atA, Qt::NoButton);
        QCOMPARE(selection.hovered(), std::optional<std::uint32_t>(a));
        click(view, atA);
        QCOMPARE(selection.selected(), std::vector<std::uint32_t>{a});
        click(view, atB, Qt::ControlModifier);
        QCOMPARE(selection.selected(), (std::vector<std::uint32_t>{std::min(a, b), std::max(a, b)}));
        click(view, atA, Qt::ControlModifier);
        QCOMPARE(selection.selected(), std::vector<std::uint32_t>{b});
        click(view, QPoint(1, 1));  // background
        QVERIFY(selection.selected().empty());
        sendMouse(view, QEvent::MouseMove, QPoint(1, 1), Qt::NoButton);
        QCOMPARE(selection.hovered(), std::optional<std::uint32_t>());
    }

    void isolateShowsOnlyThePartsAndShowAllBringsBackTheRest()
    {
        OffscreenExample example("press");
        QVERIFY2(example.offscreen.isValid(), qPrintable(example.offscreen.errorString()));
        auto& [project, selection, offscreen] = example;
        AssemblyView& view = offscreen.view();
        offscreen.renderImage(kSize);
        const QRect whole(QPoint(0, 0), kSize);
        const std::vector<std::uint32_t> seen = view.partsIn(whole);
        view.isolate({1, 2});
        QCOMPARE(view.partsIn(whole), (std::vector<std::uint32_t>{1, 2}));
        QCOMPARE(view.display(0), PartDisplay::Hidden);
        view.showAll();
        QCOMPARE(view.partsIn(whole), seen);
    }
};

}  // namespace

std::unique_ptr<QObject> makeViewportPickingTest()
{
    return std::make_unique<ViewportPickingTest>();
}

}  // namespace unbolt::views::test

#include "viewport_picking_test.moc"
