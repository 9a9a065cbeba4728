#pragma once
// Building short console lines without printf: floats through varargs would promote to double,
// which the firmware forbids (-Wdouble-promotion, soft-float double on the Cortex-M4F).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace ns::fw {

template <std::size_t N>
class TextLine {
public:
    TextLine& add(std::string_view s) {
        for (char c : s) {
            put(c);
        }
        return *this;
    }
    TextLine& add(std::int32_t v) {
        char digits[11];
        int n = 0;
        // Work in negative numbers: -INT32_MIN does not fit.
        std::int32_t x = v < 0 ? v : -v;
        do {
            digits[n++] = static_cast<char>('0' - x % 10);
            x /= 10;
        } while (x != 0 && n < 11);
        if (v < 0) {
            put('-');
        }
        while (n > 0) {
            put(digits[--n]);
        }
        return *this;
    }
    // Fixed point with `decimals` digits (0..4), rounded half away from zero.
    TextLine& fixed(float v, int decimals) {
        if (!(v == v)) {
            return add("nan");
        }
        int scale = 1;
        for (int i = 0; i < decimals && i < 4; ++i) {
            scale *= 10;
        }
        const float limit = 2.0e9f / static_cast<float>(scale);
        if (v > limit || v < -limit) {
            return add(v > 0.0f ? "big" : "-big");
        }
        const float scaled = v * static_cast<float>(scale);
        const auto q = static_cast<std::int32_t>(scaled < 0.0f ? scaled - 0.5f : scaled + 0.5f);
        const std::int32_t whole = q / scale;
        std::int32_t frac = q % scale;
        if (q < 0 && whole == 0) {
            put('-');
        }
        add(whole);
        if (decimals > 0) {
            put('.');
            frac = frac < 0 ? -frac : frac;
            for (int div = scale / 10; div > 0; div /= 10) {
                put(static_cast<char>('0' + (frac / div) % 10));
            }
        }
        return *this;
    }
    TextLine& hex(std::uint64_t v, int digits) {
        for (int i = digits - 1; i >= 0; --i) {
            put("0123456789ABCDEF"[(v >> (4 * i)) & 0xFu]);
        }
        return *this;
    }

    std::string_view view() const { return {buf_, len_}; }

private:
    void put(char c) {
        if (len_ < N) {
            buf_[len_++] = c;
        }
    }
    char buf_[N]{};
    std::size_t len_ = 0;
};

using Line = TextLine<96>;

}  // namespace ns::fw
