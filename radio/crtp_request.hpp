#pragma once
// Request/reply bookkeeping for the CRTP services that answer requests (param, log, TOC): a
// bounded window of requests in flight, replies matched by a predicate, a resend after a timeout
// (like cflib's 0.2 s resend of unanswered requests) and a final failure after the retries.
// Requests with the same non-zero key never overlap, so e.g. two writes to one parameter land in
// the order they were made even if the first has to be resent.
//
// Thread-safe. Packets are sent and completions run without the queue's lock held, so a
// completion may submit follow-up requests and a connection may answer synchronously.
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <vector>

#include "core/crtp/packet.hpp"
#include "radio/crtp_connection.hpp"
#include "radio/crtp_router.hpp"

namespace ns::radio {

struct RequestOptions {
    std::chrono::nanoseconds timeout{std::chrono::milliseconds(200)};
    unsigned retries = 5;    // resends after the first attempt
    std::size_t window = 4;  // requests in flight at once
    Priority priority = Priority::Normal;
};

class RequestQueue {
public:
    using Matcher = std::function<bool(const ns::crtp::Packet&)>;
    // `reply` is the matched packet, or nullptr when every attempt timed out.
    using Completion = std::function<void(const ns::crtp::Packet* reply)>;

    struct Stats {
        uint64_t submitted = 0;
        uint64_t sent = 0;  // first attempts and resends
        uint64_t resent = 0;
        uint64_t answered = 0;
        uint64_t timed_out = 0;
        uint64_t send_rejected = 0;  // the connection refused a packet (queue full, closed)
    };

    RequestQueue(CrtpConnection& connection, ClientClock clock, RequestOptions options = {});

    // `tag` groups requests for cancel(); `key` serialises requests (0 = none).
    void submit(const ns::crtp::Packet& request, Matcher matches, Completion done, uint64_t tag = 0,
                uint32_t key = 0);
    // Offers a downlink packet; true if it answered a request in flight (oldest match wins).
    bool handle(const ns::crtp::Packet& reply);
    // Resends and failures for requests past their deadline.
    void tick();
    // Drops the requests with this tag without completing them.
    void cancel(uint64_t tag);
    std::size_t pending() const;
    Stats stats() const;
    const RequestOptions& options() const { return options_; }

private:
    struct Entry {
        ns::crtp::Packet request;
        Matcher matches;
        Completion done;
        uint64_t tag = 0;
        uint32_t key = 0;
        unsigned attempts = 0;
        std::chrono::nanoseconds deadline{0};
    };

    // Moves waiting requests into the window; returns the packets to send.
    std::vector<ns::crtp::Packet> fillWindowLocked(std::chrono::nanoseconds now);
    void sendAll(const std::vector<ns::crtp::Packet>& packets);

    CrtpConnection& connection_;
    ClientClock clock_;
    RequestOptions options_;
    mutable std::mutex mutex_;
    std::deque<Entry> waiting_;
    std::vector<Entry> in_flight_;
    Stats stats_;
};

}  // namespace ns::radio
