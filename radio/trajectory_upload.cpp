#include "radio/trajectory_upload.hpp"

#include <string>

namespace ns::radio {
namespace {

using ns::crtp::HlCommand;

TrajectoryUploadResult outcome(TrajectoryUploadStatus s, std::string message,
                               uint8_t vehicle_result = 0) {
    return TrajectoryUploadResult{s, std::move(message), vehicle_result};
}

// Matches the high-level commander's answer [command, byte 1, byte 2, result] to `request`.
RequestQueue::Matcher hlAnswerTo(const ns::crtp::Packet& request) {
    const uint8_t command = request.data[0], b1 = request.data[1], b2 = request.data[2];
    return [command, b1, b2](const ns::crtp::Packet& p) {
        if (p.port() != ns::crtp::Port::SetpointHl) {
            return false;
        }
        const auto d = ns::crtp::decodeHlReply(p);
        return d.ok() && d->command == command && d->echo1 == b1 && d->echo2 == b2;
    };
}

std::string errnoName(uint8_t result) {
    switch (result) {
        case 1:
            return "1, not in a state for it: the vehicle must be flying";
        case 8:
            return "8 ENOEXEC";
        case 16:
            return "16 EBUSY";
        case 22:
            return "22 EINVAL: outside the flight volume or too fast";
        default:
            return std::to_string(result);
    }
}

}  // namespace

const char* toString(TrajectoryUploadStatus s) {
    switch (s) {
        case TrajectoryUploadStatus::Ok:
            return "ok";
        case TrajectoryUploadStatus::Busy:
            return "an upload is running";
        case TrajectoryUploadStatus::Empty:
            return "the trajectory has no pieces";
        case TrajectoryUploadStatus::NoMemory:
            return "the vehicle has no trajectory memory";
        case TrajectoryUploadStatus::DoesNotFit:
            return "the trajectory does not fit the trajectory memory";
        case TrajectoryUploadStatus::WriteFailed:
            return "writing the trajectory memory failed";
        case TrajectoryUploadStatus::Refused:
            return "the vehicle refused the trajectory";
        case TrajectoryUploadStatus::Timeout:
            return "no answer from the vehicle";
    }
    return "?";
}

std::vector<uint8_t> packTrajectory(std::span<const ns::crtp::Poly4dPiece> pieces) {
    std::vector<uint8_t> bytes(pieces.size() * ns::crtp::kPoly4dBytes);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        ns::crtp::packPoly4d(
            pieces[i], std::span<uint8_t, ns::crtp::kPoly4dBytes>(
                           bytes.data() + i * ns::crtp::kPoly4dBytes, ns::crtp::kPoly4dBytes));
    }
    return bytes;
}

TrajectoryUploader::TrajectoryUploader(CrtpConnection& connection, MemoryClient& memory,
                                       RequestOptions options, ClientClock clock)
    : memory_(memory),
      requests_(connection, clock, options),
      starts_(connection, clock, RequestOptions{options.timeout, 0, 1, options.priority}) {}

bool TrajectoryUploader::claim() {
    std::lock_guard lock(mutex_);
    if (busy_) {
        return false;
    }
    busy_ = true;
    return true;
}

void TrajectoryUploader::finish(const Done& done, const TrajectoryUploadResult& r) {
    {
        std::lock_guard lock(mutex_);
        busy_ = false;
    }
    if (done) {
        done(r);
    }
}

TrajectoryUploadStatus TrajectoryUploader::upload(TrajectoryUploadRequest request,
                                                  Progress progress, Done done) {
    if (request.pieces.empty()) {
        return TrajectoryUploadStatus::Empty;
    }
    if (request.pieces.size() > 255) {
        return TrajectoryUploadStatus::DoesNotFit;  // DEFINE counts pieces in one byte
    }
    if (!claim()) {
        return TrajectoryUploadStatus::Busy;
    }
    auto job = std::make_shared<Job>(Job{std::move(request), std::move(progress), std::move(done)});
    if (memory_.listed()) {
        withMemory(job);
        return TrajectoryUploadStatus::Ok;
    }
    const MemoryStatus s = memory_.list([this, job](const MemoryResult& r, const auto&) {
        if (!r.ok()) {
            finish(job->done, outcome(TrajectoryUploadStatus::Timeout,
                                      "listing the vehicle's memories failed: " + r.message));
            return;
        }
        withMemory(job);
    });
    if (s != MemoryStatus::Ok) {
        finish({}, {});
        return TrajectoryUploadStatus::Busy;
    }
    return TrajectoryUploadStatus::Ok;
}

void TrajectoryUploader::withMemory(const std::shared_ptr<Job>& job) {
    const auto memory = memory_.findType(ns::crtp::mem_type::kTrajectory);
    if (!memory) {
        finish(job->done, outcome(TrajectoryUploadStatus::NoMemory,
                                  "the vehicle has no trajectory memory (type 0x12)"));
        return;
    }
    writePieces(job, *memory);
}

void TrajectoryUploader::writePieces(const std::shared_ptr<Job>& job, const MemoryInfo& memory) {
    const std::vector<uint8_t> bytes = packTrajectory(job->request.pieces);
    const uint32_t offset = job->request.offset_bytes;
    const MemoryResult check = memory_.checkWrite(memory.id, offset, bytes.size());
    if (check.status == MemoryStatus::TooSmall) {
        const uint64_t room = offset < memory.size_bytes ? memory.size_bytes - offset : 0;
        finish(job->done,
               outcome(TrajectoryUploadStatus::DoesNotFit,
                       std::to_string(job->request.pieces.size()) + " pieces need " +
                           std::to_string(bytes.size()) + " bytes at offset " +
                           std::to_string(offset) + ": the " + std::to_string(memory.size_bytes) +
                           "-byte trajectory memory has room for " +
                           std::to_string(room / ns::crtp::kPoly4dBytes) + " pieces there"));
        return;
    }
    const MemoryStatus s =
        memory_.write(memory.id, offset, bytes, job->progress, [this, job](const MemoryResult& r) {
            if (!r.ok()) {
                finish(job->done, outcome(TrajectoryUploadStatus::WriteFailed, r.message));
                return;
            }
            define(job);
        });
    if (s != MemoryStatus::Ok) {
        finish(job->done, outcome(TrajectoryUploadStatus::Busy, toString(s)));
    }
}

void TrajectoryUploader::define(const std::shared_ptr<Job>& job) {
    ns::crtp::HlDefineTrajectory d;
    d.trajectory_id = job->request.trajectory_id;
    d.location = 1;  // the trajectory memory
    d.type = 0;      // poly4d
    d.offset = job->request.offset_bytes;
    d.n_pieces = static_cast<uint8_t>(job->request.pieces.size());
    const ns::crtp::Packet packet = ns::crtp::encodeHlDefineTrajectory(d);
    requests_.submit(packet, hlAnswerTo(packet), [this, job](const ns::crtp::Packet* reply) {
        if (reply == nullptr) {
            finish(job->done, outcome(TrajectoryUploadStatus::Timeout,
                                      "no answer to DEFINE_TRAJECTORY after every resend"));
            return;
        }
        const uint8_t result = ns::crtp::decodeHlReply(*reply)->result;
        finish(job->done, result == 0
                              ? outcome(TrajectoryUploadStatus::Ok, {})
                              : outcome(TrajectoryUploadStatus::Refused,
                                        "DEFINE_TRAJECTORY answered " + errnoName(result), result));
    });
}

TrajectoryUploadStatus TrajectoryUploader::start(const ns::crtp::HlStartTrajectory& start,
                                                 Done done) {
    if (!claim()) {
        return TrajectoryUploadStatus::Busy;
    }
    const ns::crtp::Packet packet = ns::crtp::encodeHlStartTrajectory2(start);
    starts_.submit(packet, hlAnswerTo(packet), [this, done](const ns::crtp::Packet* reply) {
        if (reply == nullptr) {
            finish(done, outcome(TrajectoryUploadStatus::Timeout,
                                 "no answer to START_TRAJECTORY (not resent: the vehicle may "
                                 "be flying it)"));
            return;
        }
        const uint8_t result = ns::crtp::decodeHlReply(*reply)->result;
        finish(done, result == 0
                         ? outcome(TrajectoryUploadStatus::Ok, {})
                         : outcome(TrajectoryUploadStatus::Refused,
                                   "START_TRAJECTORY answered " + errnoName(result), result));
    });
    return TrajectoryUploadStatus::Ok;
}

bool TrajectoryUploader::handlePacket(const ns::crtp::Packet& packet) {
    return packet.port() == ns::crtp::Port::SetpointHl &&
           (requests_.handle(packet) || starts_.handle(packet));
}

void TrajectoryUploader::tick() {
    requests_.tick();
    starts_.tick();
}

}  // namespace ns::radio
