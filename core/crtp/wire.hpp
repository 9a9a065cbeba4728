#pragma once
// Explicit little-endian packing into CRTP payloads. Every field is written byte by byte so the
// layout never depends on struct padding or host byte order.
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "core/crtp/packet.hpp"

namespace ns::crtp {

// A bounded string with no heap: names in TOCs, console text, version strings.
template <std::size_t N>
struct FixedString {
    std::array<char, N> chars{};
    uint8_t length = 0;

    std::string_view view() const { return {chars.data(), length}; }
    // False (and left unchanged) when `s` does not fit.
    bool assign(std::string_view s) {
        if (s.size() > N) {
            return false;
        }
        length = static_cast<uint8_t>(s.size());
        for (std::size_t i = 0; i < s.size(); ++i) {
            chars[i] = s[i];
        }
        return true;
    }
    friend bool operator==(const FixedString& a, const FixedString& b) {
        return a.view() == b.view();
    }
};

// Names in param/log TOCs and set-by-name: at most what a 30-byte packet can carry.
using Name = FixedString<26>;

constexpr bool isPrintableName(std::string_view s) {
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20u || u >= 0x7Fu) {
            return false;
        }
    }
    return true;
}

// Metres as the int16 millimetres of the localization and packed-setpoint payloads; false for a
// value that is not finite or does not fit (±32.767 m).
inline bool toMm(float v_m, int16_t& out) {
    if (!std::isfinite(v_m)) {
        return false;
    }
    const float mm = std::round(v_m * 1000.0f);
    if (mm < -32768.0f || mm > 32767.0f) {
        return false;
    }
    out = static_cast<int16_t>(mm);
    return true;
}

// Appends to a packet's payload; any overflow latches ok() to false and writes nothing more.
class Writer {
public:
    Writer(Packet& packet, Port port, uint8_t channel, uint8_t link_bits) : p_(packet) {
        p_ = Packet{};
        p_.setHeader(port, channel, link_bits);
    }

    Writer& u8(uint8_t v) {
        if (!room(1)) {
            return *this;
        }
        p_.data[p_.size++] = v;
        return *this;
    }
    Writer& u16(uint16_t v) {
        if (!room(2)) {
            return *this;
        }
        p_.data[p_.size++] = static_cast<uint8_t>(v);
        p_.data[p_.size++] = static_cast<uint8_t>(v >> 8);
        return *this;
    }
    Writer& u24(uint32_t v) {
        if (!room(3)) {
            return *this;
        }
        for (int i = 0; i < 3; ++i) {
            p_.data[p_.size++] = static_cast<uint8_t>(v >> (8 * i));
        }
        return *this;
    }
    Writer& u32(uint32_t v) {
        if (!room(4)) {
            return *this;
        }
        for (int i = 0; i < 4; ++i) {
            p_.data[p_.size++] = static_cast<uint8_t>(v >> (8 * i));
        }
        return *this;
    }
    Writer& i16(int16_t v) { return u16(static_cast<uint16_t>(v)); }
    Writer& i32(int32_t v) { return u32(static_cast<uint32_t>(v)); }
    Writer& f32(float v) { return u32(std::bit_cast<uint32_t>(v)); }
    Writer& boolean(bool v) { return u8(v ? 1 : 0); }
    Writer& bytes(std::span<const uint8_t> b) {
        if (!room(b.size())) {
            return *this;
        }
        for (uint8_t v : b) {
            p_.data[p_.size++] = v;
        }
        return *this;
    }
    Writer& text(std::string_view s) {
        if (!room(s.size())) {
            return *this;
        }
        for (char c : s) {
            p_.data[p_.size++] = static_cast<uint8_t>(c);
        }
        return *this;
    }
    // NUL-terminated; an embedded NUL would split the string on the far side, so it is refused.
    Writer& cstring(std::string_view s) {
        if (s.find('\0') != std::string_view::npos) {
            ok_ = false;
            return *this;
        }
        text(s);
        return u8(0);
    }

    bool ok() const { return ok_; }
    std::size_t size() const { return p_.size; }

private:
    bool room(std::size_t n) {
        if (!ok_ || p_.size + n > kMaxPayload) {
            ok_ = false;
            return false;
        }
        return true;
    }

    Packet& p_;
    bool ok_ = true;
};

// Reads from a payload; reading past the end latches ok() to false and yields zeros.
class Reader {
public:
    explicit Reader(std::span<const uint8_t> bytes) : b_(bytes) {}
    explicit Reader(const Packet& p) : b_(p.payload()) {}

    uint8_t u8() {
        if (!take(1)) {
            return 0;
        }
        return b_[pos_++];
    }
    uint16_t u16() {
        if (!take(2)) {
            return 0;
        }
        const auto v = static_cast<uint16_t>(b_[pos_] | (b_[pos_ + 1] << 8));
        pos_ += 2;
        return v;
    }
    uint32_t u24() {
        if (!take(3)) {
            return 0;
        }
        uint32_t v = 0;
        for (int i = 0; i < 3; ++i) {
            v |= static_cast<uint32_t>(b_[pos_++]) << (8 * i);
        }
        return v;
    }
    uint32_t u32() {
        if (!take(4)) {
            return 0;
        }
        uint32_t v = 0;
        for (int i = 0; i < 4; ++i) {
            v |= static_cast<uint32_t>(b_[pos_++]) << (8 * i);
        }
        return v;
    }
    int16_t i16() { return static_cast<int16_t>(u16()); }
    int32_t i32() { return static_cast<int32_t>(u32()); }
    float f32() { return std::bit_cast<float>(u32()); }
    bool boolean() { return u8() != 0; }

    // A NUL-terminated string into `out`; fails on a missing NUL or one that does not fit.
    template <std::size_t N>
    bool cstring(FixedString<N>& out) {
        if (!ok_) {
            return false;
        }
        std::size_t end = pos_;
        while (end < b_.size() && b_[end] != 0) {
            ++end;
        }
        if (end >= b_.size() || end - pos_ > N) {
            ok_ = false;
            return false;
        }
        out.length = static_cast<uint8_t>(end - pos_);
        for (std::size_t i = 0; i < out.length; ++i) {
            out.chars[i] = static_cast<char>(b_[pos_ + i]);
        }
        pos_ = end + 1;
        return true;
    }
    // All remaining bytes as text (console, version strings); fails if they do not fit.
    template <std::size_t N>
    bool rest(FixedString<N>& out) {
        if (!ok_ || remaining() > N) {
            ok_ = false;
            return false;
        }
        out.length = static_cast<uint8_t>(remaining());
        for (std::size_t i = 0; i < out.length; ++i) {
            out.chars[i] = static_cast<char>(b_[pos_ + i]);
        }
        pos_ = b_.size();
        return true;
    }
    std::span<const uint8_t> restBytes() {
        auto r = b_.subspan(pos_);
        pos_ = b_.size();
        return r;
    }

    bool ok() const { return ok_; }
    std::size_t remaining() const { return pos_ <= b_.size() ? b_.size() - pos_ : 0; }
    bool atEnd() const { return remaining() == 0; }

private:
    bool take(std::size_t n) {
        if (!ok_ || remaining() < n) {
            ok_ = false;
            return false;
        }
        return true;
    }

    std::span<const uint8_t> b_;
    std::size_t pos_ = 0;
    bool ok_ = true;
};

// Small raw value (param values: 1, 2, 4 or 8 bytes; app-channel data up to 30).
template <std::size_t N>
struct ByteBuffer {
    std::array<uint8_t, N> bytes{};
    uint8_t size = 0;

    std::span<const uint8_t> view() const { return {bytes.data(), size}; }
    bool assign(std::span<const uint8_t> b) {
        if (b.size() > N) {
            return false;
        }
        size = static_cast<uint8_t>(b.size());
        for (std::size_t i = 0; i < b.size(); ++i) {
            bytes[i] = b[i];
        }
        return true;
    }
    friend bool operator==(const ByteBuffer& a, const ByteBuffer& b) {
        if (a.size != b.size) {
            return false;
        }
        for (std::size_t i = 0; i < a.size; ++i) {
            if (a.bytes[i] != b.bytes[i]) {
                return false;
            }
        }
        return true;
    }
};

}  // namespace ns::crtp
