#include "app/recorder/log_salvage.hpp"

#include <bit>
#include <cstring>
#include <filesystem>

namespace ns::rec {
namespace {

// An SQLite varint at `at` (1–9 bytes, big-endian 7-bit groups, the 9th byte whole); false if
// it runs past `end`.
bool varint(const uint8_t* p, std::size_t end, std::size_t& at, uint64_t& v) {
    v = 0;
    for (int k = 0; k < 9; ++k) {
        if (at >= end) {
            return false;
        }
        const uint8_t b = p[at++];
        if (k == 8) {
            v = (v << 8) | b;
            return true;
        }
        v = (v << 7) | (b & 0x7f);
        if ((b & 0x80) == 0) {
            return true;
        }
    }
    return true;
}

uint32_t get32(const uint8_t* p) {
    return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | p[3];
}

// Bytes a value of this serial type takes in the record body.
uint64_t serialBytes(uint64_t type) {
    static constexpr uint8_t kFixed[] = {0, 1, 2, 3, 4, 6, 8, 8, 0, 0, 0, 0};
    return type < 12 ? kFixed[type] : (type - 12) / 2;
}

// A big-endian two's-complement integer of `n` bytes.
int64_t bigEndianInt(const uint8_t* p, uint64_t n) {
    uint64_t u = (p[0] & 0x80) ? ~uint64_t{0} : 0;
    for (uint64_t k = 0; k < n; ++k) {
        u = (u << 8) | p[k];
    }
    return static_cast<int64_t>(u);
}

}  // namespace

PageSalvager::PageSalvager(const std::string& path) : file_(path, std::ios::binary) {
    uint8_t h[100] = {};
    file_.read(reinterpret_cast<char*>(h), sizeof h);
    if (file_.gcount() != sizeof h || std::memcmp(h, "SQLite format 3", 16) != 0) {
        return;
    }
    uint32_t size = (uint32_t{h[16]} << 8) | h[17];
    size = size == 1 ? 65536 : size;
    if (size < 512 || size > 65536 || (size & (size - 1)) != 0 || h[20] >= size - 480) {
        return;
    }
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    if (ec) {
        return;
    }
    page_size_ = size;
    usable_ = size - h[20];
    pages_ = static_cast<uint32_t>(std::min<uintmax_t>(bytes / size, UINT32_MAX));  // whole pages
}

bool PageSalvager::readPage(uint32_t page, std::vector<uint8_t>& out) {
    if (page == 0 || page > pages_) {
        return false;
    }
    out.resize(page_size_);
    file_.clear();
    file_.seekg(static_cast<std::streamoff>(page - 1) * page_size_);
    file_.read(reinterpret_cast<char*>(out.data()), page_size_);
    return file_.gcount() == static_cast<std::streamsize>(page_size_);
}

bool PageSalvager::payload(const std::vector<uint8_t>& page, std::size_t at, uint64_t size,
                           std::vector<uint8_t>& out) {
    // Table-leaf local size (fileformat2.html, "B-tree Pages"): all of it up to X, else a
    // part of M…X bytes and a chain of overflow pages of U−4 bytes each.
    const uint64_t u = usable_;
    const uint64_t x = u - 35;
    const uint64_t m = ((u - 12) * 32 / 255) - 23;
    uint64_t local = size;
    if (size > x) {
        const uint64_t k = m + ((size - m) % (u - 4));
        local = k <= x ? k : m;
    }
    if (at + local + (local < size ? 4 : 0) > u) {
        return false;
    }
    out.assign(page.begin() + static_cast<std::ptrdiff_t>(at),
               page.begin() + static_cast<std::ptrdiff_t>(at + local));
    if (local == size) {
        return true;
    }
    uint32_t next = get32(page.data() + at + local);
    std::vector<uint8_t> over;
    // A chain cannot be longer than the file; a loop or a lost page ends it.
    for (uint32_t hops = 0; out.size() < size; ++hops) {
        if (hops > pages_ || !readPage(next, over)) {
            return false;
        }
        const std::size_t take = std::min<uint64_t>(size - out.size(), u - 4);
        out.insert(out.end(), over.begin() + 4,
                   over.begin() + 4 + static_cast<std::ptrdiff_t>(take));
        next = get32(over.data());
    }
    return true;
}

std::optional<SalvagedRow> PageSalvager::decodeCell(const std::vector<uint8_t>& page, uint32_t pgno,
                                                    uint16_t cell, std::size_t max_bytes) {
    const std::size_t hdr = headerOffset(pgno);
    const uint16_t cells = get16(page, hdr + 3);
    const std::size_t ptr = hdr + 8 + 2 * std::size_t{cell};
    if (cell >= cells || ptr + 2 > usable_) {
        return std::nullopt;
    }
    std::size_t at = get16(page, ptr);
    if (at < hdr + 8 + 2 * std::size_t{cells} || at >= usable_) {
        return std::nullopt;  // a pointer into the header or past the page: a torn page
    }
    uint64_t size = 0;
    uint64_t rowid = 0;
    if (!varint(page.data(), usable_, at, size) || !varint(page.data(), usable_, at, rowid) ||
        size > (uint64_t{1} << 31)) {
        return std::nullopt;
    }
    std::vector<uint8_t> body;
    if (!payload(page, at, size, body)) {
        return std::nullopt;
    }
    std::size_t h = 0;
    uint64_t header = 0;
    if (!varint(body.data(), body.size(), h, header) || header > body.size() || header < h) {
        return std::nullopt;
    }
    SalvagedRow row;
    row.page = pgno;
    row.cell = cell;
    row.rowid = static_cast<int64_t>(rowid);
    uint64_t data = header;
    while (h < header) {
        uint64_t type = 0;
        if (!varint(body.data(), header, h, type) || type == 10 || type == 11) {
            return std::nullopt;
        }
        const uint64_t n = serialBytes(type);
        if (data + n > body.size()) {
            return std::nullopt;
        }
        const uint8_t* p = body.data() + data;
        SalvagedValue v;
        if (type == 0) {
            v.type = SalvagedValue::Type::Null;
        } else if (type <= 6) {
            v.type = SalvagedValue::Type::Int;
            v.i = bigEndianInt(p, n);
        } else if (type == 7) {
            v.type = SalvagedValue::Type::Real;
            v.d = std::bit_cast<double>(static_cast<uint64_t>(bigEndianInt(p, 8)));
        } else if (type == 8 || type == 9) {
            v.type = SalvagedValue::Type::Int;
            v.i = static_cast<int64_t>(type - 8);
        } else {
            v.type = type % 2 == 0 ? SalvagedValue::Type::Blob : SalvagedValue::Type::Text;
            v.i = static_cast<int64_t>(n);
            if (v.type == SalvagedValue::Type::Text || n <= max_bytes) {
                v.bytes.assign(reinterpret_cast<const char*>(p), n);
            }
        }
        row.values.push_back(std::move(v));
        data += n;
    }
    return row;
}

std::optional<SalvagedRow> PageSalvager::row(uint32_t page, uint16_t cell) {
    std::vector<uint8_t> buf;
    if (!readPage(page, buf) || buf[headerOffset(page)] != 0x0D) {
        return std::nullopt;
    }
    return decodeCell(buf, page, cell, SIZE_MAX);
}

}  // namespace ns::rec
