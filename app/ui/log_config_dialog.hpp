#pragma once
// The log-configuration editor of the live plots: every variable of a vehicle's log TOC with its
// type, unit and description, a search over them, the vehicles to log them on and the rate.
// Below the list it says how the station will pack the choice into log blocks (the radio log
// client's own split, radio/log_client.hpp planLogBlocks), so the operator sees what a choice
// costs on the air before asking for it. Accepting it returns the choice; the main window then
// asks the station for the variables and opens a plot of them (docs/station.md, "Live plots").
#include <QDialog>
#include <QList>
#include <QPair>
#include <QStringList>
#include <cstdint>
#include <vector>

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QTreeWidget;
QT_END_NAMESPACE

namespace ns::ui {

struct LogTocItem {
    QString name;      // "group.name"
    uint8_t type = 0;  // CRTP log type code (core/crtp/log.hpp)
};

struct LogConfigChoice {
    QStringList variables;
    QList<int> vehicles;  // plot ids (the console's index + 1)
    double rate_hz = 50.0;
};

// "float", "uint8", …; "?" for a code the protocol does not define.
QString logTypeName(uint8_t type);
// The log blocks `variables` need (each at most 26 bytes of values); 0 if one does not fit.
int logBlocksFor(const QList<LogTocItem>& toc, const QStringList& variables);

class LogConfigDialog : public QDialog {
    Q_OBJECT
public:
    // `vehicles`: (plot id, roster name) of every vehicle; `checked`: the ones ticked at first.
    LogConfigDialog(const QList<LogTocItem>& toc, const QList<QPair<int, QString>>& vehicles,
                    const QList<int>& checked, QWidget* parent = nullptr);

    LogConfigChoice choice() const;
    void setChosen(const QStringList& variables);  // ticks these (tests, a saved choice)
    void setFilter(const QString& text);
    int visibleVariableCount() const;
    QString blocksText() const;

private:
    void buildList();
    QWidget* buildOptions();
    void updateBlocks();

    QList<LogTocItem> toc_;
    QLineEdit* search_ = nullptr;
    QTreeWidget* list_ = nullptr;
    QListWidget* vehicles_ = nullptr;
    QComboBox* rate_ = nullptr;
    QLabel* blocks_ = nullptr;
};

}  // namespace ns::ui
