// Tiled tile data in base64, optionally zlib/gzip- or zstd-compressed: decoding to gids, and base64 for writers.
#include "level/tiled_map.hpp"

#include <bit>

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

/// Little-endian gids from `bytes` into `gids` (x86 and ARM are little-endian: a copy, else a swap).
void storeGids(const unsigned char* bytes, std::vector<std::uint32_t>& gids) {
    for (std::size_t i = 0; i < gids.size(); ++i)
        gids[i] = static_cast<std::uint32_t>(bytes[i * 4]) | static_cast<std::uint32_t>(bytes[i * 4 + 1]) << 8 |
                  static_cast<std::uint32_t>(bytes[i * 4 + 2]) << 16 | static_cast<std::uint32_t>(bytes[i * 4 + 3]) << 24;
}

void littleEndianInPlace(std::vector<std::uint32_t>& gids) {
    if constexpr (std::endian::native != std::endian::little) {
        std::vector<std::uint32_t> raw = gids;
        storeGids(reinterpret_cast<const unsigned char*>(raw.data()), gids);
    }
}

/// zlib or gzip stream (told apart by its header) straight into the gids' storage, which must hold
/// exactly `gids.size()` tiles: a spare byte after them tells "too much data" from "exactly enough".
bool inflateInto(const std::string& in, std::vector<std::uint32_t>& gids, std::string* error) {
    z_stream s{};
    if (inflateInit2(&s, 15 + 32) != Z_OK) {
        *error = "zlib cannot start";
        return false;
    }
    const std::size_t size = gids.size() * 4;
    s.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
    s.avail_in = static_cast<uInt>(in.size());
    s.next_out = reinterpret_cast<Bytef*>(gids.data());
    s.avail_out = static_cast<uInt>(size);
    int rc = inflate(&s, Z_FINISH);
    std::size_t produced = size - s.avail_out;
    unsigned char spare = 0;
    if (rc != Z_STREAM_END && s.avail_out == 0) {  // full: the stream must end right here
        s.next_out = &spare;
        s.avail_out = 1;
        rc = inflate(&s, Z_FINISH);
        produced += 1 - s.avail_out;
    }
    inflateEnd(&s);
    if (rc != Z_STREAM_END || produced > size) {
        *error = produced > size ? "the compressed data holds more tiles than the layer" : "corrupt zlib/gzip data";
        return false;
    }
    if (produced != size) {
        *error = "tile data holds " + std::to_string(produced / 4) + " tiles, expected " + std::to_string(gids.size()) + " (width x height)";
        return false;
    }
    littleEndianInPlace(gids);
    return true;
}

bool zstdInto(const std::string& in, std::vector<std::uint32_t>& gids, std::string* error) {
    const std::size_t rc = ZSTD_decompress(gids.data(), gids.size() * 4, in.data(), in.size());
    if (ZSTD_isError(rc)) {
        *error = std::string("corrupt zstd data (") + ZSTD_getErrorName(rc) + ")";
        return false;
    }
    if (rc != gids.size() * 4) {
        *error = "tile data holds " + std::to_string(rc / 4) + " tiles, expected " + std::to_string(gids.size()) + " (width x height)";
        return false;
    }
    littleEndianInPlace(gids);
    return true;
}

}  // namespace

bool decodeTileDataInto(std::string_view base64, std::string_view compression, std::size_t count,
                        std::vector<std::uint32_t>& gids, std::string* error) {
    std::optional<std::string> bytes = base64Decode(base64, error);
    if (!bytes) return false;
    const bool packed = compression == "zlib" || compression == "gzip" || compression == "zstd";
    if (!packed && !compression.empty()) {
        *error = "unknown compression '" + std::string(compression) + "' (expected zlib, gzip or zstd)";
        return false;
    }
    gids.resize(count);  // reuses the storage of the previous layer: one layer's tiles at a time
    if (compression == "zstd") return zstdInto(*bytes, gids, error);
    if (packed) return inflateInto(*bytes, gids, error);
    if (bytes->size() != count * 4) {
        *error = "tile data holds " + std::to_string(bytes->size() / 4) + " tiles, expected " + std::to_string(count) +
                 " (width x height)";
        return false;
    }
    storeGids(reinterpret_cast<const unsigned char*>(bytes->data()), gids);
    return true;
}

std::optional<std::vector<std::uint32_t>> decodeTileData(std::string_view base64, std::string_view compression,
                                                         std::size_t count, std::string* error) {
    std::vector<std::uint32_t> gids;
    if (!decodeTileDataInto(base64, compression, count, gids, error)) return std::nullopt;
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
