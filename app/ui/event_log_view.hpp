#pragma once
// The event log as a table with its filters: by vehicle, by kind and by a text search (any
// column). The console's live event log dock (event_log_dock.hpp) and the log viewer's list of
// a recording's events (log_viewer_window.cpp) both show one.
#include <QSortFilterProxyModel>
#include <QWidget>

#include "app/ui/event_log_model.hpp"

QT_BEGIN_NAMESPACE
class QComboBox;
class QLabel;
class QLineEdit;
class QTableView;
QT_END_NAMESPACE

namespace ns::ui {

// Rows of one vehicle (empty: all), of one kind (empty: all), containing a text (empty: all).
class EventLogFilter : public QSortFilterProxyModel {
    Q_OBJECT
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setVehicle(const QString& vehicle);
    void setKind(const QString& kind);
    void setSearch(const QString& text);

protected:
    bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

private:
    QString vehicle_, kind_, search_;
};

class EventLogView : public QWidget {
    Q_OBJECT
public:
    explicit EventLogView(EventLogModel* model, QWidget* parent = nullptr);

    // A vehicle and kind the filter boxes offer (they grow as rows come in, too).
    void offerVehicle(const QString& vehicle);
    // Shows only `vehicle`'s rows of `kind` (either empty: all).
    void showOnly(const QString& vehicle, const QString& kind);
    void setSearch(const QString& text);

    EventLogFilter* filter() const { return filter_; }
    QTableView* table() const { return table_; }
    // How many rows the filters let through.
    int shownRows() const;

Q_SIGNALS:
    // The vehicle or kind filter changed (either empty: all).
    void filterChanged(const QString& vehicle, const QString& kind);

private:
    void offerKind(const QString& kind);
    void rowsArrived(int first, int last);
    void showDropped(std::size_t dropped);
    void applyChoice();
    static void selectData(QComboBox* box, const QString& data);

    EventLogModel* model_;
    EventLogFilter* filter_;
    QComboBox* vehicles_ = nullptr;
    QComboBox* kinds_ = nullptr;
    QLineEdit* search_ = nullptr;
    QLabel* dropped_ = nullptr;
    QTableView* table_ = nullptr;
    bool follow_ = true;  // scrolled to the newest row: stay there as rows come in
};

}  // namespace ns::ui
