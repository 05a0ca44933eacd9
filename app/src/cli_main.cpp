// unbolt-cli: the headless front end (DESIGN.md §7).
#include "cli_command.h"

#include <QCoreApplication>
#include <QTextStream>

#ifdef UNBOLT_CLI_PAGES
#include <QGuiApplication>
#endif

#include <cstring>
#include <exception>
#include <memory>

namespace {

QString usage()
{
    return QCoreApplication::translate(
        "unbolt::app::Cli",
        "Usage: unbolt-cli COMMAND [options]\n"
        "\n"
        "Commands:\n"
        "  info MODEL [--json]                     parts, triangles, geometries, bounds, warnings\n"
        "                                          STEP, IGES, BREP: [--deflection D|P%] [--angular-deflection A]\n"
        "                                          LDraw: [--ldraw-library DIR] (parts not embedded in the model)\n"
        "  generate KIND [--PARAM VALUE] -o FILE   write a generated example assembly as glTF\n"
        "  generate --list                         list the example kinds and their parameters\n"
        "  preprocess MODEL -o PROJECT.unbolt      compute the blocking data: [--backend auto|cpu|cuda]\n"
        "                                          [--erosion E] [--broad R|off] [--no-catalog] [--no-filter]\n"
        "  blockers MODEL|PROJECT --part I --direction X,Y,Z [--json]\n"
        "                                          what blocks a part's motion along a sampled direction\n"
        "  stats MODEL|PROJECT                     catalog, exhaustion, primitives, T_prep\n"
        "  plan MODEL|PROJECT [--targets IDS] [--base I] [--local-only] [--json FILE]\n"
        "                                          a disassembly sequence (exit 3: a target is out of reach)\n"
        "  recurrences MODEL|PROJECT --parts IDS [--tolerance T] [--json FILE] [--apply -o OUT.unbolt]\n"
        "                                          every instance of the selection's constellation\n"
        "  split-stack MODEL|PROJECT --separators IDS [--json FILE] [--apply -o OUT.unbolt]\n"
        "                                          the partitions between and beyond the separators\n"
        "  export MODEL|PROJECT [--pdf FILE] [--svg DIR] [--png DIR] [--gltf FILE] [--json FILE] [--html DIR]\n"
        "                                          the manual, step pictures, animated glTF, sequence JSON,\n"
        "                                          web manual:\n"
        "                                          [--order disassembly|assembly] [--page-size A4|Letter|…]\n"
        "                                          [--landscape] [--grid 2x2] [--dpi N] [--manual-title TEXT]\n"
        "\n"
        "Exit status: 0 success, 2 bad input, 3 target unreachable, 1 anything else.\n");
}

}  // namespace

int main(int argc, char** argv)
{
    // Export draws pages and pictures: it needs a GUI application (fonts, OpenGL). Without a
    // display it runs on the offscreen platform (glTF and JSON; pictures want xvfb-run).
    std::unique_ptr<QCoreApplication> application;
#ifdef UNBOLT_CLI_PAGES
    if (argc > 1 && std::strcmp(argv[1], "export") == 0) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
            qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        application = std::make_unique<QGuiApplication>(argc, argv);
    }
#endif
    if (!application)
        application = std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("unbolt-cli"));
    QCoreApplication::setApplicationVersion(QStringLiteral(UNBOLT_VERSION));
    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    if (arguments.isEmpty() || arguments.front() == QLatin1String("--help") ||
        arguments.front() == QLatin1String("-h")) {
        QTextStream(arguments.isEmpty() ? stderr : stdout) << usage();
        return arguments.isEmpty() ? unbolt::app::ExitBadInput : unbolt::app::ExitSuccess;
    }
    if (arguments.front() == QLatin1String("--version")) {
        QTextStream(stdout) << "unbolt-cli " << UNBOLT_VERSION << '\n';
        return unbolt::app::ExitSuccess;
    }
    const QString command = arguments.takeFirst();
    try {
        if (command == QLatin1String("info"))
            return unbolt::app::runInfoCommand(arguments);
        if (command == QLatin1String("generate"))
            return unbolt::app::runGenerateCommand(arguments);
        if (command == QLatin1String("preprocess"))
            return unbolt::app::runPreprocessCommand(arguments);
        if (command == QLatin1String("blockers"))
            return unbolt::app::runBlockersCommand(arguments);
        if (command == QLatin1String("stats"))
            return unbolt::app::runStatsCommand(arguments);
        if (command == QLatin1String("plan"))
            return unbolt::app::runPlanCommand(arguments);
        if (command == QLatin1String("recurrences"))
            return unbolt::app::runRecurrencesCommand(arguments);
        if (command == QLatin1String("split-stack"))
            return unbolt::app::runSplitStackCommand(arguments);
        if (command == QLatin1String("export"))
            return unbolt::app::runExportCommand(arguments);
        return unbolt::app::badInput(
            QCoreApplication::translate("unbolt::app::Cli", "unknown command \"%1\" (try --help)").arg(command));
    } catch (const std::bad_alloc&) {
        QTextStream(stderr) << "unbolt-cli: out of memory\n";
        return unbolt::app::ExitFailure;
    } catch (const std::exception& error) {
        QTextStream(stderr) << "unbolt-cli: " << QString::fromUtf8(error.what()) << '\n';
        return unbolt::app::ExitFailure;
    }
}
