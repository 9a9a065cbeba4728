#pragma once
// The memory subsystem (CRTP port 4) as the stock firmware speaks it (crtp_mem.c): channel 0
// lists the memories — count, then type / size / 8-byte serial per id —, channel 1 reads and
// channel 2 writes up to 24 / 25 bytes of one memory at an address. Every refused read or
// write is answered with status EIO, the only error code of the stock port. docs/protocol.md
// ("Memory subsystem (port 4)") has the layouts and the choices made where stock would crash.
//
// The memories are MemoryDevice objects owned elsewhere (no heap): the router offers the
// trajectory memory that the high-level commander flies DEFINE_TRAJECTORY pieces from.
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "core/crtp/memory.hpp"
#include "firmware/services/crtp_service.hpp"

namespace ns::fw {

// One memory as port 4 offers it. Addresses start at 0 for every memory.
class MemoryDevice {
public:
    virtual std::uint8_t type() const = 0;
    virtual std::uint32_t size() const = 0;
    // Zeros for memories without one (the trajectory memory), as stock.
    virtual std::array<std::uint8_t, crtp::kMemSerialBytes> serial() const { return {}; }
    // False refuses the whole access (out of range, read-only, hardware error): nothing is
    // copied or stored.
    virtual bool read(std::uint32_t address, std::span<std::uint8_t> out) const = 0;
    virtual bool write(std::uint32_t address, std::span<const std::uint8_t> in) = 0;

protected:
    ~MemoryDevice() = default;  // never deleted through the base: no heap on the vehicle
};

// The high-level commander's trajectory memory: 4096 bytes of RAM (type 0x12, read-write), room
// for 31 poly4d pieces, zeroed at boot like the stock firmware's static buffer.
class TrajectoryMemory final : public MemoryDevice {
public:
    static constexpr std::uint32_t kSize = crtp::kTrajectoryMemoryBytes;

    std::uint8_t type() const override { return crtp::mem_type::kTrajectory; }
    std::uint32_t size() const override { return kSize; }
    bool read(std::uint32_t address, std::span<std::uint8_t> out) const override;
    bool write(std::uint32_t address, std::span<const std::uint8_t> in) override;

    // What the clients uploaded, for the planner. The bytes are live: a client may rewrite them
    // while a trajectory flies (stock flies straight from this buffer too).
    std::span<const std::uint8_t, kSize> bytes() const { return bytes_; }
    // Piece `index` of a poly4d trajectory starting at byte `offset`; nullopt when the piece
    // does not lie wholly inside the memory (DEFINE_TRAJECTORY offsets come from the client).
    std::optional<crtp::Poly4dPiece> poly4d(std::uint32_t offset, std::uint32_t index) const;
    // Accepted writes since boot: lets the planner notice that an upload changed the memory.
    std::uint32_t writeCount() const { return writes_; }

private:
    alignas(4) std::array<std::uint8_t, kSize> bytes_{};
    std::uint32_t writes_ = 0;
};

// Whether [address, address + length) lies inside a memory of `size` bytes, without the
// 32-bit wrap-around the stock range checks have.
constexpr bool memRangeInside(std::uint32_t address, std::uint32_t length, std::uint32_t size) {
    return static_cast<std::uint64_t>(address) + length <= size;
}

class MemoryService final : public CrtpService {
public:
    // `memories[i]` gets id i; the list is fixed for the life of the service (stock freezes
    // registration before the first client query).
    MemoryService(Outbox& out, std::span<MemoryDevice* const> memories);
    crtp::Port port() const override { return crtp::Port::Mem; }
    void handle(const crtp::Packet& in) override;

    std::uint8_t count() const { return static_cast<std::uint8_t>(memories_.size()); }

private:
    void handleInfo(const crtp::Packet& in);
    void handleRead(const crtp::Packet& in);
    void handleWrite(const crtp::Packet& in);
    MemoryDevice* memory(std::uint8_t id) const;

    std::span<MemoryDevice* const> memories_;
};

}  // namespace ns::fw
