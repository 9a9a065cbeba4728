#include "radio/crtp_request.hpp"

#include <algorithm>

namespace ns::radio {

RequestQueue::RequestQueue(CrtpConnection& connection, ClientClock clock, RequestOptions options)
    : connection_(connection),
      clock_(clock ? std::move(clock) : steadyClientClock()),
      options_(options) {
    options_.window = std::max<std::size_t>(1, options_.window);
}

void RequestQueue::submit(const ns::crtp::Packet& request, Matcher matches, Completion done,
                          uint64_t tag, uint32_t key) {
    std::vector<ns::crtp::Packet> out;
    {
        std::lock_guard lock(mutex_);
        ++stats_.submitted;
        waiting_.push_back(Entry{request, std::move(matches), std::move(done), tag, key, 0, {}});
        out = fillWindowLocked(clock_());
    }
    sendAll(out);
}

std::vector<ns::crtp::Packet> RequestQueue::fillWindowLocked(std::chrono::nanoseconds now) {
    std::vector<ns::crtp::Packet> out;
    for (auto it = waiting_.begin(); it != waiting_.end() && in_flight_.size() < options_.window;) {
        const uint32_t key = it->key;
        const bool blocked =
            key != 0 && std::any_of(in_flight_.begin(), in_flight_.end(),
                                    [key](const Entry& e) { return e.key == key; });
        if (blocked) {
            ++it;
            continue;
        }
        Entry e = std::move(*it);
        it = waiting_.erase(it);
        e.attempts = 1;
        e.deadline = now + options_.timeout;
        out.push_back(e.request);
        in_flight_.push_back(std::move(e));
    }
    return out;
}

void RequestQueue::sendAll(const std::vector<ns::crtp::Packet>& packets) {
    for (const auto& p : packets) {
        const bool ok = connection_.send(p, options_.priority);
        std::lock_guard lock(mutex_);
        ++stats_.sent;
        if (!ok) {
            ++stats_.send_rejected;  // the deadline still runs: it is resent like a lost one
        }
    }
}

bool RequestQueue::handle(const ns::crtp::Packet& reply) {
    Completion done;
    std::vector<ns::crtp::Packet> out;
    {
        std::lock_guard lock(mutex_);
        auto it = std::find_if(in_flight_.begin(), in_flight_.end(),
                               [&](const Entry& e) { return e.matches && e.matches(reply); });
        if (it == in_flight_.end()) {
            return false;
        }
        done = std::move(it->done);
        in_flight_.erase(it);
        ++stats_.answered;
        out = fillWindowLocked(clock_());
    }
    if (done) {
        done(&reply);
    }
    sendAll(out);
    return true;
}

void RequestQueue::tick() {
    std::vector<ns::crtp::Packet> out;
    std::vector<Completion> failed;
    {
        std::lock_guard lock(mutex_);
        const auto now = clock_();
        for (auto it = in_flight_.begin(); it != in_flight_.end();) {
            if (now < it->deadline) {
                ++it;
                continue;
            }
            if (it->attempts <= options_.retries) {
                ++it->attempts;
                it->deadline = now + options_.timeout;
                ++stats_.resent;
                out.push_back(it->request);
                ++it;
                continue;
            }
            ++stats_.timed_out;
            failed.push_back(std::move(it->done));
            it = in_flight_.erase(it);
        }
        auto more = fillWindowLocked(now);
        out.insert(out.end(), more.begin(), more.end());
    }
    sendAll(out);
    for (auto& f : failed) {
        if (f) {
            f(nullptr);
        }
    }
}

void RequestQueue::cancel(uint64_t tag) {
    std::vector<ns::crtp::Packet> out;
    {
        std::lock_guard lock(mutex_);
        auto gone = [tag](const Entry& e) { return e.tag == tag; };
        waiting_.erase(std::remove_if(waiting_.begin(), waiting_.end(), gone), waiting_.end());
        in_flight_.erase(std::remove_if(in_flight_.begin(), in_flight_.end(), gone),
                         in_flight_.end());
        out = fillWindowLocked(clock_());
    }
    sendAll(out);
}

std::size_t RequestQueue::pending() const {
    std::lock_guard lock(mutex_);
    return waiting_.size() + in_flight_.size();
}

RequestQueue::Stats RequestQueue::stats() const {
    std::lock_guard lock(mutex_);
    return stats_;
}

}  // namespace ns::radio
