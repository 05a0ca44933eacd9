// What the GUI tests share: generated example models written to glTF, coarse preprocessing
// settings so a test preprocesses in moments, waiting for the background plan, screenshots
// to $UNBOLT_SCREENSHOT_DIR, and answering the modal message boxes a step opens.
#pragma once

#include "main_window.h"
#include "unbolt/examples/generators.h"

#include <QString>
#include <QTemporaryDir>

#include <memory>

namespace unbolt::test {

// The generated example `kind` (press, interlock, container, …) at its defaults, as
// <kind>.glb in `dir`.
QString writeExample(const QTemporaryDir& dir, const char* kind);
// The same with the generator's parameters (e.g. a smaller tower).
QString writeExample(const QTemporaryDir& dir, const char* kind, const examples::Parameters& parameters);
// Sets preprocessing settings coarse enough for a test (an undoable edit of the project).
void useCoarsePreprocessing(app::MainWindow& window);
// A shown 1440 × 900 window with the example imported, preprocessed coarsely and planned;
// null if any of that failed.
std::unique_ptr<app::MainWindow> plannedWindow(const QTemporaryDir& dir, const char* kind,
                                               const examples::Parameters& parameters = {});
// Waits for the background plan (and installs it); false if it failed.
bool waitForPlan(app::MainWindow& window);
void saveScreenshot(QWidget& widget, const QString& name);
// Presses `button` (a QMessageBox::StandardButton) in the next message box that shows.
void answerNextMessageBox(int button);

}  // namespace unbolt::test
