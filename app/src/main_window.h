// The editor's main window: menus, toolbar, status bar and dockable panels around the central
// view. Split by concern: main_window.cpp (construction, layout, closing),
// main_window_actions.cpp (menus, toolbar, shortcuts, recent files), main_window_docks.cpp
// (the panels), main_window_central.cpp (the central view), main_window_project.cpp (project
// files, autosave, crash recovery), main_window_planning.cpp (import, preprocessing, the
// background plan and its status).
#pragma once

#include "unbolt/model/project.h"

#include <QMainWindow>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;
class QTimer;

namespace unbolt::model {
class MotionInspector;
}

namespace unbolt::views {
class ConstraintsPanel;
class CurrentStep;
class ViewportStepDisplay;
class DiagnosticsPanel;
class PartSelection;
class PartsPanel;
class PathPanel;
class RemovalPanel;
class StatisticsPanel;
class StepsPanel;
class ViewportWidget;
}  // namespace unbolt::views

namespace unbolt::app {

class AutoPlanner;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Imports a model file off the GUI thread with a progress dialog (an undoable edit of the
    // project), then preprocesses it; false if the import failed.
    bool importModel(const QString& path);
    // Re-imports a revised version of the model (model/reimport.h): the author's work on the
    // parts that still exist is kept, a report of what changed shows; then preprocesses.
    // Without a model yet, imports it. False if the import failed.
    bool reimportModel(const QString& path);
    // Computes the blocking data with the project's preprocessing settings in the
    // preprocessing dialog (an undoable edit); false if cancelled or failed.
    bool preprocess();
    const model::Assembly* assembly() const;
    model::Project* project() const { return m_project; }
    views::PartSelection* partSelection() const { return m_selection; }
    // The step the sequence views, the timeline and the steps panel share.
    views::CurrentStep* currentStep() const { return m_currentStep; }
    AutoPlanner* autoPlanner() const { return m_planner; }

    // Opens a project file; when a crash left unsaved edits of it, offers to restore them.
    bool openProject(const QString& path);
    bool saveProject();
    bool saveProjectAs(const QString& path);
    // Closes the project (asking to save unsaved edits); false if the user cancelled.
    bool closeProject();
    // On start: offers to restore the edits a crash left of a recently used project.
    void offerCrashRecovery();
    // File ▸ Open Recent, most recent first (at most kMaxRecentFiles).
    QStringList recentFiles() const;
    static constexpr int kMaxRecentFiles = 10;

    // main_window_tools.cpp: the constraint tools. Find Recurrences highlights every instance
    // of the selection's constellation; Propagate Last Constraint sets the last fuse or
    // removal action on each (false, with a status message, when there is nothing to do).
    void findRecurrences();
    bool propagateLastConstraint();
    int lastRecurrenceCount() const { return m_lastRecurrenceCount; }
    // The on-demand motion queries of the tools, for the project's blocking data (built on
    // first use; null without blocking data).
    const model::MotionInspector* motionInspector();

    // main_window_publishing.cpp: File ▸ Export ▸ …, Print…, Print Preview…. Exports without
    // asking for a file (with the progress dialog); false with a message when it failed or was
    // cancelled, or there is no sequence.
    enum class Publication { Pdf, Svg, Png, AnimatedGltf, SequenceJson, WebManual };
    bool exportPublication(Publication kind, const QString& path);

    // main_window_steps.cpp: the current step's view (false without a current step, or for
    // a callout without text). The actions ask for the callout's text first.
    bool saveStepView();
    bool resetStepView();
    bool addCallout(std::uint32_t part, const QString& text);
    views::ViewportStepDisplay* stepDisplay() const { return m_stepDisplay; }

protected:
    void closeEvent(QCloseEvent* event) override;
    // QEvent::LanguageChange: every text of the window, its menus, docks and toolbars anew.
    void changeEvent(QEvent* event) override;

private:
    // main_window.cpp: `setTexts` sets translated texts now and again on each language change.
    void translated(std::function<void()> setTexts);
    void retranslateUi();
    // main_window_actions.cpp
    void createActions();
    void createFileMenu();
    void createEditMenu();
    void createViewMenu();
    void createPlanMenu();
    void createHelpMenu();
    void createToolBar();
    void addRecentFile(const QString& path);
    void showRecentFiles();
    void openRecentFile(const QString& path);
    void deleteSelection();
    void findPart();
    void showAbout();
    void showPreferences();
    void updateUndoTexts();
    // main_window_docks.cpp
    void createDocks();
    void createSequenceDocks(QDockWidget* tabbedWith, QDockWidget* inFront);
    QDockWidget* addPanel(const QString& name, QWidget* panel, Qt::DockWidgetArea area);
    // main_window_central.cpp: the one place that makes the central view, so the 3D viewport
    // can take the placeholder's place.
    QWidget* createCentralView();  // main_window_central.cpp: the 3D viewport
    void addViewportActions();
    // main_window_tools.cpp
    void createConstraintTools();
    void updateConstraintActions();
    void editTargets(std::vector<std::uint32_t> targets);
    void editBasePart(std::optional<std::uint32_t> part);
    // main_window_steps.cpp
    void createStepViewTools();
    void updateStepViewActions();
    void chooseCalloutText();
    // main_window_project.cpp
    void chooseProjectToOpen();
    void chooseProjectToSaveAs();
    bool confirmDiscardingEdits();
    bool askToRestore(const QString& projectPath);
    void autosave();
    void projectChanged(const model::ProjectChange& change);
    void updateTitle();
    // main_window_planning.cpp
    void chooseModelToImport();
    void chooseModelToReimport();
    QString modelFileFilter() const;
    // The model in `path`, imported off the GUI thread with a progress dialog; null (after
    // saying why) when the import failed or was cancelled.
    std::unique_ptr<model::Assembly> loadAssembly(const QString& path);
    void choosePreprocessingSettings();
    void showPlanStatus();
    void showSelectionStatus();
    // main_window_publishing.cpp
    void createPublishingActions();
    void choosePublicationFile(Publication kind);
    void printManual();
    void previewManual();

    std::vector<std::function<void()>> m_retranslations;
    model::Project* m_project = nullptr;
    views::PartSelection* m_selection = nullptr;
    views::CurrentStep* m_currentStep = nullptr;
    AutoPlanner* m_planner = nullptr;
    QTimer* m_autosaveTimer = nullptr;

    views::PartsPanel* m_partsPanel = nullptr;
    views::ConstraintsPanel* m_constraintsPanel = nullptr;
    views::StepsPanel* m_stepsPanel = nullptr;
    views::DiagnosticsPanel* m_diagnosticsPanel = nullptr;
    views::StatisticsPanel* m_statisticsPanel = nullptr;
    views::ViewportWidget* m_viewport = nullptr;
    views::ViewportStepDisplay* m_stepDisplay = nullptr;
    QAction* m_saveStepViewAction = nullptr;
    QAction* m_resetStepViewAction = nullptr;
    QAction* m_addCalloutAction = nullptr;
    views::RemovalPanel* m_removalPanel = nullptr;
    views::PathPanel* m_pathPanel = nullptr;
    std::unique_ptr<model::MotionInspector> m_inspector;
    std::vector<QAction*> m_constraintActions;
    int m_lastRecurrenceCount = 0;
    QLabel* m_planStatus = nullptr;
    QLabel* m_selectionStatus = nullptr;

    QMenu* m_fileMenu = nullptr;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_panelsMenu = nullptr;
    QAction* m_importAction = nullptr;
    QAction* m_reimportAction = nullptr;
    QAction* m_openAction = nullptr;
    QAction* m_saveAction = nullptr;
    QAction* m_saveAsAction = nullptr;
    QAction* m_closeAction = nullptr;
    QMenu* m_exportMenu = nullptr;
    QAction* m_undoAction = nullptr;
    QAction* m_redoAction = nullptr;
    QAction* m_deleteAction = nullptr;
    QAction* m_selectAllAction = nullptr;
    QAction* m_findAction = nullptr;
    QAction* m_zoomInAction = nullptr;  // for the central view: the viewport connects them
    QAction* m_zoomOutAction = nullptr;
    QAction* m_preprocessAction = nullptr;
    QAction* m_dualAction = nullptr;
    QAction* m_preferencesAction = nullptr;
};

}  // namespace unbolt::app
