// Running unbolt-cli (UNBOLT_CLI, the path the build gives) as a process for the CLI tests.
#pragma once

#include <QProcess>
#include <QString>
#include <QStringList>

namespace unbolt::test {

struct CliRun {
    int status = -1;
    QString out, err;
};

inline CliRun cli(const QStringList& arguments)
{
    QProcess process;
    process.start(QStringLiteral(UNBOLT_CLI), arguments);
    process.waitForFinished(120000);
    return {process.exitCode(), QString::fromUtf8(process.readAllStandardOutput()),
            QString::fromUtf8(process.readAllStandardError())};
}

}  // namespace unbolt::test
