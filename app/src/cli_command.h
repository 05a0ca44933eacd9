// The subcommands of unbolt-cli (DESIGN.md §7): each takes its arguments and returns the exit
// status (0 success, 2 bad input with a one-line reason on stderr, 1 anything else).
#pragma once

#include <QStringList>

namespace unbolt::app {

enum ExitStatus { ExitSuccess = 0, ExitFailure = 1, ExitBadInput = 2, ExitTargetUnreachable = 3 };

int runInfoCommand(const QStringList& arguments);
int runGenerateCommand(const QStringList& arguments);
int runPreprocessCommand(const QStringList& arguments);
int runBlockersCommand(const QStringList& arguments);
int runStatsCommand(const QStringList& arguments);

// Prints "unbolt-cli: <message>" on stderr and returns ExitBadInput.
int badInput(const QString& message);

}  // namespace unbolt::app
