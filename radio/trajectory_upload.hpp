#pragma once
// Uploading a poly4d trajectory to one vehicle and starting it (docs/trajectories.md, "The
// wire"): list the memories if not done yet, find the trajectory memory (type 0x12), write the
// packed pieces (132 bytes each, ns::crtp::packPoly4d) at an offset through MemoryClient, then
// DEFINE_TRAJECTORY (id, location 1 = memory, type 0 = poly4d, offset, piece count) and wait for
// the vehicle's answer. START_TRAJECTORY_2 may then go to this vehicle (confirmed here) or, for
// several at once, as one broadcast with a group mask (ns::crtp::encodeHlStartTrajectory2; no
// answers on the broadcast pipe).
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "core/crtp/hl_commander.hpp"
#include "core/crtp/memory.hpp"
#include "radio/memory_client.hpp"

namespace ns::radio {

enum class TrajectoryUploadStatus : uint8_t {
    Ok,
    Busy,         // an upload or start is running
    Empty,        // no pieces
    NoMemory,     // the vehicle has no trajectory memory (or its listing failed)
    DoesNotFit,   // offset + pieces beyond the memory's end: a full memory
    WriteFailed,  // a chunk refused (EIO) or unanswered
    Refused,      // DEFINE / START answered with a non-zero result
    Timeout,      // DEFINE / START unanswered, or the memory listing
};
const char* toString(TrajectoryUploadStatus s);

struct TrajectoryUploadResult {
    TrajectoryUploadStatus status = TrajectoryUploadStatus::Ok;
    std::string message;        // a sentence for the console; empty when ok
    uint8_t vehicle_result = 0;  // DEFINE / START's answer (8 ENOEXEC, 1 not flying, …)
    bool ok() const { return status == TrajectoryUploadStatus::Ok; }
};

struct TrajectoryUploadRequest {
    std::vector<ns::crtp::Poly4dPiece> pieces;
    uint8_t trajectory_id = 1;
    uint32_t offset_bytes = 0;  // in the trajectory memory; several trajectories may share it
};

// The bytes one upload writes: the pieces packed back to back.
std::vector<uint8_t> packTrajectory(std::span<const ns::crtp::Poly4dPiece> pieces);

class TrajectoryUploader : public LinkClient {
public:
    using Progress = MemoryClient::Progress;  // bytes written / total of the memory write
    using Done = std::function<void(const TrajectoryUploadResult&)>;

    // `memory` must be added to the same router as this uploader (it sees the port-4 answers,
    // this one the high-level commander's).
    TrajectoryUploader(CrtpConnection& connection, MemoryClient& memory,
                       RequestOptions options = {}, ClientClock clock = {});

    TrajectoryUploadStatus upload(TrajectoryUploadRequest request, Progress progress, Done done);
    // START_TRAJECTORY_2 to this vehicle, confirmed by its answer (0 flies it). Sent once: if the
    // answer is lost the result is Timeout, and the vehicle may be flying it.
    TrajectoryUploadStatus start(const ns::crtp::HlStartTrajectory& start, Done done);

    bool handlePacket(const ns::crtp::Packet& packet) override;
    void tick() override;

private:
    struct Job {
        TrajectoryUploadRequest request;
        Progress progress;
        Done done;
    };

    void withMemory(const std::shared_ptr<Job>& job);
    void writePieces(const std::shared_ptr<Job>& job, const MemoryInfo& memory);
    void define(const std::shared_ptr<Job>& job);
    void finish(const Done& done, const TrajectoryUploadResult& r);
    bool claim();

    MemoryClient& memory_;
    RequestQueue requests_;  // DEFINE: resending it is harmless
    RequestQueue starts_;    // START: never resent, a repeat would restart the trajectory
    std::mutex mutex_;
    bool busy_ = false;
};

}  // namespace ns::radio
