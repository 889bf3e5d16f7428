// Tiled tile data in base64, optionally zlib/gzip- or zstd-compressed: decoding to gids, and base64 for writers.
#include "level/tiled_map.hpp"

#include <zlib.h>
#include <zstd.h>

namespace deixis::game::tiled {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

int sextet(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

/// Base64 to bytes; whitespace (TMX data is indented) is skipped, '=' ends the data.
std::optional<std::string> base64Decode(std::string_view text, std::string* error) {
    std::string out;
    out.reserve(text.size() / 4 * 3);
    std::uint32_t acc = 0;
    int bits = 0;
    bool ended = false;
    for (char c : text) {
        if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
        if (c == '=') {
            ended = true;
            continue;
        }
        const int v = sextet(c);
        if (v < 0 || ended) {
            *error = ended ? "base64 data continues after its '=' padding" : "invalid base64 character";
            return std::nullopt;
        }
        acc = (acc << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<char>((acc >> bits) & 0xFFu));
        }
    }
    return out;
}

/// zlib or gzip stream (told apart by its header) to exactly `size` bytes.
std::optional<std::string> inflateExactly(const std::string& in, std::size_t size, std::string* error) {
    std::string out(size + 1, '\0');  // one spare byte tells "too much data" from "exactly enough"
    z_stream s{};
    if (inflateInit2(&s, 15 + 32) != Z_OK) {
        *error = "zlib cannot start";
        return std::nullopt;
    }
    s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    s.avail_in = static_cast<uInt>(in.size());
    s.next_out = reinterpret_cast<Bytef*>(out.data());
    s.avail_out = static_cast<uInt>(out.size());
    const int rc = inflate(&s, Z_FINISH);
    const std::size_t produced = out.size() - s.avail_out;
    inflateEnd(&s);
    if (rc != Z_STREAM_END) {
        *error = rc == Z_BUF_ERROR && produced > size ? "the compressed data holds more tiles than the layer"
                                                      : "corrupt zlib/gzip data";
        return std::nullopt;
    }
    out.resize(produced);
    return out;
}

std::optional<std::string> zstdExactly(const std::string& in, std::size_t size, std::string* error) {
    std::string out(size, '\0');
    const std::size_t rc = ZSTD_decompress(out.data(), out.size(), in.data(), in.size());
    if (ZSTD_isError(rc)) {
        *error = std::string("corrupt zstd data (") + ZSTD_getErrorName(rc) + ")";
        return std::nullopt;
    }
    out.resize(rc);
    return out;
}

}  // namespace

std::optional<std::vector<std::uint32_t>> decodeTileData(std::string_view base64, std::string_view compression,
                                                         std::size_t count, std::string* error) {
    std::optional<std::string> bytes = base64Decode(base64, error);
    if (!bytes) return std::nullopt;
    const std::size_t size = count * 4;
    if (compression == "zlib" || compression == "gzip")
        bytes = inflateExactly(*bytes, size, error);
    else if (compression == "zstd")
        bytes = zstdExactly(*bytes, size, error);
    else if (!compression.empty()) {
        *error = "unknown compression '" + std::string(compression) + "' (expected zlib, gzip or zstd)";
        return std::nullopt;
    }
    if (!bytes) return std::nullopt;
    if (bytes->size() != size) {
        *error = "tile data holds " + std::to_string(bytes->size() / 4) + " tiles, expected " + std::to_string(count) +
                 " (width x height)";
        return std::nullopt;
    }
    std::vector<std::uint32_t> gids(count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto b = [&](std::size_t k) { return static_cast<std::uint32_t>(static_cast<unsigned char>((*bytes)[i * 4 + k])); };
        gids[i] = b(0) | (b(1) << 8) | (b(2) << 16) | (b(3) << 24);
    }
    return gids;
}

std::string base64Encode(std::string_view bytes) {
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 3 <= bytes.size(); i += 3) {
        const std::uint32_t v = (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16) |
                                (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8) |
                                static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 2]));
        for (int k = 3; k >= 0; --k) out.push_back(kAlphabet[(v >> (6 * k)) & 63u]);
    }
    const std::size_t rest = bytes.size() - i;
    if (rest > 0) {
        std::uint32_t v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
        if (rest == 2) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
        out.push_back(kAlphabet[(v >> 18) & 63u]);
        out.push_back(kAlphabet[(v >> 12) & 63u]);
        out.push_back(rest == 2 ? kAlphabet[(v >> 6) & 63u] : '=');
        out.push_back('=');
    }
    return out;
}

}  // namespace deixis::game::tiled
