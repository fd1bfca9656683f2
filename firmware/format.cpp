// firmware/format.cpp - vsnprintf and snprintf without a heap, for the
// firmware: newlib's own (nano or not) reach malloc and realloc, which the
// heap guard refuses, and nano's prints no floating point. Linked before
// libc, these replace newlib's.
//
//   char line[64];
//   std::snprintf(line, sizeof line, "t=%6.1f s  %-8s %s", 12.25, "start", "to_table");
//
// The conversions: %d %i %u %x %X %o %c %s %p %% and %f %F (%e %g print as
// %f), with the flags - 0 + space #, a width and a precision (numbers or
// *), and the lengths hh h l ll z j t. A conversion it does not know is
// printed as written. The output is cut at the size (and always
// terminated when the size is not 0); the return value is the length the
// whole text would have, as the C standard says.
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>

namespace {

struct sink {
    char* out;
    std::size_t size;
    std::size_t length = 0;
    void put(char c) {
        if (length + 1 < size) out[length] = c;
        ++length;
    }
    void repeat(char c, int n) {
        for (int i = 0; i < n; ++i) put(c);
    }
};

struct spec {
    bool left = false, zero = false, plus = false, space = false, alt = false;
    int width = 0;
    int precision = -1;
};

/// digits (most significant first) with sign/prefix, padded to the width.
void emit(sink& s, const spec& f, const char* prefix, const char* digits, int ndigits, int min_digits) {
    int plen = 0;
    while (prefix[plen] != '\0') ++plen;
    const int zeros = min_digits > ndigits ? min_digits - ndigits : 0;
    const int body = plen + zeros + ndigits;
    const int pad = f.width > body ? f.width - body : 0;
    if (!f.left && !(f.zero && f.precision < 0)) s.repeat(' ', pad);
    for (int i = 0; i < plen; ++i) s.put(prefix[i]);
    if (!f.left && f.zero && f.precision < 0) s.repeat('0', pad);
    s.repeat('0', zeros);
    for (int i = 0; i < ndigits; ++i) s.put(digits[i]);
    if (f.left) s.repeat(' ', pad);
}

void integer(sink& s, const spec& f, std::uint64_t v, bool negative, unsigned base, bool upper) {
    char buf[24];
    int n = 0;
    const char* set = upper ? "0123456789ABCDEF" : "0123456789abcdef";
    while (v != 0) {
        buf[n++] = set[v % base];
        v /= base;
    }
    char digits[24];
    for (int i = 0; i < n; ++i) digits[i] = buf[n - 1 - i];
    int min_digits = f.precision < 0 ? 1 : f.precision;
    const char* prefix = negative ? "-" : f.plus ? "+" : f.space ? " " : "";
    if (f.alt && base == 16 && n != 0) prefix = upper ? "0X" : "0x";
    if (f.alt && base == 8 && min_digits <= n) min_digits = n + 1;
    emit(s, f, prefix, digits, n, min_digits);
}

void floating(sink& s, spec f, double v) {
    const bool negative = std::signbit(v);
    const char* sign = negative ? "-" : f.plus ? "+" : f.space ? " " : "";
    if (std::isnan(v) || std::isinf(v)) {
        f.precision = -1;
        f.zero = false;
        emit(s, f, sign, std::isnan(v) ? "nan" : "inf", 3, 0);
        return;
    }
    int precision = f.precision < 0 ? 6 : f.precision;
    if (precision > 17) precision = 17;
    double a = std::fabs(v);
    if (a >= 1e19) {  // beyond 64 bits: the digits above 1e19 as zeros
        int exp10 = 0;
        while (a >= 1e19) {
            a /= 10;
            ++exp10;
        }
        char digits[64];
        int n = 0;
        auto whole = static_cast<std::uint64_t>(a);
        char buf[24];
        int k = 0;
        while (whole != 0) {
            buf[k++] = static_cast<char>('0' + whole % 10);
            whole /= 10;
        }
        while (k != 0) digits[n++] = buf[--k];
        while (exp10-- != 0 && n < 40) digits[n++] = '0';
        if (precision != 0) digits[n++] = '.';
        for (int i = 0; i < precision; ++i) digits[n++] = '0';
        f.precision = -1;
        emit(s, f, sign, digits, n, 0);
        return;
    }
    double scale = 1;
    for (int i = 0; i < precision; ++i) scale *= 10;
    // Round half away from zero at the precision.
    double whole_d = std::floor(a);
    double frac = std::round((a - whole_d) * scale);
    if (frac >= scale) {
        whole_d += 1;
        frac -= scale;
    }
    auto whole = static_cast<std::uint64_t>(whole_d);
    auto fraction = static_cast<std::uint64_t>(frac);
    char digits[48];
    int n = 0;
    char buf[24];
    int k = 0;
    do {
        buf[k++] = static_cast<char>('0' + whole % 10);
        whole /= 10;
    } while (whole != 0);
    while (k != 0) digits[n++] = buf[--k];
    if (precision != 0 || f.alt) digits[n++] = '.';
    for (int i = precision - 1; i >= 0; --i) {
        digits[n + i] = static_cast<char>('0' + fraction % 10);
        fraction /= 10;
    }
    n += precision;
    f.precision = -1;
    emit(s, f, sign, digits, n, 0);
}

}  // namespace

extern "C" int vsnprintf(char* out, std::size_t size, const char* format, va_list args) {
    sink s{out, size};
    for (const char* p = format; *p != '\0'; ++p) {
        if (*p != '%') {
            s.put(*p);
            continue;
        }
        const char* start = p++;
        spec f;
        for (;; ++p) {
            if (*p == '-') f.left = true;
            else if (*p == '0') f.zero = true;
            else if (*p == '+') f.plus = true;
            else if (*p == ' ') f.space = true;
            else if (*p == '#') f.alt = true;
            else break;
        }
        if (*p == '*') {
            f.width = va_arg(args, int);
            if (f.width < 0) {
                f.left = true;
                f.width = -f.width;
            }
            ++p;
        } else {
            while (*p >= '0' && *p <= '9') f.width = f.width * 10 + (*p++ - '0');
        }
        if (*p == '.') {
            ++p;
            f.precision = 0;
            if (*p == '*') {
                f.precision = va_arg(args, int);
                if (f.precision < 0) f.precision = -1;
                ++p;
            } else {
                while (*p >= '0' && *p <= '9') f.precision = f.precision * 10 + (*p++ - '0');
            }
        }
        int longs = 0;  // 0 int, 1 long, 2 long long, 3 size_t/ptrdiff_t/intmax_t
        if (*p == 'h') {
            ++p;
            if (*p == 'h') ++p;
        } else if (*p == 'l') {
            longs = 1;
            if (*++p == 'l') {
                longs = 2;
                ++p;
            }
        } else if (*p == 'z' || *p == 't') {
            longs = 3;
            ++p;
        } else if (*p == 'j') {
            longs = 2;
            ++p;
        }
        const char c = *p;
        switch (c) {
            case 'd':
            case 'i': {
                long long v = longs == 2   ? va_arg(args, long long)
                              : longs == 1 ? va_arg(args, long)
                              : longs == 3 ? static_cast<long long>(va_arg(args, std::ptrdiff_t))
                                           : va_arg(args, int);
                const bool neg = v < 0;
                const std::uint64_t mag = neg ? 0 - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
                integer(s, f, mag, neg, 10, false);
                break;
            }
            case 'u':
            case 'x':
            case 'X':
            case 'o': {
                const std::uint64_t v = longs == 2   ? va_arg(args, unsigned long long)
                                        : longs == 1 ? va_arg(args, unsigned long)
                                        : longs == 3 ? va_arg(args, std::size_t)
                                                     : va_arg(args, unsigned);
                f.plus = f.space = false;
                integer(s, f, v, false, c == 'u' ? 10 : c == 'o' ? 8 : 16, c == 'X');
                break;
            }
            case 'p': {
                f.alt = true;
                integer(s, f, reinterpret_cast<std::uintptr_t>(va_arg(args, void*)), false, 16, false);
                break;
            }
            case 'c': {
                const char ch = static_cast<char>(va_arg(args, int));
                f.precision = -1;
                f.zero = false;
                emit(s, f, "", &ch, 1, 0);
                break;
            }
            case 's': {
                const char* str = va_arg(args, const char*);
                if (str == nullptr) str = "(null)";
                int n = 0;
                while (str[n] != '\0' && (f.precision < 0 || n < f.precision)) ++n;
                f.precision = -1;
                f.zero = false;
                emit(s, f, "", str, n, 0);
                break;
            }
            case 'f':
            case 'F':
            case 'e':
            case 'E':
            case 'g':
            case 'G': floating(s, f, va_arg(args, double)); break;
            case '%': s.put('%'); break;
            default:  // unknown: as written
                for (const char* q = start; q <= p && *q != '\0'; ++q) s.put(*q);
                if (*p == '\0') --p;
                break;
        }
    }
    if (size != 0) out[s.length < size ? s.length : size - 1] = '\0';
    return static_cast<int>(s.length);
}

extern "C" int snprintf(char* out, std::size_t size, const char* format, ...) {
    va_list args;
    va_start(args, format);
    const int n = vsnprintf(out, size, format, args);
    va_end(args);
    return n;
}
