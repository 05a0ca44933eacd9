// The sequence JSON of DESIGN.md §7 (`plan --json`): format unbolt-sequence, version 1. Fields
// beyond the contract (motion source and sample, blockers, sub-assembly nesting, interlocking
// group, sub-assemblies kept together, the planner's notes) are additions that readers may ignore.
#pragma once

#include "unbolt/model/assembly.h"
#include "unbolt/model/planner.h"

#include <QJsonObject>
#include <QString>

namespace unbolt::model {

QJsonObject sequenceJson(const Assembly& assembly, const PlanResult& result);

// Writes sequenceJson(...) indented; throws ProjectFileError (project_file.h) if the file
// cannot be written.
void writeSequenceJson(const QString& path, const Assembly& assembly, const PlanResult& result);

}  // namespace unbolt::model
