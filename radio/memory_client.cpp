#include "radio/memory_client.hpp"

#include <algorithm>

namespace ns::radio {
namespace {

using ns::crtp::MemChannel;
using ns::crtp::Port;

constexpr uint8_t kInfoChannel = static_cast<uint8_t>(MemChannel::Info);
constexpr uint8_t kWriteChannel = static_cast<uint8_t>(MemChannel::Write);

std::string hex(uint32_t v) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string out = "0x";
    bool started = false;
    for (int shift = 28; shift >= 0; shift -= 4) {
        const uint8_t nibble = (v >> shift) & 0xF;
        started = started || nibble != 0 || shift == 0;
        if (started) {
            out += kDigits[nibble];
        }
    }
    return out;
}

MemoryResult result(MemoryStatus s, std::string message, uint32_t address = 0) {
    return MemoryResult{s, std::move(message), address};
}

}  // namespace

const char* toString(MemoryStatus s) {
    switch (s) {
        case MemoryStatus::Ok:
            return "ok";
        case MemoryStatus::Busy:
            return "another memory operation is running";
        case MemoryStatus::NotListed:
            return "the vehicle's memories have not been listed yet";
        case MemoryStatus::NoSuchMemory:
            return "no such memory on the vehicle";
        case MemoryStatus::TooSmall:
            return "does not fit the memory";
        case MemoryStatus::WriteFailed:
            return "the vehicle refused the write";
        case MemoryStatus::Timeout:
            return "no answer from the vehicle";
    }
    return "?";
}

MemoryClient::MemoryClient(CrtpConnection& connection, MemoryClientConfig config)
    : connection_(connection),
      config_(std::move(config)),
      requests_(connection, config_.clock, config_.requests) {}

MemoryStatus MemoryClient::list(ListDone done) {
    {
        std::lock_guard lock(mutex_);
        if (busy_) {
            return MemoryStatus::Busy;
        }
        busy_ = true;
    }
    requests_.submit(
        ns::crtp::encodeMemCountRequest(),
        [](const ns::crtp::Packet& p) {
            return p.is(Port::Mem, kInfoChannel) && ns::crtp::decodeMemCountReply(p).ok();
        },
        [this, done](const ns::crtp::Packet* reply) {
            auto found = std::make_shared<std::vector<MemoryInfo>>();
            if (reply == nullptr) {
                finishList(
                    result(MemoryStatus::Timeout, "the vehicle did not answer the memory count"),
                    *found, done);
                return;
            }
            requestInfo(0, ns::crtp::decodeMemCountReply(*reply)->count, found, done);
        });
    return MemoryStatus::Ok;
}

void MemoryClient::requestInfo(uint8_t id, uint8_t count,
                               std::shared_ptr<std::vector<MemoryInfo>> found, ListDone done) {
    if (id >= count) {
        finishList(result(MemoryStatus::Ok, {}), *found, done);
        return;
    }
    requests_.submit(
        ns::crtp::encodeMemInfoRequest({id}),
        [id](const ns::crtp::Packet& p) {
            if (!p.is(Port::Mem, kInfoChannel)) {
                return false;
            }
            const auto d = ns::crtp::decodeMemInfoReply(p);
            return d.ok() && d->id == id;
        },
        [this, id, count, found, done](const ns::crtp::Packet* reply) {
            if (reply == nullptr) {
                finishList(result(MemoryStatus::Timeout,
                                  "the vehicle did not answer the info of "
                                  "memory " +
                                      std::to_string(id)),
                           *found, done);
                return;
            }
            const auto d = ns::crtp::decodeMemInfoReply(*reply);
            found->push_back(MemoryInfo{d->id, d->type, d->size_bytes, d->serial});
            requestInfo(static_cast<uint8_t>(id + 1), count, found, done);
        });
}

void MemoryClient::finishList(const MemoryResult& r, const std::vector<MemoryInfo>& found,
                              const ListDone& done) {
    {
        std::lock_guard lock(mutex_);
        busy_ = false;
        if (r.ok()) {
            memories_ = found;
        }
    }
    if (done) {
        done(r, found);
    }
}

bool MemoryClient::listed() const {
    std::lock_guard lock(mutex_);
    return memories_.has_value();
}

std::vector<MemoryInfo> MemoryClient::memories() const {
    std::lock_guard lock(mutex_);
    return memories_.value_or(std::vector<MemoryInfo>{});
}

std::optional<MemoryInfo> MemoryClient::findType(uint8_t type) const {
    std::lock_guard lock(mutex_);
    if (!memories_) {
        return std::nullopt;
    }
    const auto it = std::find_if(memories_->begin(), memories_->end(),
                                 [type](const MemoryInfo& m) { return m.type == type; });
    return it == memories_->end() ? std::nullopt : std::optional<MemoryInfo>(*it);
}

MemoryResult MemoryClient::checkWrite(uint8_t id, uint32_t address, std::size_t length) const {
    std::lock_guard lock(mutex_);
    if (!memories_) {
        return result(MemoryStatus::NotListed, toString(MemoryStatus::NotListed));
    }
    const auto it = std::find_if(memories_->begin(), memories_->end(),
                                 [id](const MemoryInfo& m) { return m.id == id; });
    if (it == memories_->end()) {
        return result(MemoryStatus::NoSuchMemory,
                      "the vehicle has no memory " + std::to_string(id));
    }
    if (static_cast<uint64_t>(address) + length > it->size_bytes) {
        const uint64_t room = address < it->size_bytes ? it->size_bytes - address : 0;
        return result(MemoryStatus::TooSmall,
                      std::to_string(length) + " bytes at " + hex(address) + " do not fit memory " +
                          std::to_string(id) + " (" + std::to_string(it->size_bytes) +
                          " bytes): room for " + std::to_string(room),
                      address);
    }
    return result(busy_ ? MemoryStatus::Busy : MemoryStatus::Ok,
                  busy_ ? toString(MemoryStatus::Busy) : "");
}

MemoryStatus MemoryClient::write(uint8_t id, uint32_t address, std::span<const uint8_t> bytes,
                                 Progress progress, Done done) {
    const MemoryResult check = checkWrite(id, address, bytes.size());
    if (!check.ok()) {
        return check.status;
    }
    auto job = std::make_shared<WriteJob>();
    job->id = id;
    job->address = address;
    job->bytes.assign(bytes.begin(), bytes.end());
    job->progress = std::move(progress);
    job->done = std::move(done);
    {
        std::lock_guard lock(mutex_);
        if (busy_) {
            return MemoryStatus::Busy;
        }
        busy_ = true;
    }
    sendChunk(job);
    return MemoryStatus::Ok;
}

void MemoryClient::sendChunk(std::shared_ptr<WriteJob> job) {
    if (job->written == job->bytes.size()) {
        finishWrite(*job, result(MemoryStatus::Ok, {}, job->address));
        return;
    }
    const std::size_t length =
        std::min(ns::crtp::kMemClientChunkBytes, job->bytes.size() - job->written);
    ns::crtp::MemWriteRequest request;
    request.id = job->id;
    request.address = job->address + static_cast<uint32_t>(job->written);
    request.data.assign(std::span<const uint8_t>(job->bytes).subspan(job->written, length));
    const uint8_t id = request.id;
    const uint32_t address = request.address;
    // Chunks are at most 24 bytes, always encodable.
    requests_.submit(
        *ns::crtp::encodeMemWriteRequest(request),
        [id, address](const ns::crtp::Packet& p) {
            if (!p.is(Port::Mem, kWriteChannel)) {
                return false;
            }
            const auto d = ns::crtp::decodeMemWriteReply(p);
            return d.ok() && d->id == id && d->address == address;
        },
        [this, job, length](const ns::crtp::Packet* reply) { onChunkAnswer(job, length, reply); });
}

void MemoryClient::onChunkAnswer(const std::shared_ptr<WriteJob>& job, std::size_t length,
                                 const ns::crtp::Packet* reply) {
    const uint32_t address = job->address + static_cast<uint32_t>(job->written);
    if (reply == nullptr) {
        finishWrite(*job, result(MemoryStatus::Timeout,
                                 "no answer to the write at " + hex(address) + " of memory " +
                                     std::to_string(job->id) + " after every resend",
                                 address));
        return;
    }
    const auto d = ns::crtp::decodeMemWriteReply(*reply);
    if (d->status != ns::crtp::kMemStatusOk) {
        finishWrite(*job, result(MemoryStatus::WriteFailed,
                                 "the vehicle refused the write at " + hex(address) +
                                     " of memory " + std::to_string(job->id) + " (status " +
                                     std::to_string(d->status) + ")",
                                 address));
        return;
    }
    job->written += length;
    if (job->progress) {
        job->progress(job->written, job->bytes.size());
    }
    sendChunk(job);
}

void MemoryClient::finishWrite(const WriteJob& job, const MemoryResult& r) {
    {
        std::lock_guard lock(mutex_);
        busy_ = false;
    }
    if (job.done) {
        job.done(r);
    }
}

bool MemoryClient::handlePacket(const ns::crtp::Packet& packet) {
    return packet.port() == Port::Mem && requests_.handle(packet);
}

void MemoryClient::tick() {
    requests_.tick();
}

}  // namespace ns::radio
