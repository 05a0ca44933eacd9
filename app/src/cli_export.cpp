// unbolt-cli export: the manual as PDF, one picture per step as SVG or PNG, the sequence as an
// animated glTF or as the sequence JSON (DESIGN.md §7), the interactive web manual, headless. A model is preprocessed
// and planned first, as `plan` does; a project without a sequence is planned. Progress goes to stderr; Ctrl+C cancels
// between pages through the TaskControl the exporters take.
#include "cli_command.h"

#include "unbolt/model/gltf_writer.h"
#include "unbolt/model/planning_context.h"
#include "unbolt/model/sequence_json.h"
#include "unbolt/model/step_presentation.h"
#include "unbolt/model/web_manual.h"

#ifdef UNBOLT_CLI_PAGES
#include "unbolt/model/project.h"
#include "unbolt/views/manual_printer.h"
#endif

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTextStream>

#include <csignal>
#include <optional>

namespace unbolt::app {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::app::Cli", text);
}

struct ExportRequest {
    QString pdf, svg, png, gltf, json, html;
    bool any() const
    {
        return !pdf.isEmpty() || !svg.isEmpty() || !png.isEmpty() || !gltf.isEmpty() || !json.isEmpty() ||
               !html.isEmpty();
    }
    bool needsPictures() const { return !pdf.isEmpty() || !svg.isEmpty() || !png.isEmpty(); }
};

bool knownPageSize(const QString& name)
{
    static const QStringList known{QStringLiteral("a4"), QStringLiteral("a3"), QStringLiteral("a5"),
                                   QStringLiteral("letter"), QStringLiteral("legal")};
    return known.contains(name.toLower());
}

#ifdef UNBOLT_CLI_PAGES
QPageSize pageSizeNamed(const QString& name)
{
    const QString n = name.toLower();
    if (n == QLatin1String("a4"))
        return QPageSize(QPageSize::A4);
    if (n == QLatin1String("a3"))
        return QPageSize(QPageSize::A3);
    if (n == QLatin1String("a5"))
        return QPageSize(QPageSize::A5);
    if (n == QLatin1String("letter"))
        return QPageSize(QPageSize::Letter);
    if (n == QLatin1String("legal"))
        return QPageSize(QPageSize::Legal);
    return QPageSize(QPageSize::A4);
}
#endif

// "2x3": columns and rows, each 1 to 6.
std::optional<std::pair<int, int>> parseGrid(const QString& text)
{
    const QStringList fields = text.toLower().split(QLatin1Char('x'));
    if (fields.size() != 2)
        return std::nullopt;
    bool ok1 = false, ok2 = false;
    const int columns = fields[0].toInt(&ok1);
    const int rows = fields[1].toInt(&ok2);
    if (!ok1 || !ok2 || columns < 1 || rows < 1 || columns > 6 || rows > 6)
        return std::nullopt;
    return std::pair{columns, rows};
}

gpu::TaskControl* g_running = nullptr;  // what Ctrl+C cancels

void cancelOnInterrupt(int)
{
    if (g_running)
        g_running->requestCancel();
}

// One line per tenth of the way.
gpu::TaskControl::ProgressCallback progressPrinter(const QString& what)
{
    return [what, last = -1](double fraction, std::string_view) mutable {
        const int tenth = int(fraction * 10.0);
        if (tenth == last)
            return;
        last = tenth;
        QTextStream(stderr) << tr("export: %1 %2%\n").arg(what).arg(tenth * 10);
    };
}

// The web manual needs no OpenGL: the browser draws it.
int exportWebManual(const model::ProjectData& contents, const QString& folder, const QString& title,
                    model::PresentationOrder order)
{
    model::WebManualSettings settings;
    settings.title = title;
    settings.initialOrder = order;
    gpu::TaskControl control;
    control.setProgressCallback(progressPrinter(QStringLiteral("HTML")));
    g_running = &control;
    const auto previous = std::signal(SIGINT, cancelOnInterrupt);
    int status = ExitSuccess;
    try {
        model::writeWebManual(contents, folder, settings, &control);
        QTextStream(stderr)
            << tr("export: wrote the web manual %1\n").arg(QDir(folder).filePath(QStringLiteral("index.html")));
    } catch (const gpu::Cancelled&) {
        QTextStream(stderr) << tr("export: cancelled\n");
        status = ExitFailure;
    } catch (const model::WebManualError& error) {
        status = badInput(QStringLiteral("export: ") + QString::fromUtf8(error.what()));
    }
    std::signal(SIGINT, previous);
    g_running = nullptr;
    return status;
}

}  // namespace

int runExportCommand(const QStringList& arguments)
{
    PreprocessOptions options;
    QString path, title;
    ExportRequest request;
    model::PresentationOrder order = model::PresentationOrder::Disassembly;
    QString pageSize;
    bool landscape = false;
    std::pair<int, int> grid{0, 0};  // columns, rows; 0: the default
    int dpi = 300;
    const QString usage = tr("export: usage: unbolt-cli export MODEL|PROJECT [--pdf FILE] [--svg DIR] [--png DIR] "
                             "[--gltf FILE.glb|.gltf] [--json FILE] [--html DIR] [--order disassembly|assembly] "
                             "[--page-size A4|A3|A5|Letter|Legal] [--landscape] [--grid COLUMNSxROWS] [--dpi N] "
                             "[--manual-title TEXT]");
    try {
        for (qsizetype i = 0; i < arguments.size(); ++i) {
            if (parsePreprocessOption(arguments, i, options))
                continue;
            const QString& a = arguments[i];
            const auto value = [&](const char* what) {
                if (++i == arguments.size())
                    throw tr("%1 needs a value").arg(QLatin1String(what));
                return arguments[i];
            };
            if (a == QLatin1String("--pdf")) {
                request.pdf = value("--pdf");
            } else if (a == QLatin1String("--svg")) {
                request.svg = value("--svg");
            } else if (a == QLatin1String("--png")) {
                request.png = value("--png");
            } else if (a == QLatin1String("--gltf")) {
                request.gltf = value("--gltf");
            } else if (a == QLatin1String("--json")) {
                request.json = value("--json");
            } else if (a == QLatin1String("--html")) {
                request.html = value("--html");
            } else if (a == QLatin1String("--order")) {
                const QString o = value("--order");
                if (o == QLatin1String("assembly"))
                    order = model::PresentationOrder::Assembly;
                else if (o != QLatin1String("disassembly"))
                    throw tr("--order is disassembly or assembly");
            } else if (a == QLatin1String("--page-size")) {
                pageSize = value("--page-size");
                if (!knownPageSize(pageSize))
                    throw tr("--page-size is A4, A3, A5, Letter or Legal");
            } else if (a == QLatin1String("--landscape")) {
                landscape = true;
            } else if (a == QLatin1String("--grid")) {
                const std::optional<std::pair<int, int>> parsed = parseGrid(value("--grid"));
                if (!parsed)
                    throw tr("--grid takes COLUMNSxROWS, each 1 to 6, such as 2x2");
                grid = *parsed;
            } else if (a == QLatin1String("--dpi")) {
                bool ok = false;
                dpi = value("--dpi").toInt(&ok);
                if (!ok || dpi < 36 || dpi > 1200)
                    throw tr("--dpi takes a resolution from 36 to 1200");
            } else if (a == QLatin1String("--manual-title")) {
                title = value("--manual-title");
            } else if (a.startsWith(QLatin1Char('-'))) {
                throw tr("unknown option \"%1\"").arg(a);
            } else if (path.isEmpty()) {
                path = a;
            } else {
                throw tr("more than one model given");
            }
        }
    } catch (const QString& message) {
        return badInput(QStringLiteral("export: ") + message);
    }
    if (path.isEmpty() || !request.any())
        return badInput(usage);
#ifndef UNBOLT_CLI_PAGES
    if (request.needsPictures())
        return badInput(
            tr("export: this unbolt-cli was built without the GUI libraries: only --gltf, --json and --html"));
#endif

    std::optional<model::ProjectData> opened = openForCommand(path, options);
    if (!opened)
        return ExitBadInput;
    model::ProjectData& contents = *opened;
    if (!contents.sequence) {
        if (!contents.blocking)
            return badInput(tr("export: %1 has no blocking data to plan with (preprocess it)").arg(path));
        QTextStream(stderr) << tr("export: planning the sequence\n");
        const model::PlanningContext context(contents.assembly, *contents.blocking);
        try {
            contents.sequence = context.planner().plan(contents.planConstraints());
        } catch (const model::PlanConstraintError& error) {
            return badInput(QStringLiteral("export: ") + QString::fromUtf8(error.what()));
        }
    }
    const model::Assembly& assembly = contents.assembly;
    if (!request.json.isEmpty()) {
        try {
            model::writeSequenceJson(request.json, assembly, *contents.sequence);
        } catch (const model::ProjectFileError& error) {
            return badInput(QString::fromUtf8(error.what()));
        }
        QTextStream(stderr) << tr("export: wrote %1\n").arg(request.json);
    }
    if (!request.gltf.isEmpty()) {
        try {
            model::writeAnimatedGltf(assembly, model::StepPresentation(assembly, *contents.sequence, order),
                                     request.gltf);
        } catch (const model::ExportError& error) {
            return badInput(QString::fromUtf8(error.what()));
        }
        QTextStream(stderr) << tr("export: wrote %1\n").arg(request.gltf);
    }
    const QString manualTitle = title.isEmpty() ? QFileInfo(path).completeBaseName() : title;
    if (!request.html.isEmpty()) {
        if (const int status = exportWebManual(contents, request.html, manualTitle, order); status != ExitSuccess)
            return status;
    }
#ifdef UNBOLT_CLI_PAGES
    if (request.needsPictures()) {
        views::ManualSettings settings;
        settings.title = manualTitle;
        settings.order = order;
        settings.dpi = dpi;
        if (!pageSize.isEmpty())
            settings.pageSize = pageSizeNamed(pageSize);
        if (landscape)
            settings.orientation = QPageLayout::Landscape;
        if (grid.first > 0) {
            settings.columns = grid.first;
            settings.rows = grid.second;
        }
        model::Project project;
        project.reset(std::move(contents));
        views::ManualPrinter printer(&project, settings);
        if (!printer.canRenderPictures()) {
            QTextStream(stderr) << tr("export: no OpenGL for the pictures (without a display, run it under "
                                      "xvfb-run)\n");
            return ExitFailure;
        }
        gpu::TaskControl control;
        g_running = &control;
        const auto previous = std::signal(SIGINT, cancelOnInterrupt);
        try {
            if (!request.pdf.isEmpty()) {
                control.setProgressCallback(progressPrinter(QStringLiteral("PDF")));
                printer.writePdf(request.pdf, &control);
                QTextStream(stderr)
                    << tr("export: wrote %1 (%2 pages)\n").arg(request.pdf).arg(printer.layout().pageCount());
            }
            const std::pair<QString, views::ManualPrinter::ImageFormat> folders[] = {
                {request.svg, views::ManualPrinter::ImageFormat::Svg},
                {request.png, views::ManualPrinter::ImageFormat::Png}};
            for (const auto& [folder, format] : folders) {
                if (folder.isEmpty())
                    continue;
                control.setProgressCallback(progressPrinter(
                    format == views::ManualPrinter::ImageFormat::Svg ? QStringLiteral("SVG") : QStringLiteral("PNG")));
                const QStringList files = printer.writeStepImages(folder, format, std::min(dpi, 150), &control);
                QTextStream(stderr) << tr("export: wrote %1 files to %2\n").arg(files.size()).arg(folder);
            }
        } catch (const gpu::Cancelled&) {
            std::signal(SIGINT, previous);
            g_running = nullptr;
            QTextStream(stderr) << tr("export: cancelled\n");
            return ExitFailure;
        } catch (const views::ManualExportError& error) {
            std::signal(SIGINT, previous);
            g_running = nullptr;
            return badInput(QString::fromUtf8(error.what()));
        }
        std::signal(SIGINT, previous);
        g_running = nullptr;
    }
#else
    Q_UNUSED(pageSize);
    Q_UNUSED(landscape);
    Q_UNUSED(grid);
    Q_UNUSED(dpi);
#endif
    return ExitSuccess;
}

}  // namespace unbolt::app
