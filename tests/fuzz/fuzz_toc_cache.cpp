// The TOC cache files (radio/toc_cache.cpp): a file in the cache directory with any content
// loads as a table or as nothing, never crashes; a table that loads serializes and parses back
// to the same entries. An input whose first byte is '!' is a file body without its checksum
// line: the target appends a correct "end <crc32>" line, so the fuzzer gets past the checksum
// into the parser of the header and the entries.
#include <cstdio>

#include "core/crtp/crc32.hpp"
#include "fuzz_file_common.hpp"
#include "radio/toc_cache.hpp"

namespace {

std::string withChecksum(std::string body) {
    const uint32_t crc = ns::crtp::crc32(
        std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(body.data()), body.size()));
    char line[16];
    std::snprintf(line, sizeof line, "end %08x\n", static_cast<unsigned>(crc));
    return body + line;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const std::string file = size > 0 && data[0] == '!'
                                 ? withChecksum(ns::fuzz::text(data + 1, size - 1))
                                 : ns::fuzz::text(data, size);
    data = reinterpret_cast<const uint8_t*>(file.data());
    size = file.size();
    const std::string_view bytes(file);
    if (const auto toc = ns::radio::TocCache::parse(bytes)) {
        const auto again = ns::radio::TocCache::parse(ns::radio::TocCache::serialize(*toc));
        ns::fuzz::require(again.has_value());
        ns::fuzz::require(again->size() == toc->size() && again->crc() == toc->crc());
        for (std::size_t i = 0; i < toc->size(); ++i) {
            const ns::radio::TocEntry& a = toc->entries()[i];
            const ns::radio::TocEntry& b = again->entries()[i];
            ns::fuzz::require(a.id == b.id && a.type == b.type && a.group == b.group &&
                              a.name == b.name);
            ns::fuzz::require(toc->byId(a.id) != nullptr);
        }
    }
    // The same bytes as the cache file of a param and a log table (the path the client uses).
    static const ns::radio::TocCache cache(ns::fuzz::scratchDir() / "toc");
    std::filesystem::create_directories(cache.directory());
    for (const ns::radio::TocKind kind : {ns::radio::TocKind::Param, ns::radio::TocKind::Log}) {
        const std::filesystem::path p = cache.pathFor(kind, 0x12345678u);
        ns::fuzz::writeInput(p.lexically_relative(ns::fuzz::scratchDir()).string(), data, size);
        (void)cache.load(kind, 0x12345678u);
        (void)cache.load(kind, 0x12345678u, std::size_t{3});
    }
    return 0;
}
