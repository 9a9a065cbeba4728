// The engine's messages in the console's language (app/ui/engine_messages.hpp): every message id
// has a text, the same English as the engine's; in Slovak and German each is translated; a
// refusal of the running station reaches the console's event log in Slovak; and Qt's own strings
// (a dialog's Cancel) come in Slovak from Qt's catalogue.
#include "app/ui/engine_messages.hpp"

#include <gtest/gtest.h>

#include <QDialogButtonBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QStandardPaths>

#include "app/ui/event_log_dock.hpp"
#include "app/ui/translator.hpp"
#include "console_fixture.hpp"

namespace {

using ns::station::MessageId;
using ns::station::stationMessage;

class EngineMessages : public ::testing::Test {
protected:
    void SetUp() override {
        console::app();
        QStandardPaths::setTestModeEnabled(true);
    }
    void TearDown() override { ns::ui::installTranslators(QStringLiteral("en")); }
};

// A template with words in it (not just "%1: %2").
bool hasWords(const char* source) {
    QString s = QString::fromUtf8(source);
    s.remove(QRegularExpression(QStringLiteral("%[1-9P]")));
    return s.contains(QRegularExpression(QStringLiteral("[A-Za-z]")));
}

TEST_F(EngineMessages, EveryIdHasTheEnginesEnglishAndIsTranslatedInBothLanguages) {
    for (const char* lang : {"sk", "de"}) {
        ASSERT_TRUE(ns::ui::installTranslators(QString::fromLatin1(lang)));
        for (std::size_t i = 0; i < ns::station::kMessageIdCount; ++i) {
            const auto id = static_cast<MessageId>(i);
            if (id == MessageId::Verbatim) {
                continue;
            }
            const char* source = ns::ui::engineMessageSource(id);
            ASSERT_NE(source, nullptr) << ns::station::messageIdName(id) << ": no UI text";
            EXPECT_STREQ(source, ns::station::englishTemplate(id))
                << ns::station::messageIdName(id) << ": the UI's English differs from the engine's";
            if (hasWords(source)) {
                EXPECT_NE(QCoreApplication::translate("EngineMessage", source),
                          QString::fromUtf8(source))
                    << lang << " " << ns::station::messageIdName(id) << ": not translated";
            }
        }
    }
}

TEST_F(EngineMessages, ARefusalReadsInSlovakWithItsReasonsAndArguments) {
    const auto m = stationMessage(
        MessageId::TakeoffRefused, {},
        {stationMessage(MessageId::NoLink, {"cf1"}),
         stationMessage(MessageId::NotOnTheGround, {"cf2"},
                        {ns::station::modeMessage(ns::station::PilotMode::Hovering)})});
    EXPECT_EQ(ns::ui::engineText(m),
              QStringLiteral("take-off refused: cf1: no link, cf2: hovering, not on the ground"));
    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("sk")));
    EXPECT_EQ(
        ns::ui::engineText(m),
        QString::fromUtf8("vzlet odmietnutý: cf1: bez spojenia, cf2: vznáša sa, nie je na zemi"));
    // A text from outside the engine stays as it is.
    EXPECT_EQ(ns::ui::engineText(ns::station::CommandResult::fail(std::string("as it is"))),
              QStringLiteral("as it is"));
}

TEST_F(EngineMessages, TheStationsRefusalReachesTheSlovakEventLogInSlovak) {
    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("sk")));
    console::Console c(2);
    ASSERT_TRUE(c.waitReady()) << c.describe();
    auto g = c.window->station().goTo({{"cf2", ns::Vec3(0, 0, 1), std::nullopt}});
    const auto r = g.get();
    ASSERT_FALSE(r.ok);
    EXPECT_EQ(r.message.rfind("go-to refused: cf2: grounded, not hovering", 0), 0u) << r.message;
    const ns::ui::EventLogModel& m = *c.window->eventLog()->model();
    const QString slovak = QString::fromUtf8("presun odmietnutý: cf2: na zemi, nevznáša sa");
    auto found = [&] {
        for (int i = 0; i < m.rowCount(); ++i) {
            if (m.entry(i).kind == QLatin1String(ns::ui::kEventKindRefusal) &&
                m.entry(i).text == slovak) {
                return true;
            }
        }
        return false;
    };
    EXPECT_TRUE(console::waitFor(found, 2000));
    // No row of the log is the engine's English (the connect sequence's "connected" included).
    for (int i = 0; i < m.rowCount(); ++i) {
        const auto& e = m.entry(i);
        if (e.kind == QLatin1String(ns::ui::kEventKindEvent)) {
            EXPECT_FALSE(e.text.startsWith(QStringLiteral("connect"))) << e.text.toStdString();
        }
    }
    EXPECT_EQ(m.headerData(ns::ui::EventLogModel::VehicleColumn, Qt::Horizontal).toString(),
              QStringLiteral("Dron"));
}

TEST_F(EngineMessages, QtsOwnButtonsReadInSlovak) {
    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("sk")));
    QDialogButtonBox box(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    EXPECT_EQ(box.button(QDialogButtonBox::Cancel)->text().remove(QLatin1Char('&')),
              QString::fromUtf8("Zrušiť"));
    // Every standard button, not only Cancel (Debian's qtbase_sk lacks them in Qt 6's context).
    for (const char* source : ns::ui::standardButtonSources()) {
        if (QString::fromLatin1(source) != QStringLiteral("OK")) {
            EXPECT_NE(QCoreApplication::translate("QPlatformTheme", source),
                      QString::fromLatin1(source))
                << source;
        }
    }
    ASSERT_TRUE(ns::ui::installTranslators(QStringLiteral("de")));
    QDialogButtonBox de(QDialogButtonBox::Cancel);
    EXPECT_EQ(de.button(QDialogButtonBox::Cancel)->text().remove(QLatin1Char('&')),
              QStringLiteral("Abbrechen"));
}

}  // namespace
