#pragma once
// Rolling link statistics over the last N transfers, derived from the Crazyradio status byte
// (docs/crtp.md, docs/protocol.md: the ground station owns "link quality"; cflib uses the retry
// count).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace ns::radio {

class LinkQualityWindow {
public:
    explicit LinkQualityWindow(std::size_t window = 100);

    // One transfer: acked or not, retransmissions used, ARC in force.
    void add(bool acked, unsigned retries, unsigned arc);
    void clear();
    std::size_t size() const { return count_; }

    double ackRate() const;
    // Mean over transfers of (arc + 1 - retries) / (arc + 1) for acked ones, 0 for failed ones,
    // in percent. Unlike cflib's (10 - retry) * 10 a failed transfer counts as 0, so quality keeps
    // falling as loss grows.
    double quality_pct() const;
    double packetLoss() const;   // 1 - acks / air attempts
    double meanRetries() const;  // over acked transfers

private:
    struct Sample {
        bool acked;
        uint8_t retries;
        uint8_t arc;
    };
    std::vector<Sample> ring_;
    std::size_t next_ = 0;
    std::size_t count_ = 0;
};

}  // namespace ns::radio
