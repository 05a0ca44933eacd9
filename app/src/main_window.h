// The editor's main window: menus, toolbar, dockable panels around the viewport.
#pragma once

#include "unbolt/model/assembly.h"

#include <QMainWindow>

#include <memory>

class QLabel;

namespace unbolt::views {
class AssemblyTree;
}

namespace unbolt::app {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Imports a model file off the GUI thread with a progress dialog; false if it failed.
    bool importModel(const QString& path);
    const model::Assembly* assembly() const { return m_assembly.get(); }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createDocks();
    void showAssembly();
    void chooseModelToImport();
    void showAbout();

    std::unique_ptr<model::Assembly> m_assembly;
    views::AssemblyTree* m_partsTree = nullptr;
    QLabel* m_viewportPlaceholder = nullptr;
    QMenu* m_viewMenu = nullptr;
};

}  // namespace unbolt::app
