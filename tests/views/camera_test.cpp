// The viewport camera: fit all frames every part, orbit keeps the distance to the pivot, zoom
// keeps the point under the pointer, pan follows the pointer, standard views look along the
// model's axes.
#include "view_fixtures.h"

#include "unbolt/views/assembly_view.h"
#include "unbolt/views/part_selection.h"

#include <QMouseEvent>
#include <QTest>
#include <QWheelEvent>

#include <cmath>

namespace unbolt::views::test {
namespace {

constexpr StandardView kAllViews[] = {StandardView::Front,    StandardView::Back, StandardView::Left,
                                      StandardView::Right,    StandardView::Top,  StandardView::Bottom,
                                      StandardView::Isometric};

class CameraTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void fitAllPutsEveryPartInsideTheFrustum()
    {
        for (const char* kind : {"press", "wall", "container"}) {
            auto project = exampleProject(kind);
            PartSelection selection;
            AssemblyView view(project.get(), &selection);
            const model::Assembly& assembly = project->assembly();
            for (const QSize size : {QSize(640, 480), QSize(300, 700)}) {
                view.resize(size);
                for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
                    view.setProjection(projection);
                    for (const StandardView standard : kAllViews) {
                        view.setStandardView(standard);  // fits all
                        for (const model::Part& part : assembly.parts)
                            QVERIFY2(view.camera().contains(model::worldBoundingBox(assembly, part)),
                                     qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(kind), part.name)));
                    }
                }
            }
        }
    }

    void fitSelectionFramesTheSelectedPartCloser()
    {
        auto project = exampleProject("press");
        PartSelection selection;
        AssemblyView view(project.get(), &selection);
        view.fitAll();
        const double allDistance = view.camera().distance();
        selection.select({1});
        view.fitSelection();
        QVERIFY(view.camera().contains(model::worldBoundingBox(project->assembly(), project->assembly().parts[1])));
        QVERIFY(view.camera().distance() < allDistance);
    }

    void orbitKeepsTheDistanceToThePivot()
    {
        Camera camera;
        camera.setPivot({1, 2, 3});
        camera.setDistance(7.5);
        for (int i = 0; i < 20; ++i) {
            camera.orbit(0.3 * i - 2.0, 0.17 * (i % 5) - 0.4);
            QCOMPARE(camera.pivot(), Eigen::Vector3d(1, 2, 3));
            QVERIFY(std::abs((camera.eye() - camera.pivot()).norm() - 7.5) < 1e-9);
            QVERIFY(std::abs(camera.viewDirection().norm() - 1.0) < 1e-9);
        }
    }

    void zoomKeepsThePointUnderThePointer()
    {
        for (const Projection projection : {Projection::Perspective, Projection::Orthographic}) {
            Camera camera;
            camera.setProjection(projection);
            camera.setViewportSize(QSize(800, 600));
            camera.setDistance(10);
            const QPointF pointer(620, 140);
            // The point on the pivot's plane under the pointer.
            const double halfHeight = 10 * std::tan(0.5 * camera.verticalFieldOfView());
            const Eigen::Vector3d under =
                camera.pivot() + (2 * pointer.x() / 800 - 1) * halfHeight * (800.0 / 600.0) * camera.rightVector() +
                (1 - 2 * pointer.y() / 600) * halfHeight * camera.upVector();
            camera.zoomAt(0.5, pointer);
            QVERIFY(std::abs(camera.distance() - 5.0) < 1e-9);
            const Eigen::Vector3d after = camera.project(under);
            QVERIFY2(std::abs(after.x() - pointer.x()) < 1e-6 && std::abs(after.y() - pointer.y()) < 1e-6,
                     qPrintable(QStringLiteral("%1, %2").arg(after.x()).arg(after.y())));
        }
    }

    void panMovesThePivotWithThePointer()
    {
        Camera camera;
        camera.setViewportSize(QSize(800, 600));
        camera.setDistance(10);
        const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
        const Eigen::Vector3d before = camera.project(origin);
        camera.pan(QPointF(30, -20));
        const Eigen::Vector3d after = camera.project(origin);
        QVERIFY(std::abs(after.x() - before.x() - 30) < 1e-6);
        QVERIFY(std::abs(after.y() - before.y() + 20) < 1e-6);
    }

    void mouseDragsOrbitAndPanAndTheWheelZooms()
    {
        auto project = exampleProject("press");
        PartSelection selection;
        AssemblyView view(project.get(), &selection);
        view.resize(QSize(640, 480));
        const Camera before = view.camera();
        const auto drag = [&](Qt::MouseButton button, QPoint from, QPoint to) {
            QMouseEvent press(QEvent::MouseButtonPress, from, from, button, button, Qt::NoModifier);
            view.mousePress(&press);
            QMouseEvent move(QEvent::MouseMove, to, to, Qt::NoButton, button, Qt::NoModifier);
            view.mouseMove(&move);
            QMouseEvent release(QEvent::MouseButtonRelease, to, to, button, Qt::NoButton, Qt::NoModifier);
            view.mouseRelease(&release);
        };
        drag(Qt::LeftButton, QPoint(100, 100), QPoint(180, 130));  // orbit
        QVERIFY((view.camera().viewDirection() - before.viewDirection()).norm() > 0.1);
        QVERIFY(std::abs(view.camera().distance() - before.distance()) < 1e-12);
        QVERIFY((view.camera().pivot() - before.pivot()).norm() < 1e-12);
        QVERIFY(selection.selected().empty());  // a drag is no click

        const Eigen::Vector3d pivot = view.camera().pivot();
        const Eigen::Vector3d pivotPixel = view.camera().project(pivot);
        drag(Qt::RightButton, QPoint(300, 200), QPoint(340, 180));  // pan
        const Eigen::Vector3d moved = view.camera().project(pivot);
        QVERIFY(std::abs(moved.x() - pivotPixel.x() - 40) < 1e-6 && std::abs(moved.y() - pivotPixel.y() + 20) < 1e-6);

        const double distance = view.camera().distance();
        QWheelEvent wheel(QPointF(500, 100), QPointF(500, 100), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        view.wheel(&wheel);
        QVERIFY(view.camera().distance() < distance);  // away from the user zooms in
    }

    void standardViewsLookAlongTheModelAxes()
    {
        Camera camera;  // Y up (glTF): front looks along -Z, top straight down
        camera.setStandardView(StandardView::Front);
        QVERIFY((camera.viewDirection() - Eigen::Vector3d(0, 0, -1)).norm() < 1e-9);
        QVERIFY((camera.upVector() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-9);
        camera.setStandardView(StandardView::Right);
        QVERIFY((camera.viewDirection() - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-9);
        camera.setStandardView(StandardView::Top);
        QVERIFY((camera.viewDirection() - Eigen::Vector3d(0, -1, 0)).norm() < 1e-9);
        camera.setWorldUp(Eigen::Vector3d::UnitZ());  // Z up (CAD): front looks along +Y
        camera.setStandardView(StandardView::Front);
        QVERIFY((camera.viewDirection() - Eigen::Vector3d(0, 1, 0)).norm() < 1e-9);
        QVERIFY((camera.upVector() - Eigen::Vector3d(0, 0, 1)).norm() < 1e-9);
        camera.setStandardView(StandardView::Isometric);
        QVERIFY((camera.viewDirection() + Eigen::Vector3d(1, -1, 1).normalized()).norm() < 1e-9);
    }
};

}  // namespace

std::unique_ptr<QObject> makeCameraTest()
{
    return std::make_unique<CameraTest>();
}

}  // namespace unbolt::views::test

#include "camera_test.moc"
