// The Open CASCADE importer of STEP, IGES and BREP files (cad_import.cpp, built only with OCCT).
#pragma once

#include "unbolt/model/assembly_import.h"

namespace unbolt::model::detail {

// The B-rep suffixes, known to every build so that a build without Open CASCADE can say why
// it does not read them.
inline QStringList cadSuffixes()
{
    return {QStringLiteral("step"), QStringLiteral("stp"),  QStringLiteral("iges"),
            QStringLiteral("igs"),  QStringLiteral("brep"), QStringLiteral("brp")};
}

// Reads `path` (`suffix` one of cadSuffixes()) through XDE; throws ImportError when nothing can
// be imported.
Assembly importCadAssembly(const QString& path, const QString& suffix, const ImportOptions& options);

}  // namespace unbolt::model::detail
