// Item-data roles shared by the project's item models.
#pragma once

#include <Qt>

namespace unbolt::model {

enum ItemRole {
    PartsRole = Qt::UserRole + 1,  // QVariantList of the part indices an item stands for
    ToolsRole,                     // QVariantList of {tool id, size} QStringLists (step_tools.h)
};

}  // namespace unbolt::model
