#include "app/ui/translator.hpp"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QRegularExpression>
#include <QSettings>
#include <QTranslator>
#include <cstdio>

namespace ns::ui {
namespace {

const QString kSettingsKey = QStringLiteral("ui/language");

// The translators live as children of the application, so they go with it; the pointers notice.
struct Installed {
    QPointer<QTranslator> console;
    QPointer<QTranslator> qt;
    LanguageChoice choice{QStringLiteral("en"), LanguageSource::Default};
};

Installed& installed() {
    static Installed state;
    return state;
}

QSettings settings() {
    return QSettings(QStringLiteral("nanoswarm"), QStringLiteral("nanoswarm"));
}

// The text after `--lang` / `--lang=`, as typed; null when the option is absent.
QString rawLanguageArgument(const QStringList& args) {
    const QString flag = QStringLiteral("--lang");
    for (qsizetype i = 1; i < args.size(); ++i) {
        if (args[i] == QStringLiteral("--")) {
            break;  // what follows are file names
        }
        if (args[i] == flag && i + 1 < args.size()) {
            return args[i + 1];
        }
        if (args[i].startsWith(flag + QLatin1Char('='))) {
            return args[i].mid(flag.size() + 1);
        }
    }
    return {};
}

void removeTranslator(QPointer<QTranslator>& t) {
    if (t) {
        QCoreApplication::removeTranslator(t);
        delete t;
    }
    t = nullptr;
}

}  // namespace

const std::vector<UiLanguage>& uiLanguages() {
    static const std::vector<UiLanguage> languages{
        {QStringLiteral("en"), QStringLiteral("English")},
        {QStringLiteral("sk"), QString::fromUtf8("Slovenčina")},
        {QStringLiteral("de"), QStringLiteral("Deutsch")},
    };
    return languages;
}

QString normalizeLanguage(const QString& name) {
    // The language part of a locale name: "de_AT.UTF-8" → "de".
    QString code = name.trimmed().toLower();
    const auto cut = code.indexOf(QRegularExpression(QStringLiteral("[_.@-]")));
    if (cut >= 0) {
        code.truncate(cut);
    }
    for (const auto& l : uiLanguages()) {
        if (l.code == code) {
            return code;
        }
    }
    return {};
}

QString languageFromArguments(const QStringList& args) {
    return normalizeLanguage(rawLanguageArgument(args));
}

QString savedLanguage() {
    return normalizeLanguage(settings().value(kSettingsKey).toString());
}

void saveLanguage(const QString& code) {
    auto s = settings();
    if (const QString c = normalizeLanguage(code); c.isEmpty()) {
        s.remove(kSettingsKey);  // back to the system's language
    } else {
        s.setValue(kSettingsKey, c);
    }
    s.sync();
}

LanguageChoice chooseLanguage(const QStringList& args) {
    if (const QString c = languageFromArguments(args); !c.isEmpty()) {
        return {c, LanguageSource::CommandLine};
    }
    if (const QString c = normalizeLanguage(qEnvironmentVariable("NANOSWARM_LANG")); !c.isEmpty()) {
        return {c, LanguageSource::Environment};
    }
    if (const QString c = savedLanguage(); !c.isEmpty()) {
        return {c, LanguageSource::Settings};
    }
    if (const QString c = normalizeLanguage(QLocale::system().name()); !c.isEmpty()) {
        return {c, LanguageSource::System};
    }
    return {QStringLiteral("en"), LanguageSource::Default};
}

bool installTranslators(const QString& code) {
    auto& state = installed();
    removeTranslator(state.console);
    removeTranslator(state.qt);
    const QString lang = normalizeLanguage(code);
    state.choice.code = QStringLiteral("en");
    if (lang.isEmpty() || lang == QStringLiteral("en")) {
        return lang == QStringLiteral("en");
    }
    auto* console = new QTranslator(QCoreApplication::instance());
    if (!console->load(QStringLiteral(":/i18n/nanoswarm_%1.qm").arg(lang))) {
        delete console;
        return false;
    }
    QCoreApplication::installTranslator(console);
    state.console = console;
    // Qt's own strings (OK / Cancel, file dialogs); optional: without them those stay English.
    auto* qt = new QTranslator(QCoreApplication::instance());
    if (qt->load(QLocale(lang), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt);
        state.qt = qt;
    } else {
        delete qt;
    }
    state.choice.code = lang;
    return true;
}

const std::vector<const char*>& standardButtonSources() {
    // The sources of QPlatformTheme::defaultStandardButtonText (Qt 6.4), for lupdate.
    static const std::vector<const char*> kSources = {
        QT_TRANSLATE_NOOP("QPlatformTheme", "OK"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Save"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Save All"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Open"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "&Yes"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Yes to &All"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "&No"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "N&o to All"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Abort"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Retry"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Ignore"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Close"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Cancel"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Discard"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Help"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Apply"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Reset"),
        QT_TRANSLATE_NOOP("QPlatformTheme", "Restore Defaults"),
    };
    return kSources;
}

LanguageChoice currentLanguage() {
    return installed().choice;
}

QCommandLineOption languageOption() {
    return QCommandLineOption(
        QStringLiteral("lang"),
        QCoreApplication::translate("ns::ui::Translator",
                                    "Language of the console: en, sk or de (default: the one "
                                    "chosen in View → Language, else the system's)."),
        QStringLiteral("CODE"));
}

QString setUpLanguage(const QStringList& args) {
    LanguageChoice choice = chooseLanguage(args);
    if (!installTranslators(choice.code)) {
        std::fprintf(stderr, "nanoswarm: no '%s' translation built in; using English\n",
                     qPrintable(choice.code));
        choice = {QStringLiteral("en"), LanguageSource::Default};
    }
    installed().choice = choice;
    // An unknown --lang value: say so instead of silently ignoring it.
    if (const QString raw = rawLanguageArgument(args);
        !raw.isEmpty() && normalizeLanguage(raw).isEmpty()) {
        std::fprintf(stderr, "nanoswarm: unknown language '%s' (en, sk, de); using %s\n",
                     qPrintable(raw), qPrintable(choice.code));
    }
    return choice.code;
}

}  // namespace ns::ui
