// The parts' names as one line ("bolt 1, bolt 2"), for the panels that name blockers.
#pragma once

#include "unbolt/model/assembly.h"

#include <QStringList>

#include <vector>

namespace unbolt::views {

inline QString partNames(const model::Assembly& assembly, const std::vector<std::uint32_t>& parts)
{
    QStringList names;
    for (std::uint32_t p : parts)
        names << assembly.parts[p].name;
    return names.join(QStringLiteral(", "));
}

}  // namespace unbolt::views
