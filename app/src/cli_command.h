// The subcommands of unbolt-cli (DESIGN.md §7): each takes its arguments and returns the exit
// status (0 success, 2 bad input with a one-line reason on stderr, 1 anything else).
#pragma once

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/model/assembly_import.h"
#include "unbolt/model/planner_motions.h"
#include "unbolt/model/project_file.h"

#include <QJsonArray>
#include <QStringList>

#include <memory>
#include <optional>

namespace unbolt::app {

enum ExitStatus { ExitSuccess = 0, ExitFailure = 1, ExitBadInput = 2, ExitTargetUnreachable = 3 };

int runInfoCommand(const QStringList& arguments);
int runGenerateCommand(const QStringList& arguments);
int runPreprocessCommand(const QStringList& arguments);
int runBlockersCommand(const QStringList& arguments);
int runStatsCommand(const QStringList& arguments);
int runPlanCommand(const QStringList& arguments);
int runRecurrencesCommand(const QStringList& arguments);
int runSplitStackCommand(const QStringList& arguments);
int runExportCommand(const QStringList& arguments);

// Parses one import option at arguments[i] (--deflection D|P%, --angular-deflection DEGREES,
// the tessellation of STEP, IGES and BREP files); returns false if it is not one, throws a
// QString for a bad value.
bool parseImportOption(const QStringList& arguments, qsizetype& i, model::ImportOptions& options);

// Options shared by the commands that may preprocess (cli_blocking.cpp).
struct PreprocessOptions {
    gpu::BlockingSettings settings;
    model::ImportOptions import;
};
// Parses one preprocessing option at arguments[i]; returns false if it is not one, throws a
// QString for a bad value.
bool parsePreprocessOption(const QStringList& arguments, qsizetype& i, PreprocessOptions& options);
// A project as given, or a model preprocessed on the fly with `options`; throws
// model::ImportError or model::ProjectFileError.
model::ProjectData openModelOrProject(const QString& path, const PreprocessOptions& options);
// The same, but a bad file is reported on stderr (one line, as badInput) and gives nullopt.
std::optional<model::ProjectData> openForCommand(const QString& path, const PreprocessOptions& options);

// An assembly with its contact graph, for the commands that need no blocking data: a
// project's own contacts, or (a model, a project not yet preprocessed) the contact graph
// computed alone. A bad file is reported on stderr (one line, as badInput) and gives nullopt.
struct AssemblyWithContacts {
    model::ProjectData contents;  // what the file holds (a model: just its assembly)
    gpu::ContactGraph contacts;
};
std::optional<AssemblyWithContacts> openWithContacts(const QString& path);

// "3,5,7" or "3-7,9": sorted, distinct part indices; nullopt for anything else.
std::optional<std::vector<std::uint32_t>> parseIndices(const QString& text);
// "3 (name), 5 (name)".
QString partNames(const model::Assembly& assembly, const std::vector<std::uint32_t>& parts);
// [x, y, z] for JSON and "(x, y, z)" for text (cli_blocking.cpp).
QJsonArray jsonVector(const Eigen::Vector3d& v);
QString formatVector(const Eigen::Vector3d& v);

// A path with the .unbolt suffix.
bool isProjectFile(const QString& path);

// Prints "unbolt-cli: <message>" on stderr and returns ExitBadInput.
int badInput(const QString& message);

}  // namespace unbolt::app
