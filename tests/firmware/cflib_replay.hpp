#pragma once
// cflib's request/answer pattern against one vehicle's CRTP router on a null HAL (no transport,
// no real time): the replay the conformance tests of this folder drive the cflib_wire.hpp stages
// with.
#include "cflib_wire.hpp"
#include "crtp_test_fixture.hpp"

namespace ns::cflib {

struct CflibReplay {
    // cflib's send_packet(pk, expected_reply): the payload of the one answer on the request's
    // port and channel that starts with `expected`; a failure (and empty) if none or several.
    Bytes ask(const crtp::Packet& request, const Bytes& expected) {
        f.take(request.port(), request.channel());
        f.send(request);
        f.tick();  // anything a service answers from its tick comes now
        std::vector<Bytes> answers;
        for (const crtp::Packet& p : f.take(request.port(), request.channel())) {
            Bytes b = payloadOf(p);
            if (b.size() >= expected.size() &&
                std::equal(expected.begin(), expected.end(), b.begin())) {
                answers.push_back(b);
            }
        }
        EXPECT_EQ(answers.size(), 1u)
            << "port " << int(request.port()) << " ch " << int(request.channel()) << " cmd "
            << (request.size ? int(request.data[0]) : -1);
        return answers.size() == 1 ? answers.front() : Bytes{};
    }

    fw::test::RouterFixture f;
};

}  // namespace ns::cflib
