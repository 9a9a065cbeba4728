#pragma once
// The rows of the event log (event_log_dock.hpp): what happened, when (station clock, s), to
// which vehicle (roster name) and of what kind. Bounded: past kMaxEventLogRows the oldest rows
// go, and droppedRows() says how many, so a long session neither grows without end nor hides
// that it lost its beginning.
#include <QAbstractTableModel>
#include <QString>

#include <cstddef>
#include <deque>

namespace ns::ui {

// The kinds the console's own log knows; a recording may name more (kindLabel shows them as
// they are).
inline constexpr const char* kEventKindEvent = "event";
inline constexpr const char* kEventKindRefusal = "refusal";
inline constexpr const char* kEventKindConsole = "console";
inline constexpr const char* kEventKindCommand = "command";
inline constexpr std::size_t kMaxEventLogRows = 20000;

struct EventLogEntry {
    double time_s = 0.0;
    QString vehicle;  // empty: the whole station
    QString kind;     // kEventKind…, or a recorded kind ("takeoff", "note", …)
    QString text;
};

// The kind in the operator's language ("refusal" → "odmietnutie").
QString eventKindLabel(const QString& kind);

class EventLogModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { TimeColumn, VehicleColumn, KindColumn, TextColumn, ColumnCount };

    explicit EventLogModel(QObject* parent = nullptr, std::size_t max_rows = kMaxEventLogRows);

    void append(const EventLogEntry& e);
    void clear();
    const EventLogEntry& entry(int row) const { return rows_[static_cast<std::size_t>(row)]; }
    std::size_t droppedRows() const { return dropped_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation,
                        int role = Qt::DisplayRole) const override;

Q_SIGNALS:
    void rowsDropped(std::size_t total);

private:
    std::deque<EventLogEntry> rows_;
    std::size_t max_rows_;
    std::size_t dropped_ = 0;
};

}  // namespace ns::ui
