// unbolt-cli info MODEL [--json] [--deflection D|P%] [--angular-deflection DEGREES]
#include "cli_command.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"

#include <QCoreApplication>
#include <QJsonDocument>
#include <QTextStream>

namespace unbolt::app {

int badInput(const QString& message)
{
    QTextStream(stderr) << "unbolt-cli: " << message << '\n';
    return ExitBadInput;
}

int runInfoCommand(const QStringList& arguments)
{
    auto tr = [](const char* text) { return QCoreApplication::translate("unbolt::app::Cli", text); };
    QString modelPath;
    bool json = false;
    model::ImportOptions options;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& argument = arguments[i];
        try {
            if (parseImportOption(arguments, i, options))
                continue;
        } catch (const QString& problem) {
            return badInput(tr("info: %1").arg(problem));
        }
        if (argument == QLatin1String("--json"))
            json = true;
        else if (argument.startsWith(QLatin1Char('-')))
            return badInput(tr("info: unknown option \"%1\"").arg(argument));
        else if (modelPath.isEmpty())
            modelPath = argument;
        else
            return badInput(tr("info: more than one model given"));
    }
    if (modelPath.isEmpty())
        return badInput(tr("info: no model given (unbolt-cli info MODEL [--json])"));

    model::Assembly assembly;
    try {
        assembly = model::importAssembly(modelPath, options);
    } catch (const model::ImportError& error) {
        return badInput(QString::fromUtf8(error.what()));
    }
    const model::AssemblyInfo info = model::describeAssembly(assembly);
    QTextStream out(stdout);
    if (json)
        out << QJsonDocument(model::toJson(info)).toJson(QJsonDocument::Indented);
    else
        out << model::toText(info);
    return ExitSuccess;
}

}  // namespace unbolt::app
