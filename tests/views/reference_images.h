// Comparing rendered images with checked-in references, shared by the views tests (the 3D
// viewport) and the GUI tests (the main window): UNBOLT_UPDATE_REFERENCES=1 rewrites the
// references; UNBOLT_SCREENSHOT_DIR receives every image compared (and a difference image where
// a comparison fails) for looking at.
#pragma once

#include <QImage>
#include <QString>

namespace unbolt::views::test {

// How two images of one size differ: the largest channel difference and the fraction of
// pixels whose difference exceeds the tolerance.
struct ImageDifference {
    int largestChannelDifference = 0;
    double fractionOverTolerance = 0;
};
ImageDifference compareImages(const QImage& actual, const QImage& expected, int tolerance);

// The comparison the reference tests use: a channel may differ by up to 24 on at most 1% of
// the pixels (antialiasing differences between drivers), nothing more.
constexpr int kChannelTolerance = 24;
constexpr double kAllowedFraction = 0.01;
bool closeEnough(const ImageDifference& difference);

// Saves `image` as <name>.png to the screenshot directory, if one is set.
void saveScreenshot(const QImage& image, const QString& name);

// Compares `actual` with <referenceDirectory>/<name>.png (or rewrites it when
// UNBOLT_UPDATE_REFERENCES=1); false with `message` on a mismatch or a missing reference.
bool matchesReference(const QImage& actual, const QString& referenceDirectory, const QString& name, QString* message);

}  // namespace unbolt::views::test
