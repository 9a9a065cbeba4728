#pragma once
// An in-memory LogDataSource: per-channel samples cut into chunks of `chunk` samples with
// their min/max, answering overview() from the chunks only, as a file-backed source does.
#include <QList>
#include <QPointF>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>

#include "widgets/log_viewer/log_data.hpp"

namespace ns::widgets::test {

class VectorSource : public LogDataSource {
public:
    explicit VectorSource(int chunk = 50) : chunk_(chunk) {}
    void set(int channel, QList<QPointF> samples) { data_[channel] = std::move(samples); }
    const QList<QPointF>& data(int channel) const { return data_.at(channel); }
    mutable std::atomic<int> overview_calls{0};
    mutable std::atomic<int> sample_calls{0};

    LogEnvelope overview(int channel, double t0, double t1, int buckets) const override {
        ++overview_calls;
        LogEnvelope e;
        const double w = (t1 - t0) / buckets;
        for (int i = 0; i < buckets; ++i) {
            e.buckets.append(LogBucket{t0 + i * w, t0 + (i + 1) * w});
        }
        const auto it = data_.find(channel);
        if (it == data_.end()) {
            return e;
        }
        const auto& s = it->second;
        for (qsizetype k = 0; k < s.size(); k += chunk_) {
            const qsizetype end = std::min<qsizetype>(s.size(), k + chunk_);
            const double c0 = s[k].x();
            const double c1 = s[end - 1].x();
            if (c1 < t0 || c0 > t1) {
                continue;
            }
            double lo = s[k].y();
            double hi = lo;
            for (qsizetype j = k; j < end; ++j) {
                lo = std::min(lo, s[j].y());
                hi = std::max(hi, s[j].y());
            }
            const int a = std::clamp(static_cast<int>(std::floor((c0 - t0) / w)), 0, buckets - 1);
            const int b = std::clamp(static_cast<int>(std::floor((c1 - t0) / w)), 0, buckets - 1);
            for (int i = a; i <= b; ++i) {
                auto& bk = e.buckets[i];
                bk.vmin = bk.n ? std::min(bk.vmin, lo) : lo;
                bk.vmax = bk.n ? std::max(bk.vmax, hi) : hi;
                bk.n += end - k;
            }
            e.samples += end - k;
            ++e.chunks;
        }
        return e;
    }
    QList<QPointF> samples(int channel, double t0, double t1) const override {
        ++sample_calls;
        QList<QPointF> out;
        const auto it = data_.find(channel);
        if (it == data_.end()) {
            return out;
        }
        for (const auto& p : it->second) {
            if (p.x() >= t0 && p.x() <= t1) {
                out.append(p);
            }
        }
        return out;
    }

private:
    int chunk_;
    std::map<int, QList<QPointF>> data_;
};

inline QList<QPointF> sineSamples(double t0, double t1, double rate_hz, double freq_hz, double amp,
                                  double offset = 0.0) {
    QList<QPointF> out;
    const int n = static_cast<int>((t1 - t0) * rate_hz);
    for (int i = 0; i < n; ++i) {
        const double t = t0 + i / rate_hz;
        out.append(
            QPointF(t, offset + amp * std::sin(2 * M_PI * freq_hz * t) + 0.1 * std::sin(37.0 * t)));
    }
    return out;
}

}  // namespace ns::widgets::test
