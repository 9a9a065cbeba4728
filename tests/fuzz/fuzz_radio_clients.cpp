// The ground side's downlink: ns::radio::CrtpClientRouter feeding the param, log and console
// clients, with both TOC fetches running and, once a TOC is in, reads, writes and log blocks in
// flight. The input is a script: a byte >= 0xC0 advances the clients' clock by (byte & 0x3F) ms and
// ticks the router; 0xA0..0xBF issues a client call; anything else is the length of the next
// downlink packet ([header][payload]). Replies in any order, duplicated, truncated or invented must
// never crash or hang a client.
#include <chrono>
#include <deque>
#include <functional>
#include <string>

#include "radio/console_client.hpp"
#include "radio/crtp_router.hpp"
#include "radio/log_client.hpp"
#include "radio/param_client.hpp"

namespace {

class ScriptConnection final : public ns::radio::CrtpConnection {
public:
    bool send(const ns::crtp::Packet& p, ns::radio::Priority) override {
        if (!p.sizeValid()) {
            return false;
        }
        ++sent;
        return true;
    }
    void setReceiveHandler(std::function<void(const ns::crtp::Packet&)> h) override {
        handler = std::move(h);
    }
    std::optional<ns::crtp::Packet> receive(std::chrono::milliseconds) override {
        return std::nullopt;
    }
    ns::radio::LinkState state() const override { return ns::radio::LinkState::Connected; }
    ns::radio::LinkStats stats() const override { return {}; }
    std::string uri() const override { return "fuzz://0"; }

    std::function<void(const ns::crtp::Packet&)> handler;
    std::size_t sent = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    ScriptConnection conn;
    std::chrono::nanoseconds now{0};
    const ns::radio::ClientClock clock = [&now] { return now; };
    ns::radio::CrtpClientRouter router(conn);
    ns::radio::ParamClient params(conn, ns::radio::ParamClientConfig{{}, {}, clock});
    ns::radio::LogClient logs(conn, ns::radio::LogClientConfig{{}, {}, clock});
    ns::radio::ConsoleClient console(8, 64);
    router.add(params);
    router.add(logs);
    router.add(console);
    params.fetchToc({}, {});
    logs.fetchToc({}, {});
    params.setUpdateHandler(
        [](const std::string&, const ns::radio::ParamNumber& v) { (void)v.toString(); });
    logs.setSampleHandler([](const ns::radio::LogPacket& p) { (void)p.samples.size(); });

    std::size_t i = 0;
    unsigned calls = 0;
    while (i < size) {
        const uint8_t op = data[i++];
        if (op >= 0xC0) {
            now += std::chrono::milliseconds(op & 0x3F);
            router.tick();
            continue;
        }
        if (op >= 0xA0) {
            if (++calls > 16) {
                continue;  // keeps one input's work bounded
            }
            if (const auto toc = params.toc(); toc && toc->size() > 0) {
                const auto& e = toc->entries()[(op & 0x1F) % toc->size()];
                if ((op & 1) != 0) {
                    params.read(e.fullName(), {});
                } else {
                    params.write(e.fullName(), static_cast<double>(op), {});
                }
            }
            if (const auto toc = logs.toc(); toc && toc->size() > 0) {
                std::vector<ns::radio::LogVariable> vars;
                for (std::size_t k = 0; k < toc->size() && k < (op & 0x1Fu) + 1u; ++k) {
                    vars.push_back({toc->entries()[k].fullName(), std::nullopt});
                }
                ns::radio::LogConfigId id{};
                if (logs.add(vars, 10, id, {}, {}) == ns::radio::LogStatus::Ok) {
                    logs.start(id, {});
                }
            }
            continue;
        }
        const std::size_t n = op % 32;
        if (n == 0 || i + n > size) {
            break;
        }
        ns::crtp::Packet p;
        p.header = data[i];
        p.size = static_cast<uint8_t>(n - 1);
        for (std::size_t k = 1; k < n; ++k) {
            p.data[k - 1] = data[i + k];
        }
        i += n;
        if (conn.handler) {
            conn.handler(p);
        }
    }
    // Let every pending request run out its retries.
    for (int k = 0; k < 20; ++k) {
        now += std::chrono::milliseconds(250);
        router.tick();
    }
    console.flush();
    return 0;
}
