// The LDraw importer (.ldr, .mpd, .dat): sub-models are assembly levels, a reference to a part
// file is one part, and each part file becomes one colour-independent geometry: its faces as
// shown, and a closed copy for blocking where they are not one closed shell.
#pragma once

#include "unbolt/model/assembly_import.h"

namespace unbolt::model::detail {

inline QStringList ldrawSuffixes()
{
    return {QStringLiteral("ldr"), QStringLiteral("mpd"), QStringLiteral("dat")};
}

// Reads `path`; throws ImportError when nothing can be imported.
Assembly importLDrawAssembly(const QString& path, const ImportOptions& options);

}  // namespace unbolt::model::detail
