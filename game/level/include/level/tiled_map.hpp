// Tiled maps as read from TMX or JSON, before they become a Level: the shared form of both readers, with positions.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deixis/ai/diagnostic.hpp"
#include "level/level.hpp"

namespace deixis::game::tiled {

inline constexpr std::size_t kNoOffset = static_cast<std::size_t>(-1);
/// Tiles per map (and layer) side at most: beyond that a number is a typo, not a level, and decoding
/// its layers would ask for gigabytes.
inline constexpr int kMaxMapSide = 4096;

/// Group layers nested deeper than this are an error: Tiled maps nest a few, and each level is a
/// reader's recursion (a file of 100,000 nested groups overflowed the stack).
inline constexpr int kMaxGroupDepth = 64;

/// Tiles that a map's base64 layers may decode to in all (64 layers of 4096 x 4096, 4 GiB of tile
/// numbers): layers are decoded one at a time, so memory stays one layer's, but a small file of
/// compressed empty layers could ask for hours of inflating. Past it the layer is refused, positioned.
inline constexpr std::uint64_t kMaxDecodedTiles = 64ull * kMaxMapSide * kMaxMapSide;

/// True when a layer of width x height may be decoded (1..kMaxMapSide on each side).
inline bool sideOk(int width, int height) { return width >= 1 && height >= 1 && width <= kMaxMapSide && height <= kMaxMapSide; }

/// Where something was read: a byte offset (XML) or a JSON path such as `layers[1].objects[0].type`
/// (JSON), in document `doc` of the Reading.
struct Where {
    int doc = 0;
    std::size_t offset = kNoOffset;
    std::string path;
};

/// A custom property. `type` as Tiled writes it ("" and "string" are strings); `value` is the value's
/// text (numbers as written, booleans "true"/"false").
struct Property {
    std::string name, type, value;
    Where nameAt, valueAt;
};

/// A tile of a tileset that has data: its class (Tiled 1.8 `type`, 1.9 `class`) and properties.
struct TileData {
    int id = 0;
    std::string cls;
    Where at, clsAt;
    std::vector<Property> properties;
};

/// A tileset: embedded in the map, or external (`source`, read into a document of its own).
struct Tileset {
    std::uint32_t firstGid = 0;
    std::string source;  // external file as written in the map, "" when embedded
    Where at;            // the map's tileset reference
    int doc = 0;         // the document the tileset's own data is in (relative paths start there)
    std::string name;
    int tileCount = 0;
    std::vector<TileData> tiles;
    std::vector<std::pair<std::string, Where>> images;  // image sources as written (sheet or collection)
};

/// An object of an object layer. Tile objects have a gid; point objects `point`.
struct Object {
    int id = 0;
    std::string cls;
    Where at, clsAt, gidAt;
    std::uint32_t gid = 0;
    double x = 0, y = 0, width = 0, height = 0;
    bool point = false;
    std::string unsupported;  // "polygon", "text", "template", ...: what this reader does not place
    std::vector<Property> properties;
};

/// A tile layer (gids row by row, north first) or an object layer.
struct Layer {
    bool objects = false;
    std::string name;
    Where at;
    int width = 0, height = 0;
    std::vector<std::uint32_t> gids;         // raw, flip bits included (empty while `deferred`)
    bool deferred = false;                   // base64 data kept encoded: the builder decodes it, one layer at a time
    std::string encoded, compression;        // when deferred: the base64 text and its compression ("" = none)
    Where dataAt;                            // the data element / value
    std::vector<std::size_t> gidOffsets;     // XML: byte offset of each gid (CSV or <tile> data); else empty
    bool jsonArray = false;                  // JSON: gids are the array dataAt.path[i]
    std::vector<Object> objectList;
};

struct Map {
    Where at;
    std::string orientation = "orthogonal";
    Where orientationAt;
    bool infinite = false;
    Where infiniteAt;
    int width = 0, height = 0, tileWidth = 0, tileHeight = 0;
    std::vector<Property> properties;
    std::vector<Tileset> tilesets;
    std::vector<Layer> layers;  // group layers flattened, document order
};

/// A file the map is read from, with what positions need.
struct Document {
    std::string path;
    std::string text;
    bool json = false;
    std::vector<std::size_t> lineStarts;
};

/// The documents and diagnostics of one map read.
class Reading {
public:
    /// Adds a document (the map is document 0) and returns its index.
    int addDocument(std::string path, std::string text, bool json);
    const Document& document(int doc) const { return docs_[static_cast<std::size_t>(doc)]; }
    void error(const Where& where, std::string message) { add(where, ai::Severity::Error, std::move(message)); }
    void warning(const Where& where, std::string message) { add(where, ai::Severity::Warning, std::move(message)); }
    bool failed() const { return ai::hasErrors(diagnostics_); }
    /// The line and byte column of `where` in its document (0, 0 when it has none).
    TextPos position(const Where& where) const;
    /// Diagnostics so far, and dropping those added since: a map whose tile data does not decode
    /// reports the data errors alone, as when the readers decoded it (the builder decodes it now).
    std::size_t mark() const { return diagnostics_.size(); }
    void dropSince(std::size_t mark) {
        diagnostics_.resize(mark);
        diagnosticDocs_.resize(mark);
    }
    /// Every diagnostic in file order: the map's by position, then each tileset's.
    std::vector<ai::Diagnostic> takeDiagnostics();

private:
    void add(const Where& where, ai::Severity severity, std::string message);
    std::vector<Document> docs_;
    std::vector<ai::Diagnostic> diagnostics_;
    std::vector<int> diagnosticDocs_;  // the document of each diagnostic
};

/// Where cell `i` of a tile layer's data is.
Where cellWhere(const Layer& layer, std::size_t i);

/// Reads a Tiled map (JSON when `json`, else TMX) and its external tilesets into a Level
/// (tiled_build.cpp): what parseLevelFile does for .tmx, .tmj and .json files.
LevelParse readTiledLevel(std::string_view bytes, std::string_view path, bool json, LevelChecks checks = LevelChecks::File);

// --- readers (tiled_tmx.cpp, tiled_json.cpp): fill the shared form; false after a fatal error -----
bool readTmxMap(Reading& reading, int doc, Map& map);
bool readTsxTileset(Reading& reading, int doc, Tileset& tileset);
bool readJsonMap(Reading& reading, int doc, Map& map);
bool readJsonTileset(Reading& reading, int doc, Tileset& tileset);

/// Byte offset of the value at a JSON path (`layers[2].data[7]`) in JSON text, or kNoOffset.
std::size_t jsonPathOffset(std::string_view text, std::string_view path);

// --- tile data (tiled_data.cpp) -------------------------------------------------------------------
/// Decodes base64 tile data, inflating "zlib"/"gzip" or "zstd" ("" = uncompressed), into exactly
/// `count` little-endian gids. nullopt and a reason in *error otherwise.
std::optional<std::vector<std::uint32_t>> decodeTileData(std::string_view base64, std::string_view compression,
                                                         std::size_t count, std::string* error);
/// The same into `gids` (resized to `count`, its storage reused): false and a reason in *error otherwise.
bool decodeTileDataInto(std::string_view base64, std::string_view compression, std::size_t count,
                        std::vector<std::uint32_t>& gids, std::string* error);
/// Base64 of bytes (the writers and tests use it to produce encoded data).
std::string base64Encode(std::string_view bytes);

}  // namespace deixis::game::tiled
