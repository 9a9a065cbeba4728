#pragma once
// The memory subsystem of one vehicle (port 4, core/crtp/memory.hpp, docs/protocol.md "Memory
// subsystem"): the list of its memories (count, then type / size / serial of each id), and
// writes of any length at an address, split as cflib splits them (24-byte chunks, one at a time,
// each confirmed by the vehicle's [id, addr, status] answer), resent after a timeout and reported
// chunk by chunk to a progress callback.
//
// Asynchronous like ParamClient: calls return at once, completions run on the thread that
// delivers the reply or calls tick(). One operation (listing or writing) at a time.
#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/crtp/memory.hpp"
#include "radio/crtp_request.hpp"
#include "radio/crtp_router.hpp"

namespace ns::radio {

struct MemoryInfo {
    uint8_t id = 0;
    uint8_t type = 0;  // ns::crtp::mem_type
    uint32_t size_bytes = 0;
    std::array<uint8_t, ns::crtp::kMemSerialBytes> serial{};
};

enum class MemoryStatus : uint8_t {
    Ok,
    Busy,          // another listing or write is running
    NotListed,     // list() has not completed: sizes unknown
    NoSuchMemory,  // no memory of that id / type on the vehicle
    TooSmall,      // the bytes do not fit between the address and the memory's end
    WriteFailed,   // the vehicle answered a chunk with a non-zero status (EIO)
    Timeout,       // no answer after every resend
};
const char* toString(MemoryStatus s);

struct MemoryResult {
    MemoryStatus status = MemoryStatus::Ok;
    std::string message;   // a sentence for the console; empty when ok
    uint32_t address = 0;  // write: where it stopped (the failed chunk's address)
    bool ok() const { return status == MemoryStatus::Ok; }
};

struct MemoryClientConfig {
    // cflib waits 1 s before it resends a write; an idempotent chunk may go again sooner.
    RequestOptions requests{std::chrono::milliseconds(250), 5, 1, Priority::Normal};
    ClientClock clock;  // default steady_clock; pass the dongle's clock for emulated links
};

class MemoryClient : public LinkClient {
public:
    using ListDone = std::function<void(const MemoryResult&, const std::vector<MemoryInfo>&)>;
    using Progress = std::function<void(std::size_t written_bytes, std::size_t total_bytes)>;
    using Done = std::function<void(const MemoryResult&)>;

    explicit MemoryClient(CrtpConnection& connection, MemoryClientConfig config = {});

    // Count, then the info of every id in turn. Busy while an operation runs.
    MemoryStatus list(ListDone done);
    bool listed() const;
    std::vector<MemoryInfo> memories() const;
    // The first memory of that type (cflib finds memories by type too), nullopt if none or not
    // listed yet.
    std::optional<MemoryInfo> findType(uint8_t type) const;

    // Writes `bytes` at `address` of memory `id`. Refused at once (with the returned status,
    // and nothing sent) when not listed, busy, the id is absent or the bytes do not fit; else
    // Ok and `done` reports the outcome. A failed chunk ends the write: the chunks before it
    // stay written.
    MemoryStatus write(uint8_t id, uint32_t address, std::span<const uint8_t> bytes,
                       Progress progress, Done done);
    // What write() would refuse with, and why (message), without sending anything.
    MemoryResult checkWrite(uint8_t id, uint32_t address, std::size_t length) const;

    bool handlePacket(const ns::crtp::Packet& packet) override;
    void tick() override;
    RequestQueue::Stats requestStats() const { return requests_.stats(); }

private:
    struct WriteJob {
        uint8_t id = 0;
        uint32_t address = 0;
        std::vector<uint8_t> bytes;
        std::size_t written = 0;
        Progress progress;
        Done done;
    };

    void requestInfo(uint8_t id, uint8_t count, std::shared_ptr<std::vector<MemoryInfo>> found,
                     ListDone done);
    void finishList(const MemoryResult& r, const std::vector<MemoryInfo>& found,
                    const ListDone& done);
    void sendChunk(std::shared_ptr<WriteJob> job);
    void onChunkAnswer(const std::shared_ptr<WriteJob>& job, std::size_t length,
                       const ns::crtp::Packet* reply);
    void finishWrite(const WriteJob& job, const MemoryResult& r);

    CrtpConnection& connection_;
    MemoryClientConfig config_;
    RequestQueue requests_;

    mutable std::mutex mutex_;
    bool busy_ = false;
    std::optional<std::vector<MemoryInfo>> memories_;
};

}  // namespace ns::radio
