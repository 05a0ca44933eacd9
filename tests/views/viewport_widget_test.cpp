// The on-screen viewport: it shows what the offscreen view renders (one view class for both),
// follows a replaced model, and its actions carry tr() texts and the standard shortcuts.
#include "view_fixtures.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/views/offscreen_view.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QMouseEvent>
#include <QTest>

namespace unbolt::views::test {
namespace {

// Shows the widget at 400 x 300 and waits until it has painted.
bool showAt400x300(ViewportWidget& widget)
{
    widget.resize(400, 300);
    widget.show();
    return QTest::qWaitForWindowExposed(&widget);
}

class ViewportWidgetTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void showsWhatTheOffscreenViewRenders()
    {
        auto project = exampleProject("press");
        PartSelection selection;
        ViewportWidget widget(project.get(), &selection);
        QVERIFY(showAt400x300(widget));
        selection.select({2});
        const QImage onScreen = widget.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        saveScreenshot(onScreen, QStringLiteral("viewport-widget-press"));
        QCOMPARE(onScreen.size(), QSize(400, 300) * widget.devicePixelRatio());

        OffscreenView offscreen(project.get(), &selection);
        QVERIFY(offscreen.isValid());
        const QImage image = offscreen.renderImage(onScreen.size());
        saveScreenshot(image, QStringLiteral("viewport-widget-press-offscreen"));
        const ImageDifference difference = compareImages(onScreen, image, kChannelTolerance);
        QVERIFY2(closeEnough(difference), qPrintable(QStringLiteral("%1% of pixels differ by more than %2")
                                                         .arg(100 * difference.fractionOverTolerance)
                                                         .arg(kChannelTolerance)));
        // Hover through real mouse events picks what the offscreen view's id buffer holds.
        const QPoint centre(200, 150);
        const std::optional<std::uint32_t> expected = offscreen.view().partAt(centre * widget.devicePixelRatio());
        QVERIFY(expected.has_value());
        // Sent to the widget, not through the display's pointer: other tests' windows may cover
        // this one on a shared virtual display.
        QMouseEvent move(QEvent::MouseMove, QPointF(centre), QPointF(widget.mapToGlobal(centre)), Qt::NoButton,
                         Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(&widget, &move);
        QCOMPARE(selection.hovered(), expected);
        QTest::mouseClick(&widget, Qt::LeftButton, Qt::NoModifier, centre);
        QCOMPARE(selection.selected().size(), std::size_t(1));
        QCOMPARE(selection.selected().front(), *expected);
    }

    void aReplacedModelIsFittedIntoView()
    {
        auto project = exampleProject("press");
        PartSelection selection;
        ViewportWidget widget(project.get(), &selection);
        QVERIFY(showAt400x300(widget));
        widget.view().camera().zoomAt(0.1, QPointF(10, 10));  // far off
        model::ProjectData data;
        data.assembly = model::assemblyFromExample(examples::generate("wall"));
        project->reset(std::move(data));
        const model::Assembly& assembly = project->assembly();
        for (const model::Part& part : assembly.parts)
            QVERIFY(widget.view().camera().contains(model::worldBoundingBox(assembly, part)));
        const QImage image = widget.grabFramebuffer();
        saveScreenshot(image, QStringLiteral("viewport-widget-wall"));
        QVERIFY(!image.isNull());
    }

    void actionsCarryTheStandardShortcuts()
    {
        auto project = exampleProject("press");
        PartSelection selection;
        ViewportWidget widget(project.get(), &selection);
        const QList<QAction*> actions = widget.createViewActions(&widget);
        widget.addActions(actions);
        QVERIFY(showAt400x300(widget));
        const auto shortcutOf = [&](const QKeySequence& key) -> QAction* {
            for (QAction* action : actions)
                if (action->shortcuts().contains(key))
                    return action;
            return nullptr;
        };
        for (const QKeySequence& key : {QKeySequence(Qt::Key_F), QKeySequence(Qt::ShiftModifier | Qt::Key_F),
                                        QKeySequence(Qt::Key_1), QKeySequence(Qt::Key_5), QKeySequence(Qt::Key_H),
                                        QKeySequence(Qt::Key_I), QKeySequence(Qt::AltModifier | Qt::Key_H)}) {
            QAction* action = shortcutOf(key);
            QVERIFY2(action, qPrintable(key.toString()));
            QVERIFY(!action->text().isEmpty());
        }
        shortcutOf(QKeySequence(Qt::Key_7))->trigger();  // top
        QVERIFY((widget.view().camera().viewDirection() + project->assembly().up).norm() < 1e-9);
        shortcutOf(QKeySequence(Qt::Key_5))->trigger();
        QCOMPARE(widget.view().camera().projection(), Projection::Orthographic);
        selection.select({0});
        shortcutOf(QKeySequence(Qt::Key_H))->trigger();
        QCOMPARE(widget.view().display(0), PartDisplay::Hidden);
        shortcutOf(QKeySequence(Qt::AltModifier | Qt::Key_H))->trigger();
        QCOMPARE(widget.view().display(0), PartDisplay::Shown);
    }
};

}  // namespace

std::unique_ptr<QObject> makeViewportWidgetTest()
{
    return std::make_unique<ViewportWidgetTest>();
}

}  // namespace unbolt::views::test

#include "viewport_widget_test.moc"
