// unbolt: the desktop editor.
#include "language.h"
#include "main_window.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char** argv)
{
    QApplication application(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Unbolt"));
    QCoreApplication::setApplicationName(QStringLiteral("Unbolt"));
    QCoreApplication::setApplicationVersion(QStringLiteral(UNBOLT_VERSION));
    // Before any text is made: the command-line help and the window start in the stored language.
    unbolt::app::applyStoredLanguage();

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate("main", "Interactive disassembly planning"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QCoreApplication::translate("main", "A project to open or a model to import."));
    parser.process(application);

    unbolt::app::MainWindow window;
    window.show();
    if (parser.positionalArguments().isEmpty()) {
        window.offerCrashRecovery();
    } else {
        const QString file = parser.positionalArguments().front();
        if (file.endsWith(QLatin1String(".unbolt"), Qt::CaseInsensitive))
            window.openProject(file);  // offers that project's unsaved edits itself
        else
            window.importModel(file);
    }
    return application.exec();
}
