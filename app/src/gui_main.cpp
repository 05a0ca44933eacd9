// unbolt: the desktop editor.
#include "main_window.h"

#include <QApplication>
#include <QCommandLineParser>

int main(int argc, char** argv)
{
    QApplication application(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("Unbolt"));
    QCoreApplication::setApplicationName(QStringLiteral("Unbolt"));
    QCoreApplication::setApplicationVersion(QStringLiteral(UNBOLT_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate("main", "Interactive disassembly planning"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("model"), QCoreApplication::translate("main", "A model to import."));
    parser.process(application);

    unbolt::app::MainWindow window;
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.importModel(parser.positionalArguments().front());
    return application.exec();
}
