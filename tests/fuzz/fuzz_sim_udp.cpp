// The simulator's CRTP-over-UDP server (app/sim/udp_server.cpp) with the vehicle behind
// it, as `nanoswarm-sim serve` wires them: datagrams from two loopback clients go to a real
// UdpServer on an ephemeral port; what it hands on goes into a SimVehicle's inbox, the vehicle
// runs, and its replies go back through UdpServer::send. The input is a list of datagrams:
// [length byte: bit 7 = from the second client, bits 0..6 = length][that many bytes]. Every
// datagram must be accounted for (received, a probe, bad or foreign) and nothing may crash.
#include <atomic>
#include <cstdio>

#include "app/sim/serve_vehicle.hpp"
#include "app/sim/udp_server.hpp"
#include "fuzz_common.hpp"
#include "fuzz_socket_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    ns::sim::ServeVehicleConfig config;
    config.world = ns::sim::serveWorldParams();
    ns::sim::SimVehicle sim(config);
    std::atomic<std::uint64_t> handed{0};
    ns::sim::UdpServer server("127.0.0.1", 0, 1,
                              [&](std::size_t vehicle, const ns::crtp::Packet& p) {
                                  ns::crtp::fuzz::require(vehicle == 0);
                                  ns::crtp::fuzz::require(p.sizeValid());
                                  sim.post(p, ns::sim::Transport::Udp);
                                  ++handed;
                              });
    const ns::fuzz::LoopbackClient a, b;
    std::uint64_t sent = 0;
    // Loopback drops datagrams when the server's receive buffer is full, so the clients wait
    // for the receive thread every 32 datagrams; then every datagram must be accounted for.
    const auto caughtUp = [&] {
        if (ns::fuzz::waitFor([&] { return server.datagramsIn() >= sent; })) {
            return;
        }
        std::fprintf(stderr,
                     "fuzz_sim_udp: %llu datagrams sent, %llu received (%llu bad, %llu probes)\n",
                     static_cast<unsigned long long>(sent),
                     static_cast<unsigned long long>(server.datagramsIn()),
                     static_cast<unsigned long long>(server.badDatagrams()),
                     static_cast<unsigned long long>(server.scanProbes()));
        std::abort();
    };
    for (std::size_t i = 0; i < size;) {
        const uint8_t head = data[i++];
        const std::size_t n = std::min<std::size_t>(head & 0x7Fu, size - i);
        (head & 0x80u ? b : a).send(server.port(0), data + i, n);
        i += n;
        if (++sent % 32 == 0) {
            caughtUp();
        }
    }
    caughtUp();
    for (int t = 0; t < 20; ++t) {
        sim.step();
        ns::crtp::Packet out;
        while (sim.popOutbound(out)) {
            (void)server.send(0, out);
        }
    }
    ns::crtp::fuzz::require(handed.load() <= sent);
    a.drain();
    b.drain();
    return 0;
}
