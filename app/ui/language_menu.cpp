#include "app/ui/language_menu.hpp"

#include <QAction>
#include <QActionGroup>
#include <QCoreApplication>
#include <QMenu>
#include <QMessageBox>
#include <QTranslator>

#include "app/ui/main_window.hpp"
#include "app/ui/translator.hpp"

namespace ns::ui {
namespace {

constexpr const char* kContext = "ns::ui::LanguageMenu";
const char* const kNextStart =
    QT_TRANSLATE_NOOP("ns::ui::LanguageMenu", "The console will be in %1 from its next start.");

QString nativeName(const QString& code) {
    for (const auto& l : uiLanguages()) {
        if (l.code == code) {
            return l.native_name;
        }
    }
    return code;
}

// `source` as the catalogue of `code` has it, whatever language this process runs in.
QString inLanguage(const QString& code, const char* source) {
    QTranslator t;
    if (code != QStringLiteral("en") &&
        t.load(QStringLiteral(":/i18n/nanoswarm_%1.qm").arg(code))) {
        const QString s = t.translate(kContext, source);
        if (!s.isEmpty()) {
            return s;
        }
    }
    return QString::fromUtf8(source);
}

void showNextStartNote(MainWindow& window, const QString& code) {
    const QString now = currentLanguage().code;
    QString text =
        QCoreApplication::translate("ns::ui::LanguageMenu", kNextStart).arg(nativeName(code));
    if (code != now) {
        text += QStringLiteral("\n\n") + inLanguage(code, kNextStart).arg(nativeName(code));
    }
    const auto source = currentLanguage().source;
    if (source == LanguageSource::CommandLine || source == LanguageSource::Environment) {
        text += QStringLiteral("\n\n") +
                QCoreApplication::translate(
                    "ns::ui::LanguageMenu",
                    "This start's language was set by %1, which takes precedence "
                    "over this menu while it is given.")
                    .arg(source == LanguageSource::CommandLine ? QStringLiteral("--lang")
                                                               : QStringLiteral("NANOSWARM_LANG"));
    }
    auto* box = new QMessageBox(QMessageBox::Information,
                                QCoreApplication::translate("ns::ui::LanguageMenu", "Language"),
                                text, QMessageBox::Ok, &window);
    box->setObjectName(QStringLiteral("languageNote"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();  // not modal to the application: the console keeps flying
}

}  // namespace

void installLanguageMenu(MainWindow& window) {
    QMenu* view = window.viewMenu();
    if (view == nullptr) {
        return;
    }
    view->addSeparator();
    QMenu* menu = view->addMenu(QCoreApplication::translate("ns::ui::LanguageMenu", "&Language"));
    menu->setObjectName(QStringLiteral("languageMenu"));
    auto* group = new QActionGroup(menu);
    group->setExclusive(true);
    // The checked entry is what the next start uses when nothing overrides it.
    const QString running = currentLanguage().code;
    const QString saved = savedLanguage();
    const QString next = saved.isEmpty() ? running : saved;
    auto* pending = new QAction(menu);
    pending->setEnabled(false);
    auto showPending = [pending, running](const QString& code) {
        pending->setText(
            QCoreApplication::translate("ns::ui::LanguageMenu", "Now %1; %2 from the next start")
                .arg(nativeName(running), nativeName(code)));
        pending->setVisible(code != running);
    };
    for (const auto& l : uiLanguages()) {
        QAction* a = menu->addAction(l.native_name);
        a->setData(l.code);
        a->setCheckable(true);
        a->setChecked(l.code == next);
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, &window, [&window, code = l.code, showPending] {
            if (code == savedLanguage()) {
                return;  // picked again: nothing changes
            }
            saveLanguage(code);
            showPending(code);
            if (code != currentLanguage().code) {
                showNextStartNote(window, code);
            }
        });
    }
    menu->addSeparator();
    menu->addAction(pending);
    showPending(next);
}

}  // namespace ns::ui
