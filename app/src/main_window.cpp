// The editor's main window (see main_window.h).
#include "main_window.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/views/assembly_tree.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>

namespace unbolt::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setWindowTitle(tr("Unbolt"));
    setObjectName(QStringLiteral("MainWindow"));
    m_project = new model::Project(this);
    connect(m_project, &model::Project::changed, this, &MainWindow::projectChanged);
    connect(m_project, &model::Project::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_project, &model::Project::filePathChanged, this, &MainWindow::updateTitle);
    m_viewportPlaceholder = new QLabel(tr("Import a model with File ▸ Import… to begin."), this);
    m_viewportPlaceholder->setAlignment(Qt::AlignCenter);
    m_viewportPlaceholder->setObjectName(QStringLiteral("viewport"));
    m_viewportPlaceholder->setStyleSheet(QStringLiteral("QLabel#viewport { background: #2b2f36; color: #c8ccd4; }"));
    setCentralWidget(m_viewportPlaceholder);
    createActions();
    createDocks();
    statusBar()->showMessage(tr("Ready"));

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    if (!settings.contains(QStringLiteral("mainWindow/geometry")))
        resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::createActions()
{
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* import = file->addAction(tr("&Import…"), this, &MainWindow::chooseModelToImport);
    import->setShortcut(QKeySequence(tr("Ctrl+I")));
    createProjectActions(file);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Unbolt"), this, &MainWindow::showAbout);

    QToolBar* toolbar = addToolBar(tr("Main"));
    toolbar->setObjectName(QStringLiteral("mainToolBar"));
    toolbar->addAction(import);
}

void MainWindow::createDocks()
{
    auto addDock = [this](const QString& title, const QString& name, QWidget* widget, Qt::DockWidgetArea area) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        dock->setWidget(widget);
        addDockWidget(area, dock);
        m_viewMenu->addAction(dock->toggleViewAction());
        return dock;
    };
    auto emptyPanel = [this](const QString& text) {
        auto* label = new QLabel(text, this);
        label->setAlignment(Qt::AlignCenter);
        label->setWordWrap(true);
        label->setEnabled(false);
        return label;
    };
    m_partsTree = new views::AssemblyTree(this);
    addDock(tr("Parts"), QStringLiteral("partsDock"), m_partsTree, Qt::LeftDockWidgetArea);
    addDock(tr("Constraints"), QStringLiteral("constraintsDock"), emptyPanel(tr("No constraints yet.")),
            Qt::LeftDockWidgetArea);
    addDock(tr("Steps"), QStringLiteral("stepsDock"), emptyPanel(tr("No sequence planned yet.")),
            Qt::RightDockWidgetArea);
    addDock(tr("Diagnostics"), QStringLiteral("diagnosticsDock"), emptyPanel(tr("Nothing to report.")),
            Qt::RightDockWidgetArea);
    addDock(tr("Statistics"), QStringLiteral("statisticsDock"), emptyPanel(tr("No model loaded.")),
            Qt::BottomDockWidgetArea);
}

void MainWindow::chooseModelToImport()
{
    QStringList patterns;
    for (const QString& suffix : model::importableSuffixes())
        patterns << QStringLiteral("*.") + suffix;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Import Model"), QString(), tr("3D models (%1);;All files (*)").arg(patterns.join(QLatin1Char(' '))));
    if (!path.isEmpty())
        importModel(path);
}

bool MainWindow::importModel(const QString& path)
{
    QProgressDialog progress(tr("Importing %1…").arg(path), tr("Cancel"), 0, 1000, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    std::atomic<bool> cancelled{false};
    std::atomic<int> permille{0};

    struct Outcome {
        std::unique_ptr<model::Assembly> assembly;
        QString error;
    };
    model::ImportOptions options;
    options.progress = [&](double fraction) {
        permille = int(fraction * 1000);
        return !cancelled.load();
    };
    QFutureWatcher<std::shared_ptr<Outcome>> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    connect(&progress, &QProgressDialog::canceled, this, [&] { cancelled = true; });
    QTimer ticker;
    connect(&ticker, &QTimer::timeout, this, [&] { progress.setValue(permille.load()); });
    ticker.start(50);
    watcher.setFuture(QtConcurrent::run([path, options] {
        auto outcome = std::make_shared<Outcome>();
        try {
            outcome->assembly = std::make_unique<model::Assembly>(model::importAssembly(path, options));
        } catch (const std::exception& error) {
            outcome->error = QString::fromUtf8(error.what());
        }
        return outcome;
    }));
    loop.exec();
    ticker.stop();
    progress.reset();

    const std::shared_ptr<Outcome> outcome = watcher.result();
    if (!outcome->assembly) {
        if (!cancelled)
            QMessageBox::warning(this, tr("Import failed"), outcome->error);
        statusBar()->showMessage(cancelled ? tr("Import cancelled") : tr("Import failed"), 5000);
        return false;
    }
    m_project->undoStack()->push(new model::ReplaceModelCommand(m_project, std::move(*outcome->assembly)));
    return true;
}

const model::Assembly* MainWindow::assembly() const
{
    return m_project->assembly().parts.empty() ? nullptr : &m_project->assembly();
}

void MainWindow::showAssembly()
{
    const model::Assembly& assembly = m_project->assembly();
    m_partsTree->showAssembly(assembly);
    updateTitle();
    const model::AssemblyInfo info = model::describeAssembly(assembly);
    m_viewportPlaceholder->setText(tr("%1\n%n part(s), %2 triangles", nullptr, info.parts)
                                       .arg(QFileInfo(assembly.sourcePath).fileName())
                                       .arg(qulonglong(info.placedTriangles)));
    statusBar()->showMessage(
        tr("Imported %n part(s)", nullptr, info.parts) +
        (info.dropped.empty() ? QString() : tr(", %n dropped", nullptr, int(info.dropped.size()))));
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Unbolt"),
                       tr("<h3>Unbolt %1</h3><p>Interactive disassembly planning for CAD assemblies.</p>")
                           .arg(QCoreApplication::applicationVersion()));
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    // Unsaved edits of a project file stay in its recovery file, so opening it again offers
    // them; a clean close leaves none.
    if (m_project->isModified() && !m_project->filePath().isEmpty())
        autosave();
    else
        m_project->discardRecovery();
    event->accept();
}

}  // namespace unbolt::app
