#include "app/ui/mocap_settings_dialog.hpp"

#include <arpa/inet.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <chrono>

#include "app/station/mocap_source.hpp"
#include "app/station/roster_mocap_file.hpp"
#include "app/ui/console_session.hpp"
#include "app/ui/main_window.hpp"

namespace ns::ui {
namespace {

constexpr int kStatusPeriod_ms = 250;

std::optional<uint32_t> ipv4(const std::string& text) {
    in_addr a{};
    if (::inet_pton(AF_INET, text.c_str(), &a) != 1) {
        return std::nullopt;
    }
    return ntohl(a.s_addr);
}

QSpinBox* portBox(const char* name) {
    auto* box = new QSpinBox;
    box->setRange(1, 65535);
    box->setObjectName(QString::fromLatin1(name));
    return box;
}

QLineEdit* addressEdit(const char* name) {
    auto* edit = new QLineEdit;
    edit->setObjectName(QString::fromLatin1(name));
    edit->setPlaceholderText(QStringLiteral("192.168.1.10"));
    return edit;
}

}  // namespace

QString mocapSettingsProblem(const ns::station::MocapSettings& s) {
    const auto address = [](const std::string& a, const QString& what) {
        return ipv4(a) ? QString()
                       : QCoreApplication::translate(
                             "ns::ui::MocapSettingsDialog",
                             "%1: '%2' is not an IPv4 address like 192.168.1.10 (no host names)")
                             .arg(what, QString::fromStdString(a));
    };
    for (const QString& problem :
         {address(s.server_address,
                  QCoreApplication::translate("ns::ui::MocapSettingsDialog", "Server address")),
          address(s.local_address,
                  QCoreApplication::translate("ns::ui::MocapSettingsDialog", "Local interface")),
          address(s.multicast_group,
                  QCoreApplication::translate("ns::ui::MocapSettingsDialog", "Multicast group"))}) {
        if (!problem.isEmpty()) {
            return problem;
        }
    }
    if (!IN_MULTICAST(*ipv4(s.multicast_group))) {
        return QCoreApplication::translate(
                   "ns::ui::MocapSettingsDialog",
                   "Multicast group: %1 is not a multicast address (224.0.0.0 to 239.255.255.255)")
            .arg(QString::fromStdString(s.multicast_group));
    }
    if (s.type != "vrpn" && s.command_port == s.data_port) {
        return QCoreApplication::translate(
            "ns::ui::MocapSettingsDialog",
            "The command and data ports must differ (Motive: 1510 and 1511)");
    }
    if (!(s.scale > 0.0) || s.scale > 1000.0) {
        return QCoreApplication::translate(
            "ns::ui::MocapSettingsDialog",
            "Length unit: the scale must be above 0 and at most 1000");
    }
    return {};
}

MocapSettingsDialog::MocapSettingsDialog(ConsoleSession& session, QWidget* parent)
    : QDialog(parent), session_(session) {
    setWindowTitle(tr("Motion capture"));
    buildFields();
    buildButtons();
    poll_.setInterval(kStatusPeriod_ms);
    connect(&poll_, &QTimer::timeout, this, &MocapSettingsDialog::refreshStatus);
    reload();
}

void MocapSettingsDialog::buildFields() {
    type_ = new QComboBox;
    type_->setObjectName(QStringLiteral("type"));
    type_->addItem(tr("NatNet (OptiTrack Motive)"), QStringLiteral("optitrack"));
    type_->addItem(tr("VRPN (Vicon Tracker, Qualisys QTM, Motive)"), QStringLiteral("vrpn"));
    server_ = addressEdit("server");
    local_ = addressEdit("local");
    local_->setPlaceholderText(QStringLiteral("0.0.0.0"));
    transmission_ = new QComboBox;
    transmission_->setObjectName(QStringLiteral("transmission"));
    transmission_->addItem(tr("Multicast"), true);
    transmission_->addItem(tr("Unicast"), false);
    group_ = addressEdit("group");
    group_->setPlaceholderText(QStringLiteral("239.255.42.99"));
    command_port_ = portBox("commandPort");
    data_port_ = portBox("dataPort");
    up_axis_ = new QComboBox;
    up_axis_->setObjectName(QStringLiteral("upAxis"));
    up_axis_->addItem(tr("Z up"), false);
    up_axis_->addItem(tr("Y up (Motive's default)"), true);
    unit_ = new QComboBox;
    unit_->setObjectName(QStringLiteral("lengthUnit"));
    unit_->addItem(tr("metres"), 1.0);
    unit_->addItem(tr("centimetres"), 0.01);
    unit_->addItem(tr("millimetres"), 0.001);
    vrpn_port_ = portBox("vrpnPort");

    auto* form = new QFormLayout;
    form->addRow(tr("Source"), type_);
    form->addRow(tr("Server address"), server_);
    form->addRow(tr("Local interface"), local_);
    form->addRow(tr("Transmission"), transmission_);
    form->addRow(tr("Multicast group"), group_);
    form->addRow(tr("Command port"), command_port_);
    form->addRow(tr("Data port"), data_port_);
    form->addRow(tr("Up axis"), up_axis_);
    form->addRow(tr("Length unit"), unit_);
    form->addRow(tr("VRPN port"), vrpn_port_);

    note_ = new QLabel;
    note_->setObjectName(QStringLiteral("note"));
    note_->setWordWrap(true);
    error_ = new QLabel;
    error_->setObjectName(QStringLiteral("error"));
    error_->setWordWrap(true);
    error_->setStyleSheet(QStringLiteral("color: #b00020;"));
    notice_ = new QLabel;
    notice_->setObjectName(QStringLiteral("notice"));
    notice_->setWordWrap(true);
    status_ = new QLabel;
    status_->setObjectName(QStringLiteral("status"));
    status_->setWordWrap(true);
    status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(note_);
    layout->addLayout(form);
    layout->addWidget(error_);
    layout->addWidget(notice_);
    layout->addWidget(status_);
}

void MocapSettingsDialog::buildButtons() {
    auto* box = new QDialogButtonBox;
    apply_ = box->addButton(tr("Apply"), QDialogButtonBox::ApplyRole);
    apply_->setObjectName(QStringLiteral("apply"));
    save_ = box->addButton(tr("Save to roster"), QDialogButtonBox::ActionRole);
    save_->setObjectName(QStringLiteral("saveToRoster"));
    QPushButton* close = box->addButton(QDialogButtonBox::Close);
    close->setObjectName(QStringLiteral("close"));
    // No default button: Enter in a field must not restart the motion capture by itself.
    for (QPushButton* b : {apply_, save_, close}) {
        b->setAutoDefault(false);
        b->setDefault(false);
    }
    connect(apply_, &QPushButton::clicked, this, &MocapSettingsDialog::apply);
    connect(save_, &QPushButton::clicked, this, &MocapSettingsDialog::saveToRoster);
    connect(close, &QPushButton::clicked, this, &QDialog::reject);
    layout()->addWidget(box);
}

void MocapSettingsDialog::setSettings(const ns::station::MocapSettings& s) {
    type_->setCurrentIndex(s.type == "vrpn" ? 1 : 0);
    server_->setText(QString::fromStdString(s.server_address));
    local_->setText(QString::fromStdString(s.local_address));
    transmission_->setCurrentIndex(s.multicast ? 0 : 1);
    group_->setText(QString::fromStdString(s.multicast_group));
    command_port_->setValue(s.command_port);
    data_port_->setValue(s.data_port);
    up_axis_->setCurrentIndex(s.y_up ? 1 : 0);
    int unit = unit_->findData(s.scale);
    if (unit < 0) {
        // A roster's own `scale`: kept as a choice of its own.
        unit_->addItem(tr("× %1 (the roster's scale)").arg(s.scale), s.scale);
        unit = unit_->count() - 1;
    }
    unit_->setCurrentIndex(unit);
    vrpn_port_->setValue(s.vrpn_port);
}

ns::station::MocapSettings MocapSettingsDialog::settings() const {
    ns::station::MocapSettings s;
    s.type = type_->currentData().toString().toStdString();
    s.server_address = server_->text().trimmed().toStdString();
    s.local_address = local_->text().trimmed().toStdString();
    s.multicast = transmission_->currentData().toBool();
    s.multicast_group = group_->text().trimmed().toStdString();
    s.command_port = static_cast<uint16_t>(command_port_->value());
    s.data_port = static_cast<uint16_t>(data_port_->value());
    s.y_up = up_axis_->currentData().toBool();
    s.scale = unit_->currentData().toDouble();
    s.vrpn_port = static_cast<uint16_t>(vrpn_port_->value());
    return s;
}

void MocapSettingsDialog::reload() {
    error_->clear();
    notice_->clear();
    if (const auto s = session_.mocapSettings()) {
        setSettings(*s);
        setReadOnly(false,
                    session_.liveRosterFile().empty()
                        ? QString()
                        : tr("From %1 and the command line.")
                              .arg(QString::fromStdString(session_.liveRosterFile().string())));
    } else {
        setSettings(ns::station::MocapSettings{});
        setReadOnly(true, session_.replaying()
                              ? tr("The poses are replayed from a recording: there is no motion "
                                   "capture to set.")
                              : tr("The built-in simulated swarm gets its poses from the "
                                   "simulator: nothing to set here. Start nanoswarm with "
                                   "--roster FILE to use a lab's motion capture."));
    }
    refreshStatus();
}

void MocapSettingsDialog::setReadOnly(bool on, const QString& note) {
    read_only_ = on;
    note_->setText(note);
    note_->setVisible(!note.isEmpty());
    for (QLineEdit* e : {server_, local_, group_}) {
        e->setReadOnly(on);
    }
    for (QSpinBox* b : {command_port_, data_port_, vrpn_port_}) {
        b->setReadOnly(on);
    }
    for (QComboBox* c : {type_, transmission_, up_axis_, unit_}) {
        c->setEnabled(!on);
    }
    apply_->setEnabled(!on);
    save_->setEnabled(!on && !session_.liveRosterFile().empty());
}

std::optional<ns::station::MocapSettings> MocapSettingsDialog::checkedSettings() {
    const ns::station::MocapSettings s = settings();
    if (const QString problem = mocapSettingsProblem(s); !problem.isEmpty()) {
        showError(problem);
        return std::nullopt;
    }
    error_->clear();
    return s;
}

bool MocapSettingsDialog::apply() {
    notice_->clear();
    if (read_only_) {
        return false;
    }
    const auto s = checkedSettings();
    if (!s) {
        return false;
    }
    const std::string why = session_.restartMocap(*s);
    refreshStatus();
    if (!why.empty()) {
        showError(QString::fromStdString(why));
        return false;
    }
    notice_->setText(tr("Motion capture restarted."));
    return true;
}

bool MocapSettingsDialog::saveToRoster() {
    notice_->clear();
    const std::filesystem::path file = session_.liveRosterFile();
    if (read_only_ || file.empty()) {
        return false;
    }
    const auto s = checkedSettings();
    if (!s) {
        return false;
    }
    try {
        ns::station::saveMocapSettings(file, *s);
    } catch (const ns::station::RosterError& e) {
        showError(tr("Not saved: %1").arg(QString::fromStdString(e.what())));
        return false;
    }
    notice_->setText(tr("Saved to the motion_capture section of %1.")
                         .arg(QString::fromStdString(file.string())));
    return true;
}

void MocapSettingsDialog::refreshStatus() {
    ns::station::MocapSource* m = session_.mocap();
    if (m == nullptr) {
        status_->setText(tr("No motion capture source."));
        return;
    }
    const ns::station::MocapStats st = m->stats();
    const bool fresh = st.last_frame_age && *st.last_frame_age < std::chrono::milliseconds(500);
    QString text = tr("%1: %2 Hz, %3 frames")
                       .arg(QString::fromStdString(m->name()))
                       .arg(fresh ? st.rate_hz : 0.0, 0, 'f', 0)
                       .arg(st.frames);
    if (!m->running()) {
        text += tr(" (stopped)");
    }
    if (!st.last_error.empty()) {
        text += QStringLiteral("\n") + QString::fromStdString(st.last_error);
    }
    status_->setText(text);
}

void MocapSettingsDialog::showError(const QString& text) {
    error_->setText(text);
}

QString MocapSettingsDialog::errorText() const {
    return error_->text();
}

QString MocapSettingsDialog::noticeText() const {
    return notice_->text();
}

QString MocapSettingsDialog::statusText() const {
    return status_->text();
}

void MocapSettingsDialog::showEvent(QShowEvent* event) {
    QDialog::showEvent(event);
    poll_.start();
    refreshStatus();
}

void MocapSettingsDialog::hideEvent(QHideEvent* event) {
    poll_.stop();
    QDialog::hideEvent(event);
}

void installMocapSettings(MainWindow& window) {
    auto* dialog = new MocapSettingsDialog(window.session(), &window);
    dialog->setObjectName(QStringLiteral("mocapSettingsDialog"));
    QAction* open = window.toolsMenu()->addAction(
        QCoreApplication::translate("ns::ui::MocapSettingsDialog", "&Motion capture…"));
    open->setObjectName(QStringLiteral("mocapSettingsAction"));
    QObject::connect(open, &QAction::triggered, dialog, [dialog] {
        if (!dialog->isVisible()) {
            dialog->reload();
        }
        dialog->show();
        dialog->raise();
    });
    QObject::connect(dialog, &QDialog::finished, dialog, [dialog] { dialog->hide(); });
}

}  // namespace ns::ui
