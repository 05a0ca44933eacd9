// The preprocessing dialog (see preprocess_dialog.h).
#include "preprocess_dialog.h"

#include "unbolt/model/blocking_scene.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <mutex>

namespace unbolt::app {

// Shared with the worker thread, which may outlive a cancelled dialog for a moment.
struct PreprocessDialog::Work {
    gpu::TaskControl control;
    std::mutex mutex;
    double fraction = 0;
    QString stage;
    std::optional<model::BlockingData> result;
    QString error;
};

namespace {

QString duration(double seconds)
{
    const int s = int(seconds + 0.5);
    return QStringLiteral("%1:%2").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

}  // namespace

PreprocessDialog::PreprocessDialog(const model::Assembly& assembly, const model::PreprocessingSettings& settings,
                                   QWidget* parent)
    : QDialog(parent), m_work(std::make_shared<Work>())
{
    setWindowTitle(tr("Preprocessing"));
    setObjectName(QStringLiteral("preprocessDialog"));
    setModal(true);
    setMinimumWidth(480);
    auto* layout = new QVBoxLayout(this);
    auto* heading = new QLabel(
        tr("<b>Computing the blocking data of %1</b>").arg(QFileInfo(assembly.sourcePath).fileName().toHtmlEscaped()),
        this);
    m_stage = new QLabel(tr("Starting…"), this);
    m_bar = new QProgressBar(this);
    m_bar->setRange(0, 1000);
    m_time = new QLabel(tr("Estimating the time left…"), this);
    m_time->setObjectName(QStringLiteral("timeLeft"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
    m_cancel = buttons->button(QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::rejected, this, &PreprocessDialog::reject);
    layout->addWidget(heading);
    layout->addWidget(m_stage);
    layout->addWidget(m_bar);
    layout->addWidget(m_time);
    layout->addSpacing(6);
    layout->addWidget(buttons);

    m_watcher = new QFutureWatcher<void>(this);
    m_ticker = new QTimer(this);
    m_ticker->setInterval(100);
    connect(m_ticker, &QTimer::timeout, this, &PreprocessDialog::updateProgress);
    connect(m_watcher, &QFutureWatcherBase::finished, this, &PreprocessDialog::finished);

    std::shared_ptr<Work> work = m_work;
    work->control.setProgressCallback([work = work.get()](double fraction, std::string_view stage) {
        std::lock_guard lock(work->mutex);
        work->fraction = fraction;
        work->stage = QString::fromUtf8(stage.data(), qsizetype(stage.size()));
    });
    gpu::BlockingSettings blockingSettings = model::blockingSettings(assembly, settings.blockingSettings());
    m_clock.start();
    m_watcher->setFuture(QtConcurrent::run([work, scene = model::blockingScene(assembly), blockingSettings]() mutable {
        try {
            work->result = model::blockingData(gpu::preprocess(scene, blockingSettings, &work->control));
        } catch (const gpu::Cancelled&) {
        } catch (const std::exception& error) {
            work->error = QString::fromUtf8(error.what());
        }
    }));
    m_ticker->start();
}

PreprocessDialog::~PreprocessDialog()
{
    m_work->control.requestCancel();
    m_watcher->waitForFinished();
}

std::optional<model::BlockingData> PreprocessDialog::run()
{
    if (!m_watcher->isFinished())
        exec();
    else
        finished();
    return std::move(m_result);
}

void PreprocessDialog::updateProgress()
{
    double fraction = 0;
    QString stage;
    {
        std::lock_guard lock(m_work->mutex);
        fraction = m_work->fraction;
        stage = m_work->stage;
    }
    if (m_work->control.cancelled())
        return;
    if (!stage.isEmpty())
        m_stage->setText(tr("Stage: %1").arg(stage));
    m_bar->setValue(int(fraction * 1000));
    const double elapsed = double(m_clock.elapsed()) / 1000.0;
    // Extrapolate from the fraction done; too early a guess jumps about, so wait a little.
    if (fraction > 0.02 && elapsed > 0.5)
        m_time->setText(
            tr("%1 elapsed, about %2 left").arg(duration(elapsed), duration(elapsed * (1 - fraction) / fraction)));
    else
        m_time->setText(tr("%1 elapsed, estimating the time left…").arg(duration(elapsed)));
}

void PreprocessDialog::reject()
{
    if (m_watcher->isFinished()) {
        QDialog::reject();
        return;
    }
    m_work->control.requestCancel();
    m_cancel->setEnabled(false);
    m_stage->setText(tr("Cancelling…"));
}

void PreprocessDialog::finished()
{
    m_ticker->stop();
    m_result = std::move(m_work->result);
    m_error = m_work->error;
    if (isVisible())
        done(m_result ? Accepted : Rejected);
}

}  // namespace unbolt::app
