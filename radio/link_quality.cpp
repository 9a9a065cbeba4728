#include "radio/link_quality.hpp"

#include <algorithm>

namespace ns::radio {

LinkQualityWindow::LinkQualityWindow(std::size_t window)
    : ring_(std::max<std::size_t>(window, 1)) {}

void LinkQualityWindow::add(bool acked, unsigned retries, unsigned arc) {
    ring_[next_] = {acked, static_cast<uint8_t>(std::min(retries, 15u)),
                    static_cast<uint8_t>(std::min(arc, 15u))};
    next_ = (next_ + 1) % ring_.size();
    count_ = std::min(count_ + 1, ring_.size());
}

void LinkQualityWindow::clear() {
    next_ = 0;
    count_ = 0;
}

double LinkQualityWindow::ackRate() const {
    if (count_ == 0) {
        return 0.0;
    }
    std::size_t acked = 0;
    for (std::size_t i = 0; i < count_; ++i) {
        acked += ring_[i].acked ? 1 : 0;
    }
    return static_cast<double>(acked) / static_cast<double>(count_);
}

double LinkQualityWindow::quality_pct() const {
    if (count_ == 0) {
        return 0.0;
    }
    double sum = 0.0;
    for (std::size_t i = 0; i < count_; ++i) {
        const Sample& s = ring_[i];
        if (s.acked) {
            const double attempts = s.arc + 1.0;
            sum += std::max(0.0, attempts - s.retries) / attempts;
        }
    }
    return 100.0 * sum / static_cast<double>(count_);
}

double LinkQualityWindow::packetLoss() const {
    double attempts = 0.0;
    double acks = 0.0;
    for (std::size_t i = 0; i < count_; ++i) {
        const Sample& s = ring_[i];
        attempts += s.acked ? s.retries + 1.0 : s.arc + 1.0;
        acks += s.acked ? 1.0 : 0.0;
    }
    return attempts > 0.0 ? 1.0 - acks / attempts : 0.0;
}

double LinkQualityWindow::meanRetries() const {
    double retries = 0.0;
    double acked = 0.0;
    for (std::size_t i = 0; i < count_; ++i) {
        if (ring_[i].acked) {
            retries += ring_[i].retries;
            acked += 1.0;
        }
    }
    return acked > 0.0 ? retries / acked : 0.0;
}

}  // namespace ns::radio
