// The simulator's NatNet command port (app/sim/natnet.cpp, NatNetEmitter::commandLoop):
// datagrams from two loopback clients to a real emitter on an ephemeral command port. The input
// is a list of datagrams: [length byte: bit 7 = from the second client, bits 0..6 = length, or
// 0x7F: a well-formed message follows, id byte + length byte][bytes]. After them a model
// definition request is sent and its answer awaited (up to three times 2 s), so every datagram
// before it was handled and the port is still alive.
// Every answer must be a well-formed NatNet message.
#include "app/sim/natnet.hpp"
#include "fuzz_common.hpp"
#include "fuzz_socket_common.hpp"

namespace {

using ns::crtp::fuzz::require;

std::vector<std::uint8_t> message(std::uint16_t id, const uint8_t* payload, std::size_t n) {
    return ns::sim::natnet::encodeMessage(id, std::span<const std::uint8_t>(payload, n));
}

// Reads answers until the model definition (the sync) arrives; checks each.
bool awaitSync(const ns::fuzz::LoopbackClient& c) {
    std::vector<std::uint8_t> got;
    for (int i = 0; i < 4096; ++i) {
        if (!c.receive(got, 2000)) {
            return false;
        }
        const auto id = ns::sim::natnet::messageId(got);
        require(id.has_value());
        if (*id == ns::sim::natnet::kModelDef) {
            return true;
        }
    }
    return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    // One emitter for the whole run (its command thread polls every 50 ms, so stopping one per
    // input would dominate the time); it keeps its client list (at most 64, each forgotten
    // after 5 s of silence) between inputs.
    static ns::sim::NatNetEmitter emitter = [] {
        ns::sim::NatNetConfig config;
        config.multicast = false;
        config.command_port = 0;
        return ns::sim::NatNetEmitter(config, {{"cf1", 1}, {"cf2", 2}});
    }();
    ns::sim::natnet::Frame frame;
    frame.number = 1;
    frame.bodies.resize(2);
    emitter.send(frame);
    const ns::fuzz::LoopbackClient a, b;
    for (std::size_t i = 0; i < size;) {
        const uint8_t head = data[i++];
        const ns::fuzz::LoopbackClient& from = head & 0x80u ? b : a;
        if ((head & 0x7Fu) == 0x7Fu && i + 2 <= size) {
            const std::uint16_t id = data[i] % 15;
            const std::size_t n = std::min<std::size_t>(data[i + 1], size - i - 2);
            const auto m = message(id, data + i + 2, n);
            from.send(emitter.commandPort(), m.data(), m.size());
            i += 2 + n;
            continue;
        }
        const std::size_t n = std::min<std::size_t>(head & 0x7Fu, size - i);
        from.send(emitter.commandPort(), data + i, n);
        i += n;
    }
    // Loopback drops a datagram when a receive buffer is full, and a loaded machine may stall
    // the command thread for a while: three tries of 2 s before the port counts as hung.
    const auto sync = message(ns::sim::natnet::kRequestModelDef, nullptr, 0);
    bool answered = false;
    for (int attempt = 0; attempt < 3 && !answered; ++attempt) {
        a.send(emitter.commandPort(), sync.data(), sync.size());
        answered = awaitSync(a);
    }
    require(answered);
    a.drain();
    b.drain();
    return 0;
}
