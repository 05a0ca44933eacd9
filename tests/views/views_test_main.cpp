// Runs every test class of the views tests in one QApplication (the widget test needs one;
// the offscreen ones need a QGuiApplication with OpenGL).
#include <QApplication>
#include <QObject>
#include <QTest>

#include <memory>
#include <vector>

namespace unbolt::views::test {
std::unique_ptr<QObject> makeCameraTest();
std::unique_ptr<QObject> makeRenderMeshTest();
std::unique_ptr<QObject> makeViewportRenderTest();
std::unique_ptr<QObject> makeViewportPickingTest();
std::unique_ptr<QObject> makeViewportWidgetTest();
}  // namespace unbolt::views::test

int main(int argc, char** argv)
{
    QApplication application(argc, argv);
    using namespace unbolt::views::test;
    std::vector<std::unique_ptr<QObject>> tests;
    tests.push_back(makeCameraTest());
    tests.push_back(makeRenderMeshTest());
    tests.push_back(makeViewportRenderTest());
    tests.push_back(makeViewportPickingTest());
    tests.push_back(makeViewportWidgetTest());
    int failures = 0;
    for (const auto& test : tests)
        failures += QTest::qExec(test.get(), argc, argv);
    return failures == 0 ? 0 : 1;
}
