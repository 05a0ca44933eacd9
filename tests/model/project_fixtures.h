// Projects for the document and file tests: generated examples, preprocessed once and
// cached, with constraints, a planned sequence and notes on it.
#pragma once

#include "unbolt/model/project_data.h"

#include <QByteArray>
#include <QString>

namespace unbolt::model::test {

// The example `kind` at its defaults as a project without blocking data.
ProjectData exampleProject(const char* kind);
// `d` preprocessed on the CPU with coarse settings: broad r = `broadResolution`, dense cones of
// 5 × 5, 8 dual midpoints.
ProjectData preprocessed(ProjectData d, int broadResolution = 11);
// The container example preprocessed with coarse settings (computed once).
const ProjectData& preprocessedContainer();
// The container with everything a project can hold: edited parts, partitions, designated
// motions, excluded directions, targets, settings, a planned sequence and step notes.
ProjectData richContainer();

QByteArray fileBytes(const QString& path);
void writeBytes(const QString& path, const QByteArray& bytes);

}  // namespace unbolt::model::test
