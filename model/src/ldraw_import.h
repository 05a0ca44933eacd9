// The LDraw importer (.ldr, .mpd, .dat): sub-models are assembly levels, a reference to a part
// file is one part, and each part file becomes one closed, colour-independent geometry.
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
