// The parts tree: the imported assembly's sub-assembly hierarchy with its parts.
#pragma once

#include "unbolt/model/assembly.h"

#include <QTreeWidget>

namespace unbolt::views {

class AssemblyTree : public QTreeWidget {
    Q_OBJECT
public:
    explicit AssemblyTree(QWidget* parent = nullptr);

    // Rebuilds the tree from `assembly`; part items carry their part index in Qt::UserRole.
    void showAssembly(const model::Assembly& assembly);
};

}  // namespace unbolt::views
