// Comparing rendered images with checked-in references (see reference_images.h).
#include "reference_images.h"

#include <QDir>

#include <algorithm>
#include <cstdlib>

namespace unbolt::views::test {

ImageDifference compareImages(const QImage& actual, const QImage& expected, int tolerance)
{
    ImageDifference difference;
    if (actual.size() != expected.size()) {
        difference.largestChannelDifference = 255;
        difference.fractionOverTolerance = 1.0;
        return difference;
    }
    const QImage a = actual.convertToFormat(QImage::Format_RGB32);
    const QImage b = expected.convertToFormat(QImage::Format_RGB32);
    long long over = 0;
    for (int y = 0; y < a.height(); ++y) {
        const auto* rowA = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* rowB = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            const int d =
                std::max({std::abs(qRed(rowA[x]) - qRed(rowB[x])), std::abs(qGreen(rowA[x]) - qGreen(rowB[x])),
                          std::abs(qBlue(rowA[x]) - qBlue(rowB[x]))});
            difference.largestChannelDifference = std::max(difference.largestChannelDifference, d);
            if (d > tolerance)
                ++over;
        }
    }
    difference.fractionOverTolerance = double(over) / double(std::max<long long>(1, 1LL * a.width() * a.height()));
    return difference;
}

bool closeEnough(const ImageDifference& difference)
{
    return difference.fractionOverTolerance <= kAllowedFraction;
}

void saveScreenshot(const QImage& image, const QString& name)
{
    const QString dir = qEnvironmentVariable("UNBOLT_SCREENSHOT_DIR");
    if (dir.isEmpty())
        return;
    QDir().mkpath(dir);
    image.save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

namespace {

// Black where the images agree within the tolerance, red where they do not.
QImage differenceImage(const QImage& actual, const QImage& expected)
{
    QImage result(actual.size(), QImage::Format_RGB32);
    result.fill(Qt::black);
    if (actual.size() != expected.size())
        return result;
    for (int y = 0; y < actual.height(); ++y)
        for (int x = 0; x < actual.width(); ++x) {
            const QRgb a = actual.pixel(x, y);
            const QRgb b = expected.pixel(x, y);
            const int d =
                std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
            if (d > kChannelTolerance)
                result.setPixel(x, y, qRgb(255, 0, 0));
        }
    return result;
}

}  // namespace

bool matchesReference(const QImage& actual, const QString& referenceDirectory, const QString& name, QString* message)
{
    saveScreenshot(actual, name);
    const QString path = referenceDirectory + QLatin1Char('/') + name + QStringLiteral(".png");
    if (qEnvironmentVariable("UNBOLT_UPDATE_REFERENCES") == QStringLiteral("1")) {
        QDir().mkpath(referenceDirectory);
        return actual.save(path);
    }
    const QImage expected(path);
    if (expected.isNull()) {
        *message = QStringLiteral("no reference %1 (run with UNBOLT_UPDATE_REFERENCES=1)").arg(path);
        return false;
    }
    const ImageDifference difference = compareImages(actual, expected, kChannelTolerance);
    if (closeEnough(difference))
        return true;
    saveScreenshot(differenceImage(actual, expected), name + QStringLiteral("-difference"));
    *message = QStringLiteral("%1 differs from its reference: %2% of pixels by more than %3 (largest %4)")
                   .arg(name)
                   .arg(100.0 * difference.fractionOverTolerance, 0, 'f', 2)
                   .arg(kChannelTolerance)
                   .arg(difference.largestChannelDifference);
    return false;
}

}  // namespace unbolt::views::test
