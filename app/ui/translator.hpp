#pragma once
// The console's language. The source strings are English; Slovak and German come from
// translations/nanoswarm_<code>.ts, built into ns_ui as :/i18n/nanoswarm_<code>.qm, plus Qt's own
// catalogue (standard buttons and dialogs) when the system has it. The language is chosen once at
// start, in this order: `--lang sk|de|en`, the NANOSWARM_LANG variable, the choice saved from
// View → Language, the system locale, English. Widgets build their texts once, so a new choice
// applies at the next start (docs/translations.md).
#include <QCommandLineOption>
#include <QString>
#include <QStringList>
#include <vector>

namespace ns::ui {

struct UiLanguage {
    QString code;        // "en", "sk", "de"
    QString native_name;  // the language's name in itself; never translated
};

// English first, then the translations in translations/.
const std::vector<UiLanguage>& uiLanguages();

// "sk", "sk_SK", "SK", "de-AT", "de_DE.UTF-8" → "sk" / "de"; anything we do not ship → empty.
QString normalizeLanguage(const QString& name);

// The value of `--lang X` or `--lang=X` in a program's arguments (normalized), or empty.
QString languageFromArguments(const QStringList& args);

// The language picked in the menu (QSettings "ui/language"), or empty.
QString savedLanguage();
void saveLanguage(const QString& code);

enum class LanguageSource { CommandLine, Environment, Settings, System, Default };
struct LanguageChoice {
    QString code;
    LanguageSource source = LanguageSource::Default;
};
// Which language a start with these arguments uses, and what decided it.
LanguageChoice chooseLanguage(const QStringList& args);

// Installs the console's and Qt's translators for `code` on the running application, replacing
// what an earlier call installed ("en" just removes them). False when the console's catalogue
// for `code` is missing; the console then stays English.
bool installTranslators(const QString& code);

// The texts of Qt's standard buttons (OK, Cancel, …) as Qt 6 looks them up (context
// "QPlatformTheme"). The console's own catalogue translates them too: Debian's qtbase_sk has them
// only under the Qt 5 context QDialogButtonBox, so without this Slovak dialogs say "Cancel".
const std::vector<const char*>& standardButtonSources();

// The language installed last (what this process shows), and what decided it.
LanguageChoice currentLanguage();

// `--lang CODE`, so QCommandLineParser accepts the option setUpLanguage() already read.
QCommandLineOption languageOption();

// main(): right after the QApplication, before any widget or translated text exists.
// Chooses, installs and returns the language; an unknown --lang value is reported on stderr.
QString setUpLanguage(const QStringList& args);

}  // namespace ns::ui
