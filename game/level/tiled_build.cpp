// Tiled map -> Level: external tilesets, tile classes, layers and objects snapped to tiles, properties as header keys.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <tuple>
#include <unordered_map>

#include "files/files.hpp"
#include "files/named_path.hpp"
#include "level/brain_files.hpp"
#include "level/level_checks.hpp"
#include "level/level_schema.hpp"
#include "level/tiled_map.hpp"

namespace deixis::game::tiled {

namespace fs = std::filesystem;

int Reading::addDocument(std::string path, std::string text, bool json) {
    Document d{std::move(path), std::move(text), json, {0}};
    for (std::size_t i = 0; i < d.text.size(); ++i)
        if (d.text[i] == '\n') d.lineStarts.push_back(i + 1);
    docs_.push_back(std::move(d));
    return static_cast<int>(docs_.size()) - 1;
}

TextPos Reading::position(const Where& where) const {
    const Document& d = docs_[static_cast<std::size_t>(where.doc)];
    std::size_t offset = where.offset;
    if (d.json && !where.path.empty()) {
        // A missing member (a property without "name") is placed at the nearest enclosing value.
        std::string_view path = where.path;
        while ((offset = jsonPathOffset(d.text, path)) == kNoOffset && !path.empty()) {
            const std::size_t cut = path.find_last_of(".[");
            path = cut == std::string_view::npos ? std::string_view{} : path.substr(0, cut);
        }
    } else if (d.json && offset == kNoOffset) {
        offset = jsonPathOffset(d.text, "");
    }
    TextPos pos;
    if (offset != kNoOffset && offset <= d.text.size()) {
        // At the LF of a CR LF, the line end starts one byte earlier: the same column as in the text with LF.
        if (offset > 0 && offset < d.text.size() && d.text[offset] == '\n' && d.text[offset - 1] == '\r') --offset;
        const auto line = std::upper_bound(d.lineStarts.begin(), d.lineStarts.end(), offset) - 1;
        pos.line = static_cast<int>(line - d.lineStarts.begin()) + 1;
        // A byte-order mark is not a column (both parsers count its bytes in their offsets).
        const std::size_t start = line == d.lineStarts.begin() ? std::min(offset, d.text.size() - ai::withoutByteOrderMark(d.text).size()) : *line;
        pos.col = static_cast<int>(offset - start) + 1;
    }
    return pos;
}

void Reading::add(const Where& where, ai::Severity severity, std::string message) {
    const Document& d = docs_[static_cast<std::size_t>(where.doc)];
    if (d.json && !where.path.empty()) message = where.path + ": " + message;
    const TextPos pos = position(where);
    diagnostics_.push_back({d.path, pos.line, pos.col, severity, std::move(message)});
    diagnosticDocs_.push_back(where.doc);
}

std::vector<ai::Diagnostic> Reading::takeDiagnostics() {
    std::vector<std::size_t> order(diagnostics_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const ai::Diagnostic &x = diagnostics_[a], &y = diagnostics_[b];
        if (diagnosticDocs_[a] != diagnosticDocs_[b]) return diagnosticDocs_[a] < diagnosticDocs_[b];
        return x.line != y.line ? x.line < y.line : x.col < y.col;
    });
    std::vector<ai::Diagnostic> out;
    for (std::size_t i : order) out.push_back(std::move(diagnostics_[i]));
    diagnostics_.clear();
    diagnosticDocs_.clear();
    return out;
}

Where cellWhere(const Layer& layer, std::size_t i) {
    if (i < layer.gidOffsets.size()) return Where{layer.dataAt.doc, layer.gidOffsets[i], {}};
    if (layer.jsonArray) return Where{layer.dataAt.doc, kNoOffset, layer.dataAt.path + "[" + std::to_string(i) + "]"};
    return layer.dataAt;
}

namespace {

constexpr std::uint32_t kGidMask = 0x0FFFFFFFu;  // the top four bits are Tiled's flip/rotation flags

/// What stands on one cell: the thing's legend name, where it was put, and its properties.
struct Thing {
    const LegendName* name = nullptr;
    Where at;
    std::vector<const Property*> properties;  // tile's first, then the object's (later ones win)
};

std::string tileText(int col, int row) { return "tile " + std::to_string(col) + "," + std::to_string(row); }

/// An object coordinate in pixels as Tiled shows it: integers without a fraction, else to two places.
std::string pixels(double v) {
    char buf[48];
    std::snprintf(buf, sizeof buf, v == std::floor(v) && std::fabs(v) < 1e15 ? "%.0f" : "%.2f", v);
    return buf;
}

std::string typeName(const std::string& type) { return type.empty() ? "string" : type; }

/// Property types a header key or object property accepts (Tiled's names; "" is a string).
bool typeFits(HeaderKeyType want, const std::string& type) {
    switch (want) {
        case HeaderKeyType::Name: return type.empty() || type == "string";
        case HeaderKeyType::Seed: return type == "int" || type.empty() || type == "string";
        case HeaderKeyType::Float: return type == "float" || type == "int";
        case HeaderKeyType::Int: return type == "int";
        case HeaderKeyType::Brain: return type.empty() || type == "string" || type == "file";
    }
    return false;
}

const char* typeWanted(HeaderKeyType want) {
    switch (want) {
        case HeaderKeyType::Name: return "string";
        case HeaderKeyType::Seed: return "int";
        case HeaderKeyType::Float: return "float";
        case HeaderKeyType::Int: return "int";
        case HeaderKeyType::Brain: return "string or file";
    }
    return "string";
}

std::size_t layerCells(const Layer& l) {
    return static_cast<std::size_t>(std::max(0, l.width)) * static_cast<std::size_t>(std::max(0, l.height));
}

/// A tile data error: where, and what.
using DataError = std::pair<Where, std::string>;

/// Whether the map's base64 layers decode to at most kMaxDecodedTiles in all; else the error at the
/// first layer past the cap (nothing needs decoding to know: the sizes are in the layers' headers).
std::optional<DataError> pastDecodeCap(const Map& m) {
    std::uint64_t total = 0;
    for (const Layer& l : m.layers) {
        if (!l.deferred) continue;
        total += layerCells(l);
        if (total > kMaxDecodedTiles)
            return DataError{l.dataAt, "tile layer " + quoteToken(l.name) + ": the map's tile layers would decode to more than " +
                                           std::to_string(kMaxDecodedTiles) + " tiles (64 layers of " + std::to_string(kMaxMapSide) +
                                           " x " + std::to_string(kMaxMapSide) + "); this layer and the rest are refused"};
    }
    return std::nullopt;
}

/// Decodes base64 layers [first, end) one at a time into `gids`, only for their errors.
void dataErrors(std::vector<Layer>& layers, std::size_t first, std::vector<std::uint32_t>& gids, std::vector<DataError>& out) {
    for (std::size_t k = first; k < layers.size(); ++k) {
        Layer& l = layers[k];
        if (!l.deferred) continue;
        std::string why;
        if (!decodeTileDataInto(l.encoded, l.compression, layerCells(l), gids, &why))
            out.emplace_back(l.dataAt, "tile layer " + quoteToken(l.name) + ": " + why);
    }
}

class Builder {
public:
    Builder(Reading& reading, Map& map, std::string_view path, LevelChecks checks)
        : r_(reading), m_(map), path_(path), checks_(checks) {}

    LevelParse run() {
        // Tile data errors were the readers' when they decoded every layer up front: a map with one
        // reports those alone, so what the builder said before finding it is dropped.
        const std::size_t mark = r_.mark();
        if (const std::optional<DataError> cap = pastDecodeCap(m_)) {
            dataErrors_.push_back(*cap);
        } else if (checkMap() && loadTilesets()) {
            cells_ = static_cast<std::size_t>(m_.width) * static_cast<std::size_t>(m_.height);
            thingIndex_.assign(cells_, 0);
            terrain_.assign(cells_, nullptr);
            for (std::size_t k = 0; k < m_.layers.size() && dataErrors_.empty(); ++k)
                m_.layers[k].objects ? objectLayer(m_.layers[k]) : tileLayer(m_.layers[k], k);
            if (dataErrors_.empty()) {
                finishCells();
                headerProperties();
            }
        } else {
            dataErrors(m_.layers, 0, gids_, dataErrors_);
        }
        if (!dataErrors_.empty()) {
            r_.dropSince(mark);
            for (const auto& [at, message] : dataErrors_) r_.error(at, message);
        }
        LevelParse out;
        if (!r_.failed()) out.level = buildLevel();
        out.diagnostics = r_.takeDiagnostics();
        return out;
    }

private:
    bool checkMap() {
        if (m_.orientation != "orthogonal")
            r_.error(m_.orientationAt, "orientation " + quoteToken(m_.orientation) +
                                           " is not supported: Deixis maps are orthogonal (Map > Map Properties > Orientation)");
        if (m_.infinite)
            r_.error(m_.infiniteAt, "infinite maps are not supported: a level has a fixed size "
                                    "(untick Map > Map Properties > Infinite)");
        if (!sideOk(m_.width, m_.height))
            r_.error(m_.at, "map is " + std::to_string(m_.width) + " x " + std::to_string(m_.height) +
                                " tiles; expected 1.." + std::to_string(kMaxMapSide) + " on each side");
        if (m_.tileWidth < 1 || m_.tileHeight < 1) r_.error(m_.at, "tile width and height must be positive");
        return !r_.failed();
    }

    // A file a map or tileset names (a tileset, an image) resolves like a level's brain: only inside the
    // naming file's own tree or the project's assets/ and levels/, so a shared map cannot make the game
    // open /etc/passwd. Empty with the reason in *why when it leads elsewhere.
    std::string resolve(int doc, const std::string& named, std::string* why) const {
        NamedPath where = resolveNamedPath(named, r_.document(doc).path, repoRoot());
        if (!where.ok()) *why = std::move(where.error);
        return where.path;
    }

    void depend(const std::string& file) {
        if (std::find(deps_.begin(), deps_.end(), file) == deps_.end()) deps_.push_back(file);
    }

    bool loadTilesets() {
        std::sort(m_.tilesets.begin(), m_.tilesets.end(), [](const Tileset& a, const Tileset& b) { return a.firstGid < b.firstGid; });
        for (Tileset& t : m_.tilesets) {
            if (!t.source.empty() && !loadExternal(t)) continue;
            for (const auto& [image, at] : t.images) {
                std::string why;
                const std::string file = image.empty() ? std::string() : resolve(t.doc, image, &why);
                if (!why.empty()) {
                    r_.error(at, "tileset image " + why);
                    continue;
                }
                if (image.empty() || !readFile(file, &why))
                    r_.error(at, "cannot read tileset image '" + image + "'" + (why.empty() ? "" : " (" + why + ")"));
                depend(file);
            }
            for (const TileData& d : t.tiles) t.tileCount = std::max(t.tileCount, d.id + 1);
        }
        return !r_.failed();
    }

    bool loadExternal(Tileset& t) {
        std::string why;
        const std::string file = resolve(t.doc, t.source, &why);
        if (!why.empty()) {
            r_.error(t.at, "tileset " + why);
            return false;
        }
        std::optional<std::string> text = readFile(file, &why);
        depend(file);
        if (!text) {
            r_.error(t.at, "cannot read tileset '" + t.source + "' (" + why + ")");
            return false;
        }
        const std::string ext = fs::path(file).extension().string();
        const bool json = ext == ".tsj" || ext == ".json";
        const int doc = r_.addDocument(file, std::move(*text), json);
        return json ? readJsonTileset(r_, doc, t) : readTsxTileset(r_, doc, t);
    }

    /// The tile numbers the map's tilesets hold, for messages: "1..19" or "1..19, 20..35".
    std::string gidRanges() const {
        std::string out;
        for (const Tileset& t : m_.tilesets) {
            if (t.tileCount <= 0) continue;
            out += (out.empty() ? "" : ", ") + std::to_string(t.firstGid) + ".." +
                   std::to_string(static_cast<std::uint64_t>(t.firstGid) + static_cast<std::uint64_t>(t.tileCount) - 1);
        }
        return out.empty() ? "the map has no tiles in any tileset" : "its tilesets hold tile numbers " + out;
    }

    /// The tile a gid stands for, or nullptr (with an error at `at`, once per bad tile). `used` says
    /// where the number stands ("in layer 'things' at tile 3,4", "of object 7").
    const TileData* tileOf(std::uint32_t gid, const Where& at, const std::string& used) {
        const Tileset* set = nullptr;
        for (const Tileset& t : m_.tilesets)
            if (t.firstGid <= gid) set = &t;
        const int local = set ? static_cast<int>(gid - set->firstGid) : -1;
        if (!set || local >= set->tileCount) {
            r_.error(at, "tile number " + std::to_string(gid) + " " + used + " is in no tileset of the map (" + gidRanges() + ")");
            return nullptr;
        }
        for (const TileData& d : set->tiles)
            if (d.id == local) return &d;
        if (reported_.insert({set, local}).second)
            r_.error(at, "tile " + std::to_string(local) + " of tileset " + quoteToken(set->name) + " has no class (tile number " +
                             std::to_string(gid) + ", first used " + used + "; expected one of: " + legendNameList() + ")");
        return nullptr;
    }

    /// The legend name of a class, or nullptr with an error at `at` (once per place).
    const LegendName* legendOf(const std::string& cls, const Where& at, const std::string& what) {
        if (const LegendName* n = findLegendName(cls)) return n;
        if (reportedClass_.insert({at.doc, at.offset, at.path}).second) {
            const std::string near = nearestName(cls, legendNameViews());
            r_.error(at, "unknown class " + quoteToken(cls) + " " + what +
                             (near.empty() ? " (expected one of: " + legendNameList() + ")"
                              : near.size() == cls.size() && near != cls ? " (did you mean " + near + "? classes are lower case)"
                                                                          : " (did you mean " + near + "?)"));
        }
        return nullptr;
    }

    // A tile layer onto the cells. Base64 data is decoded here, into one buffer every layer reuses, so a
    // map of 32 layers costs one layer's tile numbers, not 32.
    void tileLayer(Layer& l, std::size_t index) {
        if (l.deferred) {
            std::string why;
            const bool ok = decodeTileDataInto(l.encoded, l.compression, layerCells(l), gids_, &why);
            std::string().swap(l.encoded);  // decoded once: the text is no longer needed
            if (!ok) {  // the map fails: the rest of the layers only for their data errors
                dataErrors_.emplace_back(l.dataAt, "tile layer " + quoteToken(l.name) + ": " + why);
                dataErrors(m_.layers, index + 1, gids_, dataErrors_);
                return;
            }
            paintLayer(l, gids_);
        } else {
            paintLayer(l, l.gids);
        }
    }

    void paintLayer(const Layer& l, const std::vector<std::uint32_t>& gids) {
        const std::size_t cells = cells_;
        if (l.width != m_.width || l.height != m_.height) {
            r_.error(l.at, "tile layer " + quoteToken(l.name) + " is " + std::to_string(l.width) + " x " + std::to_string(l.height) +
                               ", the map " + std::to_string(m_.width) + " x " + std::to_string(m_.height));
            return;
        }
        if (gids.size() != cells) {
            r_.error(l.dataAt, "tile layer " + quoteToken(l.name) + " holds " + std::to_string(gids.size()) + " tiles, expected " +
                                   std::to_string(cells) + " (width x height)");
            return;
        }
        // A gid that resolved once resolves the same everywhere: only a new or bad gid takes the path
        // that builds messages (bad ones every time, so each bad cell is still reported where it is).
        std::uint32_t lastGid = 0;
        Resolved last;
        for (std::size_t i = 0; i < cells; ++i) {
            const std::uint32_t gid = gids[i] & kGidMask;
            if (gid == 0) continue;
            const int col = static_cast<int>(i % static_cast<std::size_t>(m_.width)), row = static_cast<int>(i / static_cast<std::size_t>(m_.width));
            if (gid != lastGid) {
                last = resolveGid(l, gid, i, col, row);
                lastGid = last.name ? gid : 0;
                if (!last.name) continue;
            }
            const Cell cell = last.name->entry.cell;
            if (cell == Cell::Floor || cell == Cell::Wall || cell == Cell::Door) {
                terrain_[i] = last.name;  // an upper layer paints over a lower one
                continue;
            }
            Thing t{last.name, cellWhere(l, i), {}};
            for (const Property& p : last.tile->properties) t.properties.push_back(&p);
            place(col, row, std::move(t));
        }
    }

    struct Resolved {
        const LegendName* name = nullptr;
        const TileData* tile = nullptr;
    };

    // The legend name of a gid, from the cache or (first use, or an error) the full path with messages.
    Resolved resolveGid(const Layer& l, std::uint32_t gid, std::size_t i, int col, int row) {
        if (const auto it = resolved_.find(gid); it != resolved_.end()) return it->second;
        const TileData* tile = tileOf(gid, cellWhere(l, i), "in layer " + quoteToken(l.name) + " at " + tileText(col, row));
        if (!tile) return {};
        const LegendName* name = legendOf(tile->cls, tile->clsAt, "of tile " + std::to_string(tile->id));
        if (!name) return {};
        return resolved_[gid] = Resolved{name, tile};
    }

    void objectLayer(const Layer& l) {
        for (const Object& o : l.objectList) {
            const std::string what = "object " + std::to_string(o.id);
            if (!o.unsupported.empty()) {
                r_.error(o.at, what + " is a " + o.unsupported + " object, which places nothing (use tile objects, points or rectangles)");
                continue;
            }
            Thing t{nullptr, o.at, {}};
            const TileData* tile = nullptr;
            const std::uint32_t gid = o.gid & kGidMask;
            if (gid != 0 && !(tile = tileOf(gid, o.gidAt, "of " + what))) continue;
            if (tile)
                for (const Property& p : tile->properties) t.properties.push_back(&p);
            for (const Property& p : o.properties) t.properties.push_back(&p);
            if (!o.cls.empty()) t.name = legendOf(o.cls, o.clsAt, "of " + what);
            else if (tile) t.name = legendOf(tile->cls, tile->clsAt, "of tile " + std::to_string(tile->id));
            else r_.error(o.at, what + " has no class (expected one of: " + legendNameList() + ")");
            if (!t.name) continue;
            // Tile objects are anchored at their bottom-left corner; everything snaps by its centre.
            const double w = gid ? (o.width > 0 ? o.width : m_.tileWidth) : o.width;
            const double h = gid ? (o.height > 0 ? o.height : m_.tileHeight) : o.height;
            const double cx = o.point ? o.x : o.x + w / 2;
            const double cy = o.point ? o.y : gid ? o.y - h / 2 : o.y + h / 2;
            const double col = std::floor(cx / m_.tileWidth), row = std::floor(cy / m_.tileHeight);
            if (!(col >= 0 && row >= 0 && col < m_.width && row < m_.height)) {
                r_.error(o.at, what + " (" + t.name->name + ") at x " + pixels(o.x) + ", y " + pixels(o.y) + " lies outside the map (" +
                                   std::to_string(m_.width) + " x " + std::to_string(m_.height) + " tiles: x 0.." +
                                   std::to_string(static_cast<long long>(m_.width) * m_.tileWidth) + ", y 0.." +
                                   std::to_string(static_cast<long long>(m_.height) * m_.tileHeight) + " pixels)");
                continue;
            }
            place(static_cast<int>(col), static_cast<int>(row), std::move(t));
        }
    }

    /// Puts a terrain tile or a thing on cell (col, row), counted from the map's top-left as Tiled does.
    void place(int col, int row, Thing t) {
        const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(m_.width) + static_cast<std::size_t>(col);
        const Cell cell = t.name->entry.cell;
        if (cell == Cell::Floor || cell == Cell::Wall || cell == Cell::Door || cell == Cell::Exit) {
            terrain_[i] = t.name;  // an upper layer paints over a lower one
            if (cell == Cell::Exit) exits_.emplace_back(i, t.at);
            return;
        }
        if (cell == Cell::HeroStart) {
            // Up to four starts (players 1..4 in cell order: rows north to south, then west to east).
            if (heroes_ == kMaxHeroStarts) {
                r_.error(t.at, "fifth hero at " + tileText(col, row) + " (the first is at " + tileText(heroCol_, heroRow_) +
                                   "; at most 4: one per player)");
                return;
            }
            if (heroes_++ == 0) {
                heroCol_ = col;
                heroRow_ = row;
            }
        }
        if (thingAt(i).name) {
            r_.error(t.at, std::string("two things on ") + tileText(col, row) + ": " + t.name->name + " and " +
                               thingAt(i).name->name + " (one per tile)");
            return;
        }
        thingList_.push_back(std::move(t));
        thingIndex_[i] = static_cast<std::uint32_t>(thingList_.size());
    }

    void finishCells() {
        for (std::size_t i = 0; i < cells_; ++i) {
            const Thing& t = thingAt(i);
            if (!t.name || !terrain_[i] || terrain_[i]->entry.cell == Cell::Floor) continue;
            const int col = static_cast<int>(i % static_cast<std::size_t>(m_.width)), row = static_cast<int>(i / static_cast<std::size_t>(m_.width));
            r_.error(t.at, std::string("a ") + t.name->name + " on a " + terrain_[i]->name + " at " + tileText(col, row) +
                               " (things stand on floor)");
        }
        if (heroes_ == 0) r_.error(m_.at, "no hero: paint one 'hero' tile or place one 'hero' object");
        for (std::size_t i = 0; i < cells_; ++i)
            if (thingIndex_[i]) checkProperties(thingAt(i), placementAt(i));
    }

    Placement placementAt(std::size_t i) const {
        const int col = static_cast<int>(i % static_cast<std::size_t>(m_.width)), row = static_cast<int>(i / static_cast<std::size_t>(m_.width));
        Placement p;
        p.cell = thingAt(i).name->entry.cell;
        p.kind = thingAt(i).name->entry.kind;
        p.x = col;
        p.y = m_.height - 1 - row;
        return p;
    }

    /// Checks a thing's properties (types, names, ranges) into the placement it becomes.
    void checkProperties(const Thing& t, Placement p) {
        for (const Property* prop : t.properties) {
            const std::optional<HeaderKeyType> want = objectPropertyType(p.cell, prop->name);
            if (want && !typeFits(*want, prop->type)) {
                r_.error(prop->valueAt, "property " + quoteToken(prop->name) + " of a " + t.name->name + " has type " + clipToken(typeName(prop->type)) +
                                            "; expected " + typeWanted(*want));
                continue;
            }
            if (auto problem = setObjectProperty(p, prop->name, prop->value))
                r_.error(problem->atKey ? prop->nameAt : prop->valueAt, problem->message);
        }
        placed_.push_back(p);
    }

    void headerProperties() {
        for (const Property& prop : m_.properties) {
            const std::optional<HeaderKeyType> want = headerKeyType(prop.name);
            if (want && !typeFits(*want, prop.type)) {
                r_.error(prop.valueAt, "map property " + quoteToken(prop.name) + " has type " + clipToken(typeName(prop.type)) + "; expected " +
                                           typeWanted(*want) + " (change its type in Map > Map Properties)");
                continue;
            }
            if (auto problem = setHeaderKey(header_, prop.name, prop.value)) {
                r_.error(problem->atKey ? prop.nameAt : prop.valueAt, "map property: " + problem->message);
                continue;
            }
            // Where a brain path stands, so that a path refused when the level is played is reported there.
            for (int k = 0; k < kMonsterKindCount; ++k)
                if (prop.name == "brain." + std::string(monsterKindName(static_cast<MonsterKind>(k))))
                    header_.brainPos[static_cast<std::size_t>(k)] = r_.position(prop.valueAt);
        }
    }

    Level buildLevel() {
        Level level = std::move(header_);
        level.file = path_;
        level.width = m_.width;
        level.height = m_.height;
        level.tiles.assign(cells_, Tile::Floor);
        for (std::size_t i = 0; i < cells_; ++i) {
            const int col = static_cast<int>(i % static_cast<std::size_t>(m_.width)), row = static_cast<int>(i / static_cast<std::size_t>(m_.width));
            const std::size_t at = static_cast<std::size_t>(m_.height - 1 - row) * static_cast<std::size_t>(m_.width) + static_cast<std::size_t>(col);
            const Cell c = terrain_[i] ? terrain_[i]->entry.cell : Cell::Floor;
            level.tiles[at] = c == Cell::Wall ? Tile::Wall : c == Cell::Door ? Tile::Door : c == Cell::Exit ? Tile::Exit : Tile::Floor;
        }
        // placed_ is in cell order (rows north to south, columns west to east): .lvl file order, which
        // is also the players' order of the hero starts.
        bool first = true;
        for (const Placement& p : placed_) {
            if (p.cell == Cell::HeroStart) {
                if (first) {
                    level.heroX = p.x;
                    level.heroY = p.y;
                } else {
                    level.moreHeroStarts.push_back({p.x, p.y});
                }
                first = false;
            } else {
                level.placements.push_back(p);
            }
        }
        level.dependencies = deps_;
        exitWarnings(level);
        return level;
    }

    void exitWarnings(const Level& level) {
        bool any = false;
        for (const auto& [cell, at] : exits_) any = any || terrain_[cell]->entry.cell == Cell::Exit;
        if (!any) r_.warning(m_.at, "no exit tile in the map: the level can only end by death or time limit");
        if (checks_ == LevelChecks::Design) designWarnings(level);
    }

    // The design warnings (LevelChecks::Design) at what each is about: the thing's tile or object, the
    // exit's tile (its topmost layer), or for the level as a whole the health_drain property (else the map).
    void designWarnings(const Level& level) {
        for (const LevelFinding& f : designFindings(level)) {
            Where at = m_.at;
            if (f.x >= 0) {
                const std::size_t i = static_cast<std::size_t>(level.height - 1 - f.y) * static_cast<std::size_t>(m_.width) +
                                      static_cast<std::size_t>(f.x);
                if (thingAt(i).name) at = thingAt(i).at;
                for (const auto& [cell, where] : exits_)
                    if (cell == i && f.kind == LevelFinding::Kind::UnreachableExit) at = where;
            } else if (f.kind == LevelFinding::Kind::Starvation) {
                for (const char* key : {"hero_health", "health_drain"})  // the later one wins
                    for (const Property& p : m_.properties)
                        if (p.name == key) at = p.valueAt;
            }
            r_.warning(at, f.message);
        }
    }

    Reading& r_;
    Map& m_;
    std::string path_;
    // Things by cell, row-major from the top-left: most cells hold none, so a cell keeps an index into
    // thingList_ (+1; 0 = none), 4 bytes, rather than a Thing (80).
    const Thing& thingAt(std::size_t i) const {
        static const Thing none;
        return thingIndex_[i] ? thingList_[thingIndex_[i] - 1] : none;
    }
    std::size_t cells_ = 0;
    std::vector<std::uint32_t> thingIndex_;
    std::vector<Thing> thingList_;
    std::vector<const LegendName*> terrain_;    // per cell; nullptr = nothing painted (floor)
    std::vector<std::uint32_t> gids_;           // the layer being painted (every base64 layer reuses it)
    std::vector<DataError> dataErrors_;         // tile data that does not decode, or past the cap
    std::unordered_map<std::uint32_t, Resolved> resolved_;  // gids that resolved to a legend name
    std::vector<std::pair<std::size_t, Where>> exits_;
    std::vector<Placement> placed_;          // every thing as a placement, in cell order
    Level header_;                              // map properties land here
    std::vector<std::string> deps_;
    std::set<std::pair<const Tileset*, int>> reported_;
    std::set<std::tuple<int, std::size_t, std::string>> reportedClass_;
    int heroes_ = 0, heroCol_ = 0, heroRow_ = 0;
    LevelChecks checks_;
};

}  // namespace

LevelParse readTiledLevel(std::string_view bytes, std::string_view path, bool json, LevelChecks checks) {
    Reading reading;
    reading.addDocument(std::string(path), std::string(bytes), json);
    Map map;
    const bool ok = json ? readJsonMap(reading, 0, map) : readTmxMap(reading, 0, map);
    if (!ok || reading.failed()) {
        if (ok) {  // the readers' errors, and the tile data's, as when the readers decoded it
            std::vector<DataError> errors;
            if (const std::optional<DataError> cap = pastDecodeCap(map)) errors.push_back(*cap);
            else {
                std::vector<std::uint32_t> gids;
                dataErrors(map.layers, 0, gids, errors);
            }
            for (const auto& [at, message] : errors) reading.error(at, message);
        }
        LevelParse out;
        out.diagnostics = reading.takeDiagnostics();
        return out;
    }
    return Builder(reading, map, path, checks).run();
}

}  // namespace deixis::game::tiled
