// The editor's main window: menus, toolbar, dockable panels around the viewport.
#pragma once

#include "unbolt/model/project.h"

#include <QMainWindow>

#include <memory>

class QLabel;
class QTimer;

namespace unbolt::views {
class AssemblyTree;
}

namespace unbolt::app {

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Imports a model file off the GUI thread with a progress dialog (an undoable edit of the
    // project); false if it failed.
    bool importModel(const QString& path);
    const model::Assembly* assembly() const;
    model::Project* project() const { return m_project; }

    // Opens a project file; when a crash left unsaved edits of it, offers to restore them.
    bool openProject(const QString& path);
    bool saveProject();
    bool saveProjectAs(const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createDocks();
    void showAssembly();
    void chooseModelToImport();
    void showAbout();
    // main_window_project.cpp: the project file, undo and autosave.
    void createProjectActions(QMenu* file);
    void chooseProjectToOpen();
    void chooseProjectToSaveAs();
    void autosave();
    void projectChanged(const model::ProjectChange& change);
    void updateTitle();

    model::Project* m_project = nullptr;
    QTimer* m_autosaveTimer = nullptr;
    views::AssemblyTree* m_partsTree = nullptr;
    QLabel* m_viewportPlaceholder = nullptr;
    QMenu* m_viewMenu = nullptr;
};

}  // namespace unbolt::app
