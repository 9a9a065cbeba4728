#pragma once
// Reads the rows of a damaged SQLite file straight from its table-leaf pages, without the
// b-tree above them (docs/log-format.md, "Truncated and damaged files").
//
// Why: SQLite reaches a row only through the interior pages above its leaf. Those are written
// wherever the file ended when the tree last grew a level, so a file cut at 90 % often loses the
// one interior page that leads to nearly every intact leaf ("invalid page number" in
// integrity_check) — then no query can read any chunk, although 90 % of the leaves are there.
// Every page of the file is looked at instead; a table-leaf page (type 0x0D) is decoded cell by
// cell with the record format of https://www.sqlite.org/fileformat2.html (overflow chains
// followed while their pages exist). Which table a row came from is told by its shape (the
// flight-log schema is fixed, log_reader.cpp). Plain C++, no SQLite.
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace ns::rec {

struct SalvagedValue {
    enum class Type : uint8_t { Null, Int, Real, Text, Blob };
    Type type = Type::Null;
    int64_t i = 0;
    double d = 0.0;
    std::string bytes;  // text or blob
    bool numeric() const { return type == Type::Int || type == Type::Real; }
    double number() const { return type == Type::Int ? static_cast<double>(i) : d; }
};

struct SalvagedRow {
    uint32_t page = 0;  // where it was found, for row()
    uint16_t cell = 0;
    int64_t rowid = 0;
    std::vector<SalvagedValue> values;
};

class PageSalvager {
public:
    explicit PageSalvager(const std::string& path);
    bool ok() const { return page_size_ > 0; }
    uint32_t pages() const { return pages_; }  // whole pages in the file

    // Every cell of every table-leaf page that decodes, in page order. `max_bytes`: a blob
    // longer than this is handed without its bytes (its length is always in `i`), so a scan
    // does not copy blobs.
    template <class Fn>
    void forEachRow(Fn&& fn, std::size_t max_bytes = SIZE_MAX) {
        std::vector<uint8_t> page;
        for (uint32_t p = 1; p <= pages_; ++p) {
            if (!readPage(p, page) || page[headerOffset(p)] != 0x0D) {
                continue;
            }
            const uint16_t cells = get16(page, headerOffset(p) + 3);
            for (uint16_t c = 0; c < cells; ++c) {
                if (auto row = decodeCell(page, p, c, max_bytes)) {
                    fn(*row);
                }
            }
        }
    }
    // One row again (blobs whole), e.g. a chunk's data when it is plotted.
    std::optional<SalvagedRow> row(uint32_t page, uint16_t cell);

private:
    static uint16_t get16(const std::vector<uint8_t>& b, std::size_t at) {
        return static_cast<uint16_t>((b[at] << 8) | b[at + 1]);
    }
    static std::size_t headerOffset(uint32_t page) { return page == 1 ? 100 : 0; }
    bool readPage(uint32_t page, std::vector<uint8_t>& out);
    std::optional<SalvagedRow> decodeCell(const std::vector<uint8_t>& page, uint32_t pgno,
                                          uint16_t cell, std::size_t max_bytes);
    // The payload of a cell: `local` bytes from the page, the rest from the overflow chain.
    bool payload(const std::vector<uint8_t>& page, std::size_t at, uint64_t size,
                 std::vector<uint8_t>& out);

    std::ifstream file_;
    uint32_t page_size_ = 0;
    uint32_t usable_ = 0;
    uint32_t pages_ = 0;
};

}  // namespace ns::rec
