// The editor's language (see language.h).
#include "language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

#include <memory>

namespace unbolt::app {
namespace {

const QString kLanguageKey = QStringLiteral("preferences/language");

// The installed translators; replaced as a whole on each change.
std::unique_ptr<QTranslator>& editorTranslator()
{
    static std::unique_ptr<QTranslator> translator;
    return translator;
}

std::unique_ptr<QTranslator>& qtTranslator()
{
    static std::unique_ptr<QTranslator> translator;
    return translator;
}

void install(std::unique_ptr<QTranslator>& slot, std::unique_ptr<QTranslator> translator)
{
    if (slot)
        QCoreApplication::removeTranslator(slot.get());
    slot = std::move(translator);
    if (slot)
        QCoreApplication::installTranslator(slot.get());
}

// The translator of `locale` for `baseName` in `directory`, or null where there is none.
std::unique_ptr<QTranslator> load(const QLocale& locale, const QString& baseName, const QString& directory)
{
    auto translator = std::make_unique<QTranslator>();
    if (!translator->load(locale, baseName, QStringLiteral("_"), directory))
        return nullptr;
    return translator;
}

void installLanguage(const QString& code)
{
    const QLocale locale = code.isEmpty() ? QLocale::system() : QLocale(code);
    // English has a file too: it holds the plural forms of the "%n part(s)" strings. A system
    // language the editor does not ship falls back to it.
    std::unique_ptr<QTranslator> editor = load(locale, QStringLiteral("unbolt"), QStringLiteral(":/i18n"));
    if (!editor)
        editor = load(QLocale(QLocale::English), QStringLiteral("unbolt"), QStringLiteral(":/i18n"));
    const bool english = !editor || editor->language().startsWith(QLatin1String("en"));
    install(qtTranslator(),
            english ? nullptr
                    : load(locale, QStringLiteral("qtbase"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)));
    install(editorTranslator(), std::move(editor));
}

}  // namespace

QList<LanguageChoice> languageChoices()
{
    return {{QString(), QCoreApplication::translate("unbolt::app::Language", "System default")},
            {QStringLiteral("en"), QStringLiteral("English")},
            {QStringLiteral("de"), QStringLiteral("Deutsch")}};
}

QString storedLanguage()
{
    return QSettings().value(kLanguageKey).toString();
}

void chooseLanguage(const QString& code)
{
    QSettings().setValue(kLanguageKey, code);
    installLanguage(code);
}

void applyStoredLanguage()
{
    installLanguage(storedLanguage());
}

}  // namespace unbolt::app
