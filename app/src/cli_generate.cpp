// unbolt-cli generate KIND [--PARAM VALUE ...] -o FILE.glb, and generate --list
#include "cli_command.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/gltf_writer.h"

#include <QCoreApplication>
#include <QTextStream>

namespace unbolt::app {
namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::app::Cli", text);
}

void listGenerators()
{
    QTextStream out(stdout);
    for (const examples::GeneratorSpec& spec : examples::generatorSpecs()) {
        out << QString::fromStdString(spec.kind) << ": " << QString::fromStdString(spec.description) << '\n';
        for (const examples::ParameterSpec& p : spec.parameters)
            out << "    --" << QString::fromStdString(p.name) << ' '
                << tr("(default %1, %2 to %3): ").arg(p.defaultValue).arg(p.minValue).arg(p.maxValue)
                << QString::fromStdString(p.description) << '\n';
    }
}

}  // namespace

int runGenerateCommand(const QStringList& arguments)
{
    QString kind, output;
    examples::Parameters parameters;
    for (qsizetype i = 0; i < arguments.size(); ++i) {
        const QString& argument = arguments[i];
        if (argument == QLatin1String("--list")) {
            listGenerators();
            return ExitSuccess;
        }
        if (argument == QLatin1String("-o") || argument == QLatin1String("--output")) {
            if (++i == arguments.size())
                return badInput(tr("generate: -o needs a file name"));
            output = arguments[i];
        } else if (argument.startsWith(QLatin1String("--"))) {
            if (++i == arguments.size())
                return badInput(tr("generate: %1 needs a value").arg(argument));
            bool ok = false;
            const double value = arguments[i].toDouble(&ok);
            if (!ok)
                return badInput(tr("generate: %1 takes a number, not \"%2\"").arg(argument, arguments[i]));
            parameters[argument.mid(2).toStdString()] = value;
        } else if (kind.isEmpty()) {
            kind = argument;
        } else {
            return badInput(tr("generate: unexpected argument \"%1\"").arg(argument));
        }
    }
    if (kind.isEmpty())
        return badInput(tr("generate: no kind given (unbolt-cli generate --list shows them)"));
    if (output.isEmpty())
        return badInput(tr("generate: no output file given (-o FILE.glb)"));

    examples::Assembly example;
    try {
        example = examples::generate(kind.toStdString(), parameters);
    } catch (const examples::GeneratorError& error) {
        return badInput(QStringLiteral("generate: ") + QString::fromUtf8(error.what()));
    }
    try {
        model::writeGltf(model::assemblyFromExample(example), output);
    } catch (const model::ExportError& error) {
        return badInput(QString::fromUtf8(error.what()));
    }
    QTextStream(stdout) << tr("%1: %2 parts, %3 meshes written to %4\n")
                               .arg(kind)
                               .arg(example.parts.size())
                               .arg(example.meshes.size())
                               .arg(output);
    return ExitSuccess;
}

}  // namespace unbolt::app
