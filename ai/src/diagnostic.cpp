// Printing diagnostics: one line each, with any control character or invalid UTF-8 from a file escaped.
#include "deixis/ai/diagnostic.hpp"

#include <cstdint>
#include <cstdio>

namespace deixis::ai {
namespace {

void appendHexByte(std::string& out, unsigned char b) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", b);
    out += buf;
}

/// Length of the well-formed UTF-8 sequence starting at s[i] (RFC 3629: no overlongs, no surrogates,
/// nothing above U+10FFFF), with its code point in *cp; 0 when the bytes there are not one.
std::size_t utf8Sequence(std::string_view s, std::size_t i, std::uint32_t* cp) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    std::uint32_t c = 0, min = 0;
    if (b0 < 0x80) {
        *cp = b0;
        return 1;
    } else if ((b0 & 0xE0) == 0xC0) {
        n = 2, c = b0 & 0x1Fu, min = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
        n = 3, c = b0 & 0x0Fu, min = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
        n = 4, c = b0 & 0x07u, min = 0x10000;
    } else {
        return 0;
    }
    if (s.size() - i < n) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        const auto b = static_cast<unsigned char>(s[i + k]);
        if ((b & 0xC0) != 0x80) return 0;
        c = (c << 6) | (b & 0x3Fu);
    }
    if (c < min || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return 0;
    *cp = c;
    return n;
}

/// Code points that are valid but must not reach a terminal as themselves.
bool needsEscape(std::uint32_t cp) {
    return cp < 0x20 || cp == 0x7F || (cp >= 0x80 && cp <= 0x9F) ||  // C0, DEL, C1
           (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069) ||  // bidi embeddings, isolates
           cp == 0x2028 || cp == 0x2029;  // line and paragraph separators end the line on some terminals
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        std::uint32_t cp = 0;
        const std::size_t n = utf8Sequence(text, i, &cp);
        if (n == 0) {
            appendHexByte(out, static_cast<unsigned char>(text[i]));
            ++i;
            continue;
        }
        if (!needsEscape(cp)) {
            out.append(text.substr(i, n));
        } else if (cp == '\n') {
            out += "\\n";
        } else if (cp == '\t') {
            out += "\\t";
        } else if (cp == '\r') {
            out += "\\r";
        } else if (cp < 0x80) {
            appendHexByte(out, static_cast<unsigned char>(cp));
        } else {
            char buf[16];
            std::snprintf(buf, sizeof buf, "\\u{%04x}", static_cast<unsigned>(cp));
            out += buf;
        }
        i += n;
    }
    return out;
}

std::string format(const Diagnostic& d) {
    std::string out = printable(d.file);
    if (d.line > 0) {
        out += ':' + std::to_string(d.line);
        if (d.col > 0) out += ':' + std::to_string(d.col);
    }
    out += d.severity == Severity::Error ? ": error: " : ": warning: ";
    out += printable(d.message);
    return out;
}

}  // namespace deixis::ai
