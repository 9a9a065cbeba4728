#include "radio/toc_cache.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/crtp/crc32.hpp"
#include "core/crtp/log.hpp"
#include "core/crtp/param.hpp"

namespace ns::radio {
namespace {

constexpr std::string_view kMagic = "nanoswarm-toc 1";
constexpr uint64_t kFetchTagBase = 0x7FC0'0000'0000'0000ull;
constexpr unsigned kMaxRestarts = 2;

uint32_t textCrc(std::string_view s) {
    return ns::crtp::crc32(
        std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(s.data()), s.size()));
}

bool nameOk(std::string_view s) {
    return !s.empty() && s.size() <= ns::crtp::kMaxTocNameChars && ns::crtp::isPrintableName(s) &&
           s.find('\t') == std::string_view::npos;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = s.find(sep, start);
        if (end == std::string_view::npos) {
            out.push_back(s.substr(start));
            return out;
        }
        out.push_back(s.substr(start, end - start));
        start = end + 1;
    }
}

std::optional<uint64_t> parseHex(std::string_view s, std::size_t max_digits) {
    if (s.empty() || s.size() > max_digits) {
        return std::nullopt;
    }
    uint64_t v = 0;
    for (char c : s) {
        int d;
        if (c >= '0' && c <= '9') {
            d = c - '0';
        } else if (c >= 'a' && c <= 'f') {
            d = c - 'a' + 10;
        } else if (c >= 'A' && c <= 'F') {
            d = c - 'A' + 10;
        } else {
            return std::nullopt;
        }
        v = v << 4 | static_cast<uint64_t>(d);
    }
    return v;
}

std::optional<uint64_t> parseDec(std::string_view s) {
    if (s.empty() || s.size() > 9) {
        return std::nullopt;
    }
    uint64_t v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') {
            return std::nullopt;
        }
        v = v * 10 + static_cast<uint64_t>(c - '0');
    }
    return v;
}

std::string hex8(uint32_t v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%08" PRIx32, v);
    return buf;
}

}  // namespace

const char* toString(TocKind k) {
    return k == TocKind::Param ? "param" : "log";
}

bool tocTypeValid(TocKind kind, uint8_t type) {
    return kind == TocKind::Param ? ns::crtp::paramTypeValid(type) : ns::crtp::logTypeValid(type);
}

Toc::Toc(TocKind kind, uint32_t crc, std::vector<TocEntry> entries)
    : kind_(kind), crc_(crc), entries_(std::move(entries)) {
    for (std::size_t i = 0; i < entries_.size(); ++i) {
        index_.emplace(entries_[i].fullName(), static_cast<uint16_t>(i));
    }
}

const TocEntry* Toc::find(std::string_view full_name) const {
    const auto it = index_.find(std::string(full_name));
    return it == index_.end() ? nullptr : &entries_[it->second];
}

const TocEntry* Toc::find(std::string_view group, std::string_view name) const {
    std::string full(group);
    full += '.';
    full += name;
    return find(full);
}

const TocEntry* Toc::byId(uint16_t id) const {
    return id < entries_.size() ? &entries_[id] : nullptr;
}

TocCache::TocCache(std::filesystem::path directory) : dir_(std::move(directory)) {}

std::filesystem::path TocCache::defaultDirectory() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0') {
        return std::filesystem::path(xdg) / "nanoswarm" / "toc";
    }
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
        return std::filesystem::path(home) / ".cache" / "nanoswarm" / "toc";
    }
    return {};
}

std::filesystem::path TocCache::pathFor(TocKind kind, uint32_t crc) const {
    return dir_ / (std::string(toString(kind)) + "_" + hex8(crc) + ".toc");
}

std::string TocCache::serialize(const Toc& toc) {
    std::ostringstream os;
    os << kMagic << '\n'
       << "kind " << toString(toc.kind()) << '\n'
       << "crc " << hex8(toc.crc()) << '\n'
       << "count " << toc.size() << '\n';
    for (const TocEntry& e : toc.entries()) {
        char type[8];
        std::snprintf(type, sizeof type, "%02x", static_cast<unsigned>(e.type));
        os << e.id << '\t' << type << '\t' << e.group << '\t' << e.name << '\n';
    }
    std::string body = os.str();
    body += "end " + hex8(textCrc(body)) + "\n";
    return body;
}

std::optional<Toc> TocCache::parse(std::string_view text) {
    // The checksum line covers every byte before it.
    if (text.size() < 14 || text.back() != '\n') {
        return std::nullopt;
    }
    const std::size_t last = text.rfind('\n', text.size() - 2);
    if (last == std::string_view::npos) {
        return std::nullopt;
    }
    const std::string_view body = text.substr(0, last + 1);
    const std::string_view tail = text.substr(last + 1, text.size() - last - 2);
    if (tail.substr(0, 4) != "end ") {
        return std::nullopt;
    }
    const auto sum = parseHex(tail.substr(4), 8);
    if (!sum || tail.size() != 12 || *sum != textCrc(body)) {
        return std::nullopt;
    }
    auto lines = split(body.substr(0, body.size() - 1), '\n');
    if (lines.size() < 4 || lines[0] != kMagic) {
        return std::nullopt;
    }
    TocKind kind;
    if (lines[1] == "kind param") {
        kind = TocKind::Param;
    } else if (lines[1] == "kind log") {
        kind = TocKind::Log;
    } else {
        return std::nullopt;
    }
    if (lines[2].substr(0, 4) != "crc " || lines[3].substr(0, 6) != "count ") {
        return std::nullopt;
    }
    const auto crc = parseHex(lines[2].substr(4), 8);
    const auto count = parseDec(lines[3].substr(6));
    if (!crc || !count || *count > 0xFFFF || lines.size() != 4 + *count) {
        return std::nullopt;
    }
    std::vector<TocEntry> entries;
    entries.reserve(*count);
    for (std::size_t i = 0; i < *count; ++i) {
        const auto f = split(lines[4 + i], '\t');
        if (f.size() != 4) {
            return std::nullopt;
        }
        const auto id = parseDec(f[0]);
        const auto type = parseHex(f[1], 2);
        if (!id || *id != i || !type || !tocTypeValid(kind, static_cast<uint8_t>(*type)) ||
            !nameOk(f[2]) || !nameOk(f[3]) ||
            f[2].size() + f[3].size() > ns::crtp::kMaxTocNameChars) {
            return std::nullopt;
        }
        entries.push_back(TocEntry{static_cast<uint16_t>(i), static_cast<uint8_t>(*type),
                                   std::string(f[2]), std::string(f[3])});
    }
    return Toc(kind, static_cast<uint32_t>(*crc), std::move(entries));
}

std::optional<Toc> TocCache::load(TocKind kind, uint32_t crc,
                                  std::optional<std::size_t> count) const {
    if (!enabled()) {
        return std::nullopt;
    }
    std::ifstream in(pathFor(kind, crc), std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    auto toc = parse(ss.str());
    if (!toc || toc->kind() != kind || toc->crc() != crc || (count && toc->size() != *count)) {
        return std::nullopt;
    }
    return toc;
}

bool TocCache::store(const Toc& toc) const {
    if (!enabled()) {
        return false;
    }
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    const auto path = pathFor(toc.kind(), toc.crc());
    auto tmp = path;
    tmp += ".tmp" + std::to_string(reinterpret_cast<uintptr_t>(&toc) & 0xFFFFFF);
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) {
            return false;
        }
        out << serialize(toc);
        if (!out.flush()) {
            return false;
        }
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        return false;
    }
    return true;
}

// ---------------------------------------------------------------------------------------------

TocFetcher::TocFetcher(TocKind kind, RequestQueue& requests, TocCache cache)
    : kind_(kind),
      requests_(requests),
      cache_(std::move(cache)),
      port_(kind == TocKind::Param ? ns::crtp::Port::Param : ns::crtp::Port::Log) {}

bool TocFetcher::start(Progress progress, Done done) {
    uint64_t gen;
    {
        std::lock_guard lock(mutex_);
        if (busy_) {
            return false;
        }
        busy_ = true;
        gen = ++generation_;
        restarts_ = 0;
        progress_ = std::move(progress);
        done_ = std::move(done);
    }
    requestInfo(gen);
    return true;
}

bool TocFetcher::busy() const {
    std::lock_guard lock(mutex_);
    return busy_;
}

void TocFetcher::cancel() {
    uint64_t gen;
    {
        std::lock_guard lock(mutex_);
        gen = generation_++;
        busy_ = false;
    }
    requests_.cancel(kFetchTagBase + gen);
}

void TocFetcher::requestInfo(uint64_t gen) {
    const auto port = port_;
    const ns::crtp::Packet req = kind_ == TocKind::Param ? ns::crtp::encodeParamTocInfoRequest()
                                                         : ns::crtp::encodeLogTocInfoRequest();
    requests_.submit(
        req,
        [port](const ns::crtp::Packet& p) {
            return p.is(port, ns::crtp::kTocChannel) && p.size >= 1 &&
                   p.data[0] == static_cast<uint8_t>(ns::crtp::TocCommand::GetInfoV2);
        },
        [this, gen](const ns::crtp::Packet* reply) { onInfo(gen, reply); }, kFetchTagBase + gen);
}

void TocFetcher::onInfo(uint64_t gen, const ns::crtp::Packet* reply) {
    if (reply == nullptr) {
        finish(gen, Result{false, false, "no answer to TOC info request", nullptr, {}});
        return;
    }
    const auto info = kind_ == TocKind::Param ? ns::crtp::decodeParamTocInfo(*reply)
                                              : ns::crtp::decodeLogTocInfo(*reply);
    if (!info) {
        finish(gen, Result{false,
                           false,
                           std::string("bad TOC info reply: ") + ns::crtp::toString(info.error),
                           nullptr,
                           {}});
        return;
    }
    std::shared_ptr<const Toc> known;
    {
        std::lock_guard lock(mutex_);
        // The table fetched last time on this link (a reconnect to unchanged firmware).
        if (last_ && last_->crc() == info->crc && last_->size() == info->count) {
            known = last_;
        }
    }
    if (!known) {
        if (auto cached = cache_.load(kind_, info->crc, info->count)) {
            known = std::make_shared<const Toc>(std::move(*cached));
        }
    }
    if (known) {
        Progress progress;
        {
            std::lock_guard lock(mutex_);
            progress = progress_;
        }
        if (progress) {
            progress(info->count, info->count);
        }
        finish(gen, Result{true, true, {}, std::move(known), *info});
        return;
    }
    {
        std::lock_guard lock(mutex_);
        if (gen != generation_) {
            return;
        }
        info_ = *info;
        items_.assign(info->count, std::nullopt);
        received_ = 0;
    }
    if (info->count == 0) {
        finish(gen, Result{true,
                           false,
                           {},
                           std::make_shared<const Toc>(kind_, info->crc, std::vector<TocEntry>{}),
                           *info});
        return;
    }
    const auto port = port_;
    for (uint16_t id = 0; id < info->count; ++id) {
        const ns::crtp::Packet req = kind_ == TocKind::Param
                                         ? ns::crtp::encodeParamTocItemRequest(id)
                                         : ns::crtp::encodeLogTocItemRequest(id);
        requests_.submit(
            req,
            [port, id](const ns::crtp::Packet& p) {
                if (!p.is(port, ns::crtp::kTocChannel) || p.size < 1 ||
                    p.data[0] != static_cast<uint8_t>(ns::crtp::TocCommand::GetItemV2)) {
                    return false;
                }
                // [0x02] alone = "no such id": it cannot name the id it answers.
                return p.size == 1 ||
                       (p.size >= 3 && static_cast<uint16_t>(p.data[1] | p.data[2] << 8) == id);
            },
            [this, gen, id](const ns::crtp::Packet* reply) { onItem(gen, id, reply); },
            kFetchTagBase + gen);
    }
}

void TocFetcher::onItem(uint64_t gen, uint16_t id, const ns::crtp::Packet* reply) {
    if (reply == nullptr) {
        requests_.cancel(kFetchTagBase + gen);
        finish(gen,
               Result{false, false, "no answer to TOC item " + std::to_string(id), nullptr, {}});
        return;
    }
    const auto item = kind_ == TocKind::Param ? ns::crtp::decodeParamTocItem(*reply)
                                              : ns::crtp::decodeLogTocItem(*reply);
    if (!item || !item->found || item->item.id != id) {
        // The table changed under us (or the reply is garbage): start over from the info.
        requests_.cancel(kFetchTagBase + gen);
        uint64_t next = 0;
        {
            std::lock_guard lock(mutex_);
            if (gen != generation_) {
                return;
            }
            if (restarts_ < kMaxRestarts) {
                ++restarts_;
                next = ++generation_;
            }
        }
        if (next != 0) {
            requestInfo(next);
        } else {
            finish(
                gen,
                Result{false, false, "TOC item " + std::to_string(id) + " refused", nullptr, {}});
        }
        return;
    }
    Progress progress;
    std::size_t received = 0;
    std::size_t total = 0;
    bool complete = false;
    ns::crtp::TocInfo info;
    std::vector<TocEntry> entries;
    {
        std::lock_guard lock(mutex_);
        if (gen != generation_ || id >= items_.size()) {
            return;
        }
        if (!items_[id]) {
            items_[id] = TocEntry{id, item->item.type, std::string(item->item.group.view()),
                                  std::string(item->item.name.view())};
            ++received_;
        }
        received = received_;
        total = items_.size();
        progress = progress_;
        complete = received_ == items_.size();
        if (complete) {
            info = info_;
            entries.reserve(items_.size());
            for (auto& e : items_) {
                entries.push_back(std::move(*e));
            }
            items_.clear();
        }
    }
    if (progress) {
        progress(received, total);
    }
    if (complete) {
        auto toc = std::make_shared<const Toc>(kind_, info.crc, std::move(entries));
        cache_.store(*toc);
        finish(gen, Result{true, false, {}, std::move(toc), info});
    }
}

void TocFetcher::finish(uint64_t gen, Result result) {
    Done done;
    {
        std::lock_guard lock(mutex_);
        // A restart renumbers the generation; accept completions of the latest one only.
        if (gen != generation_ || !busy_) {
            return;
        }
        busy_ = false;
        if (result.ok) {
            last_ = result.toc;
        }
        done = std::move(done_);
        progress_ = nullptr;
    }
    if (done) {
        done(result);
    }
}

}  // namespace ns::radio
