#pragma once
// The channels of a recording, one branch per vehicle; checking a channel plots it. The filter
// box keeps the channels whose name (or vehicle) contains the text.
#include <QList>
#include <QWidget>

#include "widgets/log_viewer/log_data.hpp"

QT_BEGIN_NAMESPACE
class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;
QT_END_NAMESPACE

namespace ns::widgets {

class ChannelTree : public QWidget {
    Q_OBJECT
public:
    explicit ChannelTree(QWidget* parent = nullptr);

    void setChannels(const QList<LogVehicleDesc>& vehicles, const QList<LogChannelDesc>& channels);
    void setFilter(const QString& text);
    // Without emitting channelToggled (the plots changed it).
    void setChecked(int channel, bool checked);
    bool isChecked(int channel) const;
    int visibleChannelCount() const;
    QTreeWidget* tree() const { return tree_; }
    QLineEdit* filterEdit() const { return filter_; }

Q_SIGNALS:
    void channelToggled(int channel, bool checked);

private:
    QTreeWidgetItem* item(int channel) const;
    QLineEdit* filter_ = nullptr;
    QTreeWidget* tree_ = nullptr;
    bool quiet_ = false;
};

}  // namespace ns::widgets
