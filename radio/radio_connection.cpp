#include "radio/radio_connection.hpp"

#include "radio/crazyradio_usb.hpp"

namespace ns::radio {

RadioConnection::RadioConnection(std::shared_ptr<Dongle> dongle, LinkConfig config,
                                 RadioConnectionOptions options)
    : dongle_(std::move(dongle)), link_(*dongle_, std::move(config)), options_(options) {
    thread_ = std::thread([this] { run(); });
}

RadioConnection::~RadioConnection() {
    close();
}

void RadioConnection::close() {
    if (running_.exchange(false)) {
        {
            std::lock_guard lock(wake_mutex_);
            kicked_ = true;
        }
        wake_.notify_all();
        if (thread_.joinable()) {
            thread_.join();
        }
    }
}

bool RadioConnection::send(const ns::crtp::Packet& packet, Priority priority) {
    if (!running_ || !link_.send(packet, priority)) {
        return false;
    }
    {
        std::lock_guard lock(wake_mutex_);
        kicked_ = true;
    }
    wake_.notify_one();
    return true;
}

void RadioConnection::setReceiveHandler(std::function<void(const ns::crtp::Packet&)> handler) {
    link_.setReceiveHandler(std::move(handler));
}

std::optional<ns::crtp::Packet> RadioConnection::receive(std::chrono::milliseconds timeout) {
    return link_.receive(timeout);
}

bool RadioConnection::waitConnected(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
        if (link_.state() == LinkState::Connected) {
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return link_.state() == LinkState::Connected;
}

void RadioConnection::run() {
    link_.connect();
    unsigned empty_polls = 0;
    const auto min_period = options_.rate_limit > 0
                                ? std::chrono::microseconds(1'000'000 / options_.rate_limit)
                                : std::chrono::microseconds(0);
    while (running_) {
        const auto started = std::chrono::steady_clock::now();
        const Link::TransferReport r = link_.transferOnce(true);
        std::chrono::microseconds pause{0};
        if (r.error == DongleError::Disconnected) {
            pause = options_.retry_interval;
        } else if (!r.sent || (r.poll && !r.downlink_data)) {
            // An empty ack is 1 byte (0xF3), so count delivered data, not ack length: cflib's
            // back-off checks the length and never triggers (docs/crtp.md, docs/protocol.md).
            ++empty_polls;
        } else {
            empty_polls = 0;
        }
        if (empty_polls >= options_.empty_polls_before_backoff) {
            pause = std::max(pause, options_.idle_poll_interval);
        }
        pause = std::max(pause, std::chrono::duration_cast<std::chrono::microseconds>(
                                    min_period - (std::chrono::steady_clock::now() - started)));
        if (pause.count() > 0) {
            std::unique_lock lock(wake_mutex_);
            wake_.wait_for(lock, pause, [&] { return kicked_; });
            if (kicked_) {
                empty_polls = 0;
            }
            kicked_ = false;
        }
    }
}

std::shared_ptr<Dongle> UsbDongleProvider::dongleFor(const DongleSelector& selector) {
    std::lock_guard lock(mutex_);
    for (auto& [sel, dongle] : open_) {
        if (sel == selector && dongle->present()) {
            return dongle;
        }
    }
    std::shared_ptr<Dongle> d = CrazyradioUsb::open(selector);
    open_.emplace_back(selector, d);
    return d;
}

std::unique_ptr<CrtpConnection> openConnection(std::string_view text, DongleProvider* radios,
                                               RadioConnectionOptions options) {
    const Uri uri = parseUri(text);
    switch (uri.scheme) {
        case UriScheme::Udp:
            return UdpConnection::open(uri);
        case UriScheme::Usb:
            throw TransportError("usb:// (Crazyflie over its own USB port) is not supported yet: " +
                                 std::string(text));
        case UriScheme::Radio:
        case UriScheme::RadioBroadcast:
            break;
    }
    if (uri.address_wildcard) {
        throw TransportError("radio URI with address '*' sniffs, it cannot talk to a vehicle: " +
                             std::string(text));
    }
    static UsbDongleProvider usb;
    DongleProvider& provider = radios != nullptr ? *radios : usb;
    if (uri.flags.rate_limit) {
        options.rate_limit = *uri.flags.rate_limit;
    }
    return std::make_unique<RadioConnection>(provider.dongleFor(uri.dongle),
                                             LinkConfig::fromUri(uri), options);
}

}  // namespace ns::radio
