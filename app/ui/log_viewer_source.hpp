#pragma once
// The recorder's LogReader seen through the log viewer's plain-data interface, and the
// listings converted once at open.
#include <QList>
#include <memory>

#include "app/recorder/log_reader.hpp"
#include "widgets/log_viewer/log_data.hpp"

namespace ns::ui {

class LogReaderSource : public ns::widgets::LogDataSource {
public:
    explicit LogReaderSource(std::shared_ptr<const ns::rec::LogReader> reader)
        : reader_(std::move(reader)) {}
    ns::widgets::LogEnvelope overview(int channel, double t0_s, double t1_s,
                                      int buckets) const override;
    QList<QPointF> samples(int channel, double t0_s, double t1_s) const override;
    const ns::rec::LogReader& reader() const { return *reader_; }

private:
    std::shared_ptr<const ns::rec::LogReader> reader_;
};

struct LogListings {
    QList<ns::widgets::LogVehicleDesc> vehicles;
    QList<ns::widgets::LogChannelDesc> channels;
    QList<ns::widgets::PlotEvent> events;
    double t0_s = 0.0;
    double t1_s = 1.0;
};
LogListings logListings(const ns::rec::LogReader& reader);

}  // namespace ns::ui
