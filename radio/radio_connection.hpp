#pragma once
// A Link with its own thread, for talking to one vehicle the way cflib does (the swarm scheduler
// drives Links itself instead). The thread connects, then transfers continuously while there is
// traffic and backs off to `idle_poll_interval` after a run of empty polls. Plus openConnection():
// a URI in, a CrtpConnection out.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <thread>

#include "radio/dongle.hpp"
#include "radio/link.hpp"
#include "radio/udp_connection.hpp"

namespace ns::radio {

struct RadioConnectionOptions {
    // After this many polls without downlink data, poll only every idle_poll_interval.
    unsigned empty_polls_before_backoff = 10;
    std::chrono::microseconds idle_poll_interval{10'000};
    // cflib rate_limit: at most this many transfers per second (0 = unlimited).
    unsigned rate_limit = 0;
    // While Lost because the dongle is gone, retry this often.
    std::chrono::milliseconds retry_interval{100};
};

class RadioConnection : public CrtpConnection {
public:
    RadioConnection(std::shared_ptr<Dongle> dongle, LinkConfig config,
                    RadioConnectionOptions options = {});
    ~RadioConnection() override;
    RadioConnection(const RadioConnection&) = delete;
    RadioConnection& operator=(const RadioConnection&) = delete;

    bool send(const ns::crtp::Packet& packet, Priority priority = Priority::Normal) override;
    void setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) override;
    std::optional<ns::crtp::Packet> receive(std::chrono::milliseconds timeout) override;
    LinkState state() const override { return link_.state(); }
    LinkStats stats() const override { return link_.stats(); }
    std::string uri() const override { return link_.uri(); }
    // Blocks until Connected or the timeout passes.
    bool waitConnected(std::chrono::milliseconds timeout);
    void close();
    Link& link() { return link_; }

private:
    void run();

    std::shared_ptr<Dongle> dongle_;
    Link link_;
    RadioConnectionOptions options_;
    std::atomic<bool> running_{true};
    std::mutex wake_mutex_;
    std::condition_variable wake_;
    bool kicked_ = false;
    std::thread thread_;
};

// Where radio URIs find their dongle; links on the same dongle share it.
class DongleProvider {
public:
    virtual ~DongleProvider() = default;
    virtual std::shared_ptr<Dongle> dongleFor(const DongleSelector& selector) = 0;
};

// Opens Crazyradios over USB on first use and keeps them for later links.
class UsbDongleProvider : public DongleProvider {
public:
    std::shared_ptr<Dongle> dongleFor(const DongleSelector& selector) override;

private:
    std::mutex mutex_;
    std::vector<std::pair<DongleSelector, std::shared_ptr<Dongle>>> open_;
};

// Always the same dongle (an EmulatedDongle in simulation).
class FixedDongleProvider : public DongleProvider {
public:
    explicit FixedDongleProvider(std::shared_ptr<Dongle> dongle) : dongle_(std::move(dongle)) {}
    std::shared_ptr<Dongle> dongleFor(const DongleSelector&) override { return dongle_; }

private:
    std::shared_ptr<Dongle> dongle_;
};

// radio:// and radiobroadcast:// through `radios` (USB if null), udp:// directly. Throws UriError,
// CrazyradioError or TransportError with a readable message.
std::unique_ptr<CrtpConnection> openConnection(std::string_view uri,
                                               DongleProvider* radios = nullptr,
                                               RadioConnectionOptions options = {});

}  // namespace ns::radio
