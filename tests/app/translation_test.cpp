// Translations built into the console: both catalogues load from :/i18n and translate known
// strings; the language a start uses follows --lang, NANOSWARM_LANG, the saved menu choice, in
// that order; the main window comes up in Slovak with the Slovak catalogue installed; the
// language menu saves the choice and says, in both languages, that it applies at the next start.
// (tests/i18n checks that every string of the sources is translated.)
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QCoreApplication>
#include <QMenu>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTest>

#include "app/ui/main_window.hpp"
#include "app/ui/translator.hpp"
#include "console_fixture.hpp"

namespace {

// Every test leaves the process English with no saved choice, so the other suites' tests that
// share the process see the console as they expect.
class Translation : public ::testing::Test {
protected:
    void SetUp() override {
        console::app();
        QStandardPaths::setTestModeEnabled(true);  // QSettings goes to a scratch location
        ns::ui::saveLanguage(QString());
        qunsetenv("NANOSWARM_LANG");
    }
    void TearDown() override {
        ns::ui::installTranslators(QStringLiteral("en"));
        ns::ui::saveLanguage(QString());
        qunsetenv("NANOSWARM_LANG");
    }
};

QString tr(const char* context, const char* source) {
    return QCoreApplication::translate(context, source);
}

TEST_F(Translation, LanguageNamesAreNormalized) {
    EXPECT_EQ(ns::ui::normalizeLanguage(QStringLiteral("sk")), QStringLiteral("sk"));
    EXPECT_EQ(ns::ui::normalizeLanguage(QStringLiteral("sk_SK")), QStringLiteral("sk"));
    EXPECT_EQ(ns::ui::normalizeLanguage(QStringLiteral(" DE ")), QStringLiteral("de"));
    EXPECT_EQ(ns::ui::normalizeLanguage(QStringLiteral("de-AT")), QStringLiteral("de"));
    EXPECT_EQ(ns::ui::normalizeLanguage(QStringLiteral("de_DE.UTF-8")), QStringLiteral("de"));
    EXPECT_EQ(ns::ui::normalizeLanguage(QStringLiteral("en_US")), QStringLiteral("en"));
    EXPECT_TRUE(ns::ui::normalizeLanguage(QStringLiteral("fr")).isEmpty());
    EXPECT_TRUE(ns::ui::normalizeLanguage(QStringLiteral("C")).isEmpty());
    EXPECT_TRUE(ns::ui::normalizeLanguage(QString()).isEmpty());
}

TEST_F(Translation, CommandLineBeatsEnvironmentBeatsSavedChoice) {
    const QStringList plain{QStringLiteral("nanoswarm")};
    ns::ui::saveLanguage(QStringLiteral("de"));
    EXPECT_EQ(ns::ui::savedLanguage(), QStringLiteral("de"));
    auto c = ns::ui::chooseLanguage(plain);
    EXPECT_EQ(c.code, QStringLiteral("de"));
    EXPECT_EQ(c.source, ns::ui::LanguageSource::Settings);

    qputenv("NANOSWARM_LANG", "sk_SK");
    c = ns::ui::chooseLanguage(plain);
    EXPECT_EQ(c.code, QStringLiteral("sk"));
    EXPECT_EQ(c.source, ns::ui::LanguageSource::Environment);

    c = ns::ui::chooseLanguage(
        {QStringLiteral("nanoswarm"), QStringLiteral("--lang"), QStringLiteral("en")});
    EXPECT_EQ(c.code, QStringLiteral("en"));
    EXPECT_EQ(c.source, ns::ui::LanguageSource::CommandLine);
    c = ns::ui::chooseLanguage({QStringLiteral("nanoswarm"), QStringLiteral("--lang=de")});
    EXPECT_EQ(c.code, QStringLiteral("de"));
    EXPECT_EQ(c.source, ns::ui::LanguageSource::CommandLine);

    // An unknown --lang falls through to the next source; an unknown variable likewise.
    c = ns::ui::chooseLanguage(
        {QStringLiteral("nanoswarm"), QStringLiteral("--lang"), QStringLiteral("fr")});
    EXPECT_EQ(c.code, QStringLiteral("sk"));
    qputenv("NANOSWARM_LANG", "klingon");
    c = ns::ui::chooseLanguage(plain);
    EXPECT_EQ(c.code, QStringLiteral("de"));
    // After `--` come file names, not options.
    c = ns::ui::chooseLanguage({QStringLiteral("nanoswarm"), QStringLiteral("--"),
                                QStringLiteral("--lang"), QStringLiteral("sk")});
    EXPECT_EQ(c.code, QStringLiteral("de"));
}

TEST_F(Translation, BothCataloguesAreBuiltInAndTranslateKnownStrings) {
    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("sk")));
    EXPECT_EQ(ns::ui::currentLanguage().code, QStringLiteral("sk"));
    EXPECT_EQ(tr("ns::ui::MainWindow", "&File"), QString::fromUtf8("&Súbor"));
    EXPECT_EQ(tr("ns::ui::MainWindow", "Take off"), QString::fromUtf8("Vzlietnuť"));
    EXPECT_EQ(tr("ns::widgets::SwarmTableModel", "Battery"), QString::fromUtf8("Batéria"));

    // Switching replaces the catalogue: no Slovak left behind.
    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("de")));
    EXPECT_EQ(tr("ns::ui::MainWindow", "&File"), QStringLiteral("&Datei"));
    EXPECT_EQ(tr("ns::ui::MainWindow", "Land"), QStringLiteral("Landen"));
    EXPECT_EQ(tr("ns::widgets::SwarmTableModel", "Battery"), QStringLiteral("Akku"));

    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("en")));
    EXPECT_EQ(tr("ns::ui::MainWindow", "&File"), QStringLiteral("&File"));
    EXPECT_FALSE(ns::ui::installTranslators(QStringLiteral("fr")));
    EXPECT_EQ(tr("ns::ui::MainWindow", "&File"), QStringLiteral("&File"));
}

QMenu* languageMenu(ns::ui::MainWindow& w) {
    return w.viewMenu() != nullptr ? w.viewMenu()->findChild<QMenu*>(QStringLiteral("languageMenu"))
                                   : nullptr;
}

TEST_F(Translation, MainWindowComesUpInSlovakAndTheMenuSavesTheNextLanguage) {
    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("sk")));
    console::Console c(1);
    auto& w = *c.window;
    EXPECT_EQ(w.fileMenu()->title(), QString::fromUtf8("&Súbor"));
    EXPECT_EQ(w.viewMenu()->title(), QString::fromUtf8("&Zobraziť"));
    EXPECT_TRUE(w.estopButton()->text().startsWith(QStringLiteral("E-STOP")));
    const auto* model = w.swarmTable()->swarmModel();
    bool battery = false;
    for (int col = 0; col < model->columnCount(); ++col) {
        const QString h = model->headerData(col, Qt::Horizontal, Qt::DisplayRole).toString();
        EXPECT_NE(h, QStringLiteral("Battery"));
        battery = battery || h == QString::fromUtf8("Batéria");
    }
    EXPECT_TRUE(battery) << "the swarm table's Battery column is not in Slovak";

    QMenu* menu = languageMenu(w);
    ASSERT_NE(menu, nullptr) << "View → Language is missing";
    EXPECT_EQ(menu->title(), QString::fromUtf8("&Jazyk"));
    QAction* german = nullptr;
    QStringList names;
    for (QAction* a : menu->actions()) {
        if (a->isCheckable()) {
            names << a->text();
            if (a->data().toString() == QStringLiteral("de")) {
                german = a;
            }
        }
    }
    EXPECT_EQ(names, (QStringList{QStringLiteral("English"), QString::fromUtf8("Slovenčina"),
                                  QStringLiteral("Deutsch")}));
    ASSERT_NE(german, nullptr);
    german->trigger();
    EXPECT_EQ(ns::ui::savedLanguage(), QStringLiteral("de"));
    EXPECT_TRUE(german->isChecked());
    // The running console stays Slovak; the note says what happens, in Slovak and in German.
    EXPECT_EQ(w.fileMenu()->title(), QString::fromUtf8("&Súbor"));
    auto* note = w.findChild<QMessageBox*>(QStringLiteral("languageNote"));
    ASSERT_NE(note, nullptr);
    EXPECT_TRUE(note->text().contains(QString::fromUtf8("od ďalšieho spustenia")))
        << note->text().toStdString();
    EXPECT_TRUE(note->text().contains(QString::fromUtf8("ab dem nächsten Start")))
        << note->text().toStdString();
    note->close();

    // The next start with no override uses the saved choice.
    EXPECT_EQ(ns::ui::chooseLanguage({QStringLiteral("nanoswarm")}).code, QStringLiteral("de"));
}

}  // namespace
