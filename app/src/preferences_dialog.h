// Edit ▸ Preferences…: the editor's language, applied as soon as it is picked (and stored), and
// the LDraw library folder the importer looks parts up in.
#pragma once

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace unbolt::app {

// The LDraw library folder of the preferences (empty: none).
QString storedLDrawLibrary();
void storeLDrawLibrary(const QString& folder);

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    explicit PreferencesDialog(QWidget* parent = nullptr);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();

    QLabel* m_languageLabel = nullptr;
    QComboBox* m_language = nullptr;
    QLabel* m_languageNote = nullptr;
    QLabel* m_ldrawLabel = nullptr;
    QLineEdit* m_ldrawLibrary = nullptr;
    QPushButton* m_ldrawBrowse = nullptr;
    QLabel* m_ldrawNote = nullptr;
};

}  // namespace unbolt::app
