// Publishing the planned press: the manual's layout (cover, bill of materials, a grid of steps a
// page), its PDF read back with poppler (page count, step titles and part names as text, pages
// rendered against references), the step pictures as SVG (valid, with vector paths for guides and
// arrows) and PNG, and cancelling an export.
#include "view_fixtures.h"

#include "unbolt/views/manual_printer.h"

#include "unbolt/model/step_authoring.h"
#include "unbolt/views/step_camera.h"

#include <QDir>
#include <QFileInfo>
#include <QPainter>
#include <QProcess>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <set>

namespace unbolt::views::test {
namespace {

// Runs a poppler tool; false if it failed. Its standard output goes to `out`.
bool run(const QString& program, const QStringList& arguments, QString* out = nullptr)
{
    QProcess process;
    process.start(program, arguments);
    if (!process.waitForFinished(60000) || process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0)
        return false;
    if (out)
        *out = QString::fromUtf8(process.readAllStandardOutput());
    return true;
}

// The press with titles and notes on its first two steps, as an author would write them.
std::unique_ptr<model::Project> annotatedPress()
{
    auto planned = plannedExampleProject("press");
    model::ProjectData data = planned->data();
    const model::StepPresentation presentation(data.assembly, *data.sequence, model::PresentationOrder::Disassembly);
    const auto keyOf = [&](std::size_t step) {
        model::StepKey key = data.sequence->steps[presentation.step(step).planStep].parts;
        std::sort(key.begin(), key.end());
        return key;
    };
    data.annotations[keyOf(0)] = {QStringLiteral("Take out the knob"), QStringLiteral("Pull it straight up.")};
    data.annotations[keyOf(1)] = {QStringLiteral("Unscrew the cover screws"), QString()};
    auto project = std::make_unique<model::Project>();
    project->reset(std::move(data));
    return project;
}

// The key of the authored step that presented step `step` belongs to.
model::StepKey authoredKey(const model::ProjectData& data, const model::StepPresentation& presentation,
                           std::size_t step)
{
    const model::AuthoredSequence authored = model::authoredSequence(data);
    return authored.steps[*authored.stepOfPresented(presentation.step(step).planStep)].key;
}

// The annotated press with a callout on the first step's first part.
std::unique_ptr<model::Project> pressWithCallout()
{
    auto project = annotatedPress();
    model::ProjectData data = project->data();
    const model::StepPresentation presentation = manualPresentation(data, model::PresentationOrder::Disassembly);
    const model::StepKey key = authoredKey(data, presentation, 0);
    model::Callout callout;
    callout.part = presentation.step(0).parts.front();
    callout.text = QStringLiteral("Grip here");
    data.stepViews[key].callouts.push_back(callout);
    project->reset(std::move(data));
    return project;
}

class PublishingTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void manualStepsFollowTheAuthorsArrangementTitlesAndTools()
    {
        const auto project = annotatedPress();
        model::ProjectData data = project->data();
        const ManualSettings settings;
        const std::vector<ManualStep> before = manualSteps(data, manualPresentation(data, settings.order));
        QCOMPARE(before.front().title, QStringLiteral("Take out the knob"));
        QVERIFY(before[2].title.startsWith(QStringLiteral("Remove ")));
        QVERIFY(before.front().tools.empty());

        // A hex key on the first step, and its last two steps shown as one.
        const model::AuthoredSequence authored = model::authoredSequence(data);
        data.stepTools[authored.steps.front().key] = {{{model::StepTool::HexKey, QStringLiteral("5 mm")}}, {}};
        const std::size_t last = authored.steps.size() - 1;
        const model::StepEditOutcome merged = model::mergeSteps(data, {last - 1, last});
        QVERIFY2(merged.edits, qPrintable(merged.refusal));
        data.stepEdits = *merged.edits;
        const model::StepPresentation presentation = manualPresentation(data, settings.order);
        const std::vector<ManualStep> after = manualSteps(data, presentation);
        QCOMPARE(after.size(), presentation.size());
        QCOMPARE(after.front().tools.size(), std::size_t(1));
        QCOMPARE(after.front().tools.front().size, QStringLiteral("5 mm"));
        QCOMPARE(after.front().title, QStringLiteral("Take out the knob"));
        // One authored step now holds the parts of both, and the manual shows one step fewer
        // or the same number (when their motions differ, each keeps its own picture).
        model::StepKey both = authored.steps[last - 1].key;
        both.insert(both.end(), authored.steps[last].key.begin(), authored.steps[last].key.end());
        std::sort(both.begin(), both.end());
        const model::AuthoredSequence rearranged = model::authoredSequence(data);
        QCOMPARE(rearranged.steps.size(), authored.steps.size() - 1);
        QVERIFY(std::any_of(rearranged.steps.begin(), rearranged.steps.end(),
                            [&](const model::AuthoredStep& step) { return step.key == both; }));
        QVERIFY(after.size() <= before.size());
    }

    void layoutPutsCoverThenStepsInTheGrid()
    {
        ManualSettings settings;
        settings.columns = 2;
        settings.rows = 3;
        const ManualLayout layout(settings, 13, 5);
        QCOMPARE(layout.pageCount(), std::size_t(1 + 3));  // cover, then 6 + 6 + 1 steps
        QCOMPARE(layout.pages().front().kind, ManualPageKind::Cover);
        QCOMPARE(layout.pages().front().entryCount, std::size_t(5));
        QCOMPARE(layout.pages()[3].steps, std::vector<std::size_t>{12});
        QCOMPARE(layout.pages()[3].number, 4);
        // A4 in points; the cells stay inside the content and apart.
        QVERIFY(std::abs(layout.pageSize().width() - 595.3) < 1.0);
        const QRectF content = layout.contentRect();
        for (std::size_t c = 0; c < 6; ++c) {
            QVERIFY(content.contains(layout.cellRect(c)));
            for (std::size_t d = c + 1; d < 6; ++d)
                QVERIFY(!layout.cellRect(c).intersects(layout.cellRect(d)));
        }
        // Landscape turns the page; a long bill of materials continues on pages of its own.
        settings.orientation = QPageLayout::Landscape;
        const ManualLayout landscape(settings, 2, 200);
        QVERIFY(landscape.pageSize().width() > landscape.pageSize().height());
        QVERIFY(landscape.pageCount() > 2);
        std::size_t entries = 0;
        for (const ManualPage& page : landscape.pages())
            entries += page.entryCount;
        QCOMPARE(entries, std::size_t(200));
        QCOMPARE(landscape.pages()[1].kind, ManualPageKind::Materials);
        QCOMPARE(landscape.pages().back().kind, ManualPageKind::Steps);
    }

    void stepsCarryTitlesNotesAndParts()
    {
        auto project = annotatedPress();
        ManualPrinter printer(project.get(), ManualSettings{});
        const std::vector<ManualStep>& steps = printer.steps();
        QCOMPARE(steps.size(), project->data().sequence->steps.size());
        QCOMPARE(steps[0].title, QStringLiteral("Take out the knob"));
        QCOMPARE(steps[0].notes, QStringLiteral("Pull it straight up."));
        QCOMPARE(steps[1].title, QStringLiteral("Unscrew the cover screws"));
        // Unannotated steps say what they do.
        QVERIFY(steps[2].title.startsWith(QStringLiteral("Remove ")));
        int listed = 0;
        for (const ManualPartEntry& entry : steps[1].parts)
            listed += entry.count;
        QCOMPARE(std::size_t(listed), printer.presentation().step(1).parts.size());
        // The bill of materials counts every part once.
        int total = 0;
        for (const ManualPartEntry& entry : printer.materials())
            total += entry.count;
        QCOMPARE(std::size_t(total), project->assembly().parts.size());
        QVERIFY(printer.materials().size() < project->assembly().parts.size());  // screws and washers repeat
    }

    void pdfHoldsThePagesTitlesAndPartNames()
    {
        auto project = annotatedPress();
        ManualSettings settings;
        settings.title = QStringLiteral("Press");
        ManualPrinter printer(project.get(), settings);
        QVERIFY(printer.canRenderPictures());
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("press-manual.pdf"));
        printer.writePdf(pdf);
        if (const QString shots = qEnvironmentVariable("UNBOLT_SCREENSHOT_DIR"); !shots.isEmpty()) {
            QDir().mkpath(shots);
            QFile::remove(QDir(shots).filePath(QStringLiteral("press-manual.pdf")));
            QFile::copy(pdf, QDir(shots).filePath(QStringLiteral("press-manual.pdf")));
        }

        QString info;
        QVERIFY(run(QStringLiteral("pdfinfo"), {pdf}, &info));
        const QRegularExpressionMatch pages = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
        QVERIFY2(pages.hasMatch(), qPrintable(info));
        const std::size_t steps = printer.steps().size();
        QCOMPARE(pages.captured(1).toInt(), int(1 + (steps + 3) / 4));
        QVERIFY(info.contains(QStringLiteral("A4")) || info.contains(QStringLiteral("595")));

        QString text;
        QVERIFY(run(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")}, &text));
        for (const char* expected :
             {"Press", "Disassembly instructions", "Bill of materials", "Take out the knob", "Pull it straight up.",
              "Unscrew the cover screws", "base plate", "cap screw M8x143", "washer M8", "Page 2 of"})
            QVERIFY2(text.contains(QLatin1String(expected)), expected);

        // The pages render; the cover and the first steps page match their references.
        const QString prefix = dir.filePath(QStringLiteral("page"));
        QVERIFY(run(QStringLiteral("pdftoppm"),
                    {QStringLiteral("-r"), QStringLiteral("50"), QStringLiteral("-png"), pdf, prefix}));
        const QStringList images = QDir(dir.path()).entryList({QStringLiteral("page-*.png")}, QDir::Files, QDir::Name);
        QCOMPARE(images.size(), pages.captured(1).toInt());
        QString failed;
        for (int page = 0; page < 2; ++page) {
            const QImage image = QImage(dir.filePath(images[page])).convertToFormat(QImage::Format_RGB32);
            QVERIFY(!image.isNull());
            QString message;
            if (!matchesReference(image, QStringLiteral("press-manual-page-%1").arg(page + 1), &message))
                failed += message + QLatin1Char('\n');
        }
        saveScreenshot(printer.pageImage(0, 110), QStringLiteral("press-manual-cover"));
        saveScreenshot(printer.pageImage(1, 110), QStringLiteral("press-manual-steps"));
        QVERIFY2(failed.isEmpty(), qPrintable(failed));
    }

    void svgAndPngWriteOneFilePerStep()
    {
        auto project = annotatedPress();
        ManualPrinter printer(project.get(), ManualSettings{});
        QTemporaryDir dir;
        const QStringList svgs =
            printer.writeStepImages(dir.filePath(QStringLiteral("svg")), ManualPrinter::ImageFormat::Svg, 96);
        QCOMPARE(std::size_t(svgs.size()), printer.steps().size());
        QCOMPARE(QFileInfo(svgs.front()).fileName(), QStringLiteral("step-01.svg"));
        std::size_t stepsWithGuides = 0;
        for (const QString& path : svgs) {
            QVERIFY2(QSvgRenderer(path).isValid(), qPrintable(path));
            QFile file(path);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QXmlStreamReader xml(&file);
            std::multiset<QString> elements;
            std::vector<QString> strokes;  // of the enclosing groups: QSvgGenerator puts the pen there
            int guides = 0, arrows = 0;
            while (!xml.atEnd()) {
                const QXmlStreamReader::TokenType token = xml.readNext();
                if (token == QXmlStreamReader::StartElement) {
                    elements.insert(xml.name().toString());
                    if (xml.name() == QLatin1String("g"))
                        strokes.push_back(xml.attributes().value(QLatin1String("stroke")).toString());
                    if (xml.name() == QLatin1String("polyline") && !strokes.empty()) {
                        guides += strokes.back() == QLatin1String("#2d3c55");
                        arrows += strokes.back() == QLatin1String("#cd2823");
                    }
                } else if (token == QXmlStreamReader::EndElement && xml.name() == QLatin1String("g")) {
                    strokes.pop_back();
                }
            }
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QVERIFY(elements.count(QStringLiteral("image")) >= 1);  // the shaded parts
            QVERIFY(elements.count(QStringLiteral("text")) >= 2);   // number and title as text
            // The dashed guide and the arrows' shafts as vector polylines in their colours, not pixels.
            if (guides >= 1 && arrows >= 1)
                ++stepsWithGuides;
        }
        QCOMPARE(stepsWithGuides, std::size_t(svgs.size()));
        // Drawn back by Qt's SVG renderer, for looking at.
        QImage drawn(QSize(840, 680), QImage::Format_RGB32);
        drawn.fill(Qt::white);
        {
            QPainter painter(&drawn);
            QSvgRenderer(svgs.front()).render(&painter);
        }
        saveScreenshot(drawn, QStringLiteral("press-step-01-svg"));
        // The first step's title is in its SVG as text.
        QFile first(svgs.front());
        QVERIFY(first.open(QIODevice::ReadOnly));
        QVERIFY(first.readAll().contains("Take out the knob"));

        const QStringList pngs =
            printer.writeStepImages(dir.filePath(QStringLiteral("png")), ManualPrinter::ImageFormat::Png, 100);
        QCOMPARE(pngs.size(), svgs.size());
        const QImage png(pngs.front());
        QCOMPARE(png.size(), QSize(583, 472));  // the step sheet at 100 dpi
        saveScreenshot(png, QStringLiteral("press-step-01"));
        QString message;
        QVERIFY2(matchesReference(png.convertToFormat(QImage::Format_RGB32), QStringLiteral("press-step-01"), &message),
                 qPrintable(message));
    }

    // Without a saved camera a step's picture frames its moving parts, where they start and
    // where they end, from the default direction: every one of them inside the picture.
    void theDefaultStepCameraFramesTheMovingParts()
    {
        auto project = annotatedPress();
        const model::ProjectData& data = project->data();
        const model::StepPresentation presentation = manualPresentation(data, model::PresentationOrder::Disassembly);
        SequenceRenderer renderer(project.get());
        QVERIFY(renderer.isValid());
        const QSize size(400, 300);
        bool closerThanTheWhole = false;
        for (std::size_t i = 0; i < presentation.size(); ++i) {
            const SequencePicture picture = stepPicture(data.assembly, presentation, i, data.stepDisplay, {});
            renderer.view().resize(size);
            const gpu::BoundingBox framing = defaultStepFraming(presentation, i, picture.bounds);
            renderer.showStep(std::nullopt, framing);
            renderer.stage(picture);  // the depth range takes in what the picture draws, as a render does
            const Camera& camera = renderer.view().camera();
            const model::PresentedStep& step = presentation.step(i);
            for (std::uint32_t part : step.parts) {
                const gpu::BoundingBox box = model::worldBoundingBox(data.assembly, data.assembly.parts[part]);
                QVERIFY2(camera.contains(box), qPrintable(QStringLiteral("step %1 at rest").arg(i + 1)));
                const gpu::BoundingBox moved{box.min + step.separated, box.max + step.separated};
                QVERIFY2(camera.contains(moved), qPrintable(QStringLiteral("step %1 separated").arg(i + 1)));
            }
            closerThanTheWhole |= framing.diagonal() < 0.9 * picture.bounds.diagonal();
        }
        QVERIFY(closerThanTheWhole);  // small steps are shown closer than the whole picture
    }

    // A saved camera turns into the same camera again, and a page shows the step through it.
    void aSavedStepCameraIsWhatThePageShows()
    {
        Camera camera;
        camera.setOrientation(Eigen::Vector3d(1, -2, 0.5), Eigen::Vector3d(0, 0, 1));
        camera.setPivot(Eigen::Vector3d(0.3, 0.2, -0.1));
        camera.setDistance(2.5);
        camera.setVerticalFieldOfView(0.5);
        camera.setProjection(Projection::Orthographic);
        const model::StepCamera saved = stepCamera(camera);
        Camera restored;
        applyStepCamera(restored, saved);
        QVERIFY((restored.eye() - camera.eye()).norm() < 1e-12);
        QVERIFY((restored.upVector() - camera.upVector()).norm() < 1e-12);
        QCOMPARE(restored.projection(), Projection::Orthographic);
        QCOMPARE(restored.verticalFieldOfView(), 0.5);

        auto project = annotatedPress();
        const QImage framed = ManualPrinter(project.get(), ManualSettings{}).stepImage(0, 60);
        model::ProjectData data = project->data();
        const model::StepPresentation presentation = manualPresentation(data, model::PresentationOrder::Disassembly);
        model::StepCamera top;
        top.pivot = 0.5 * (presentation.step(0).bounds.min + presentation.step(0).bounds.max);
        top.back = data.assembly.up;
        top.up = data.assembly.up.unitOrthogonal();
        top.distance = 3 * model::worldBoundingBox(data.assembly).diagonal();
        data.stepViews[authoredKey(data, presentation, 0)].camera = top;
        project->reset(std::move(data));
        ManualPrinter printer(project.get(), ManualSettings{});
        QCOMPARE(printer.steps().front().camera, std::optional<model::StepCamera>(top));
        QVERIFY(printer.stepImage(0, 60) != framed);
    }

    // A callout is a label with a leader line to its part: the picture shows it, and the PDF
    // and the SVG hold its text as text and its line as a path.
    void calloutsAppearInPicturesPdfAndSvg()
    {
        auto plain = annotatedPress();
        auto labelled = pressWithCallout();
        ManualPrinter withCallout(labelled.get(), ManualSettings{});
        QCOMPARE(withCallout.steps().front().callouts.size(), std::size_t(1));
        const QImage without = ManualPrinter(plain.get(), ManualSettings{}).stepImage(0, 100);
        const QImage with = withCallout.stepImage(0, 100);
        QCOMPARE(with.size(), without.size());
        const ImageDifference difference = compareImages(with, without, kChannelTolerance);
        QVERIFY(difference.fractionOverTolerance > 0.001);
        saveScreenshot(with, QStringLiteral("press-step-01-callout"));
        QString message;
        QVERIFY2(matchesReference(with.convertToFormat(QImage::Format_RGB32), QStringLiteral("press-step-01-callout"),
                                  &message),
                 qPrintable(message));

        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("callout.pdf"));
        withCallout.writePdf(pdf);
        QString text;
        QVERIFY(run(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")}, &text));
        QVERIFY2(text.contains(QStringLiteral("Grip here")), qPrintable(text));

        const QStringList svgs =
            withCallout.writeStepImages(dir.filePath(QStringLiteral("svg")), ManualPrinter::ImageFormat::Svg, 96);
        QFile file(svgs.front());
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        std::vector<QString> strokes;
        bool calloutText = false;
        int calloutPaths = 0;
        while (!xml.atEnd()) {
            const QXmlStreamReader::TokenType token = xml.readNext();
            if (token == QXmlStreamReader::StartElement) {
                if (xml.name() == QLatin1String("g"))
                    strokes.push_back(xml.attributes().value(QLatin1String("stroke")).toString());
                if (xml.name() == QLatin1String("path") && !strokes.empty() &&
                    strokes.back() == QLatin1String("#146991"))
                    ++calloutPaths;
                if (xml.name() == QLatin1String("text"))
                    calloutText |= xml.readElementText(QXmlStreamReader::IncludeChildElements)
                                       .contains(QStringLiteral("Grip here"));
            } else if (token == QXmlStreamReader::EndElement && xml.name() == QLatin1String("g")) {
                strokes.pop_back();
            }
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(calloutText);
        QVERIFY(calloutPaths >= 1);  // the leader line (and the label's box) as vector paths
    }

    // The display settings change what a step's picture draws.
    void displaySettingsChangeTheStepPicture()
    {
        auto project = annotatedPress();
        const model::ProjectData& data = project->data();
        const model::StepPresentation presentation = manualPresentation(data, model::PresentationOrder::Disassembly);
        const std::size_t index = 2;  // something has been taken out before it
        const model::StepDisplay standard;
        const SequencePicture normal = stepPicture(data.assembly, presentation, index, standard, {});
        QVERIFY(!normal.faded.empty());
        QVERIFY(normal.emphasised.empty());
        model::StepDisplay display;
        display.highlightMoving = true;
        display.context = model::ContextDisplay::Hidden;
        display.removed = model::RemovedDisplay::Ghosted;
        display.fadedOpacity = 0.5;
        const SequencePicture changed = stepPicture(data.assembly, presentation, index, display, {});
        QCOMPARE(changed.emphasised, presentation.step(index).parts);
        QCOMPARE(changed.fadedOpacity, 0.5);
        for (std::uint32_t p : normal.faded)
            QVERIFY(!changed.poses[p].present);  // the parts that stay: hidden
        std::size_t ghosts = 0;
        for (std::uint32_t p : changed.faded) {
            QVERIFY(!normal.poses[p].present);  // the parts already out: ghosted where they were
            QVERIFY(changed.poses[p].present && changed.poses[p].offset.isZero());
            ++ghosts;
        }
        QVERIFY(ghosts >= 1);
        SequenceRenderer renderer(project.get());
        renderer.view().resize(QSize(320, 240));
        renderer.frame(normal.bounds);
        const QImage a = renderer.render(normal, QSize(320, 240));
        const QImage b = renderer.render(changed, QSize(320, 240));
        QVERIFY(a != b);
    }

    void cancellingLeavesNoFile()
    {
        auto project = annotatedPress();
        ManualPrinter printer(project.get(), ManualSettings{});
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("cancelled.pdf"));
        gpu::TaskControl control;
        int reports = 0;
        control.setProgressCallback([&](double, std::string_view) {
            if (++reports == 2)
                control.requestCancel();
        });
        QVERIFY_THROWS_EXCEPTION(gpu::Cancelled, printer.writePdf(pdf, &control));
        QVERIFY(!QFileInfo::exists(pdf));
        QCOMPARE(reports, 2);
        QVERIFY_THROWS_EXCEPTION(gpu::Cancelled,
                                 printer.writeStepImages(dir.filePath(QStringLiteral("svg")),
                                                         ManualPrinter::ImageFormat::Svg, 96, &control));
    }
};

}  // namespace
}  // namespace unbolt::views::test

QTEST_MAIN(unbolt::views::test::PublishingTest)
#include "publishing_test.moc"
