#pragma once
// Tools → Motion capture…: the session's mocap settings (docs/mocap-natnet.md,
// docs/mocap-vrpn.md) — source type, the Motive / VRPN server's address, this machine's
// interface, multicast group or unicast, the command and data ports, the up axis, the length
// unit and the VRPN port — pre-filled from what the session runs. Apply restarts the session's
// mocap source with them (ConsoleSession::restartMocap) and the status line below shows the
// source live: its name, rate, frames and last error ("NatNet: no answer from …"). Save to
// roster writes them into the loaded roster file's motion_capture section, every other key
// kept (app/station/roster_mocap_file.hpp). The built-in simulated swarm and a replay have no
// mocap to set: the dialog then shows the defaults read-only with a note. Space and Esc stay
// the E-STOP here as everywhere (estop_keys.hpp): Close closes it.
#include <QDialog>
#include <QString>
#include <QTimer>
#include <optional>

#include "app/station/roster.hpp"

class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace ns::ui {

class ConsoleSession;
class MainWindow;

// What is wrong with `s`, in the operator's language, or empty: IPv4 addresses, a multicast
// group inside 224.0.0.0/4, ports 1..65535 (and command ≠ data port), a scale above 0.
QString mocapSettingsProblem(const ns::station::MocapSettings& s);

class MocapSettingsDialog : public QDialog {
    Q_OBJECT
public:
    explicit MocapSettingsDialog(ConsoleSession& session, QWidget* parent = nullptr);

    // The fields from `s` / as the fields say (not checked).
    void setSettings(const ns::station::MocapSettings& s);
    ns::station::MocapSettings settings() const;
    // From the session (its running settings, or the defaults when it has none).
    void reload();
    // Checked settings, or nothing (errorText() says why).
    std::optional<ns::station::MocapSettings> checkedSettings();

    bool readOnly() const { return read_only_; }
    QString errorText() const;
    QString noticeText() const;
    QString statusText() const;

public Q_SLOTS:
    bool apply();         // restarts the session's source; false: errorText() says why
    bool saveToRoster();  // false: errorText() says why
    void refreshStatus();

protected:
    void showEvent(QShowEvent* event) override;
    void hideEvent(QHideEvent* event) override;  // no status polling while nobody looks

private:
    void buildFields();
    void buildButtons();
    void setReadOnly(bool on, const QString& note);
    void showError(const QString& text);

    ConsoleSession& session_;
    bool read_only_ = false;
    QComboBox* type_ = nullptr;
    QLineEdit* server_ = nullptr;
    QLineEdit* local_ = nullptr;
    QComboBox* transmission_ = nullptr;
    QLineEdit* group_ = nullptr;
    QSpinBox* command_port_ = nullptr;
    QSpinBox* data_port_ = nullptr;
    QComboBox* up_axis_ = nullptr;
    QComboBox* unit_ = nullptr;
    QSpinBox* vrpn_port_ = nullptr;
    QLabel* note_ = nullptr;
    QLabel* error_ = nullptr;
    QLabel* notice_ = nullptr;
    QLabel* status_ = nullptr;
    QPushButton* apply_ = nullptr;
    QPushButton* save_ = nullptr;
    QTimer poll_;
};

// Tools → Motion capture…, on one dialog owned by the window (object name
// "mocapSettingsDialog").
void installMocapSettings(MainWindow& window);

}  // namespace ns::ui
