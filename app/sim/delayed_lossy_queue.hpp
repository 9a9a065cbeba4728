#pragma once
// A radio or network hop: every message is either lost (i.i.d. with probability `loss`) or
// delivered `latency_s` after it was sent, in order. Used for motion-capture poses and for
// ground-station setpoints. Storage is a ring buffer that only grows when it is full, so a
// steady stream never allocates.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "app/sim/sim_random.hpp"

namespace ns::sim {

template <class T>
class DelayedLossyQueue {
public:
    DelayedLossyQueue(double latency_s = 0.0, double loss = 0.0, std::uint64_t seed = 0,
                      std::size_t capacity = 64)
        : latency_s_(latency_s), loss_(loss), rng_(seed), buf_(capacity > 0 ? capacity : 1) {}

    void setLatency(double latency_s) { latency_s_ = latency_s; }
    void setLoss(double loss) { loss_ = loss; }
    void reseed(std::uint64_t seed) { rng_.reseed(seed); }
    double latency_s() const { return latency_s_; }
    double loss() const { return loss_; }

    // Returns false if the message was lost.
    bool push(double now_s, const T& value) {
        ++sent_;
        if (loss_ > 0.0 && rng_.bernoulli(loss_)) {
            ++lost_;
            return false;
        }
        if (size_ == buf_.size()) {
            grow();
        }
        buf_[(head_ + size_) % buf_.size()] = Entry{now_s + latency_s_, value};
        ++size_;
        return true;
    }

    // The oldest message due at now_s, if any. Call repeatedly to drain several.
    std::optional<T> pop(double now_s) {
        // Tolerance so a message due exactly on a tick is not held back by rounding.
        if (size_ == 0 || buf_[head_].due_s > now_s + 1e-9) {
            return std::nullopt;
        }
        std::optional<T> out(std::move(buf_[head_].value));
        head_ = (head_ + 1) % buf_.size();
        --size_;
        ++delivered_;
        return out;
    }

    void clear() {
        head_ = 0;
        size_ = 0;
    }
    std::size_t pending() const { return size_; }
    std::uint64_t sent() const { return sent_; }
    std::uint64_t lost() const { return lost_; }
    std::uint64_t delivered() const { return delivered_; }

private:
    struct Entry {
        double due_s = 0.0;
        T value{};
    };

    void grow() {
        std::vector<Entry> bigger(buf_.size() * 2);
        for (std::size_t i = 0; i < size_; ++i) {
            bigger[i] = std::move(buf_[(head_ + i) % buf_.size()]);
        }
        buf_ = std::move(bigger);
        head_ = 0;
    }

    double latency_s_;
    double loss_;
    SimRandom rng_;
    std::vector<Entry> buf_;
    std::size_t head_ = 0;
    std::size_t size_ = 0;
    std::uint64_t sent_ = 0;
    std::uint64_t lost_ = 0;
    std::uint64_t delivered_ = 0;
};

}  // namespace ns::sim
