// The main window's central view (see main_window.h). For now a placeholder that names the
// model; the 3D viewport (views::ViewportWidget) takes its place here, and only here.
#include "main_window.h"

#include "unbolt/model/assembly_info.h"

#include <QFileInfo>
#include <QLabel>

namespace unbolt::app {

QWidget* MainWindow::createCentralView()
{
    m_centralPlaceholder = new QLabel(this);
    m_centralPlaceholder->setAlignment(Qt::AlignCenter);
    m_centralPlaceholder->setObjectName(QStringLiteral("viewport"));
    m_centralPlaceholder->setMinimumSize(320, 240);
    m_centralPlaceholder->setStyleSheet(
        QStringLiteral("QLabel#viewport { background: qlineargradient(x1:0, y1:0, x2:0, y2:1, stop:0 #3a3f47, "
                       "stop:1 #22252a); color: #c8ccd4; font-size: 15px; }"));
    updateCentralView();
    return m_centralPlaceholder;
}

void MainWindow::updateCentralView()
{
    const model::Assembly& assembly = m_project->assembly();
    if (assembly.parts.empty()) {
        m_centralPlaceholder->setText(tr("Import a model with File ▸ Import… to begin."));
        return;
    }
    const model::AssemblyInfo info = model::describeAssembly(assembly);
    m_centralPlaceholder->setText(tr("<b>%1</b><br>%n part(s), %2 triangles", nullptr, info.parts)
                                      .arg(QFileInfo(assembly.sourcePath).fileName().toHtmlEscaped())
                                      .arg(QLocale().toString(qulonglong(info.placedTriangles))));
}

}  // namespace unbolt::app
