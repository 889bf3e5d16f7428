// Tiled writers: a Level as a TMX or JSON map on the shipped tileset, and that tileset's .tsx.
#include <nlohmann/json.hpp>

#include <charconv>
#include <filesystem>
#include <limits>

#include "level/brain_files.hpp"
#include "level/level_file.hpp"
#include "level/level_schema.hpp"

namespace deixis::game {

namespace {

constexpr int kTilePixels = 32;  // the shipped tileset's tile size, so maps open at the size it draws

/// The gid of a legend name in a map whose only tileset is the shipped one (firstgid 1).
std::uint32_t gidOf(Cell cell, MonsterKind kind) {
    return static_cast<std::uint32_t>(&legendNameOf(cell, kind) - legendNames().data()) + 1;
}

/// The map's cells as gids, rows north to south: terrain, and things (hero and the placements that
/// need no object of their own).
struct Cells {
    std::vector<std::uint32_t> terrain, things;
    std::vector<const Placement*> objects;  // placements with per-object properties
};

Cells cellsOf(const Level& level) {
    Cells c;
    const std::size_t n = static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height);
    c.terrain.assign(n, 0);
    c.things.assign(n, 0);
    auto at = [&](int x, int y) { return static_cast<std::size_t>(level.height - 1 - y) * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(x); };
    for (int y = 0; y < level.height; ++y)
        for (int x = 0; x < level.width; ++x) {
            const Tile t = level.tile(x, y);
            c.terrain[at(x, y)] = gidOf(t == Tile::Wall ? Cell::Wall : t == Tile::Door ? Cell::Door : t == Tile::Exit ? Cell::Exit : Cell::Floor,
                                        MonsterKind::Grunt);
        }
    c.things[at(level.heroX, level.heroY)] = gidOf(Cell::HeroStart, MonsterKind::Grunt);
    for (const auto& [x, y] : level.moreHeroStarts) c.things[at(x, y)] = gidOf(Cell::HeroStart, MonsterKind::Grunt);
    for (const Placement& p : level.placements) {
        if (!objectProperties(p).empty())
            c.objects.push_back(&p);
        else
            c.things[at(p.x, p.y)] = gidOf(p.cell, p.kind);
    }
    return c;
}

/// A map property: name, Tiled type ("" = string) and value text.
struct MapProperty {
    std::string name, type, value;
};

std::vector<MapProperty> mapProperties(const Level& level) {
    std::vector<MapProperty> out;
    for (const auto& [key, value] : headerValues(level)) {
        std::string type;
        switch (*headerKeyType(key)) {
            case HeaderKeyType::Name:
            case HeaderKeyType::Brain: break;  // strings: a `file` property would be rewritten relative to the map
            case HeaderKeyType::Seed:
                // Tiled's int properties are 32-bit; larger seeds go as strings (setHeaderKey reads both).
                type = level.params.seed <= static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()) ? "int" : "";
                break;
            case HeaderKeyType::Float: type = "float"; break;
            case HeaderKeyType::Int: type = "int"; break;
        }
        out.push_back({key, type, value});
    }
    return out;
}

std::string xmlEscape(std::string_view s) {
    std::string out;
    for (char c : s) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            // As character references: a reader turns a raw tab, CR or LF in an attribute into a space.
            case '\t': out += "&#9;"; break;
            case '\n': out += "&#10;"; break;
            case '\r': out += "&#13;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string csvRows(const std::vector<std::uint32_t>& gids, int width) {
    std::string out;
    for (std::size_t i = 0; i < gids.size(); ++i) {
        out += std::to_string(gids[i]);
        if (i + 1 < gids.size()) out += ',';
        if ((i + 1) % static_cast<std::size_t>(width) == 0) out += '\n';
    }
    return out;
}

std::string attr(const char* name, const std::string& value) { return std::string(" ") + name + "=\"" + xmlEscape(value) + "\""; }
std::string attr(const char* name, int value) { return attr(name, std::to_string(value)); }

std::string tmxProperty(const std::string& indent, const std::string& name, const std::string& type, const std::string& value) {
    return indent + "<property" + attr("name", name) + (type.empty() ? "" : attr("type", type)) + attr("value", value) + "/>\n";
}

/// Tile object of a placement: Tiled anchors tile objects at their bottom-left corner.
struct ObjectBox {
    int x, y;
};
ObjectBox objectBox(const Level& level, const Placement& p) { return {p.x * kTilePixels, (level.height - p.y) * kTilePixels}; }

/// Whether `s` is well-formed UTF-8 as JSON and XML parsers take it: no stray or missing continuation
/// bytes, no overlong forms, no surrogates, nothing above U+10FFFF.
bool wellFormedUtf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const auto b = static_cast<unsigned char>(s[i]);
        const std::size_t n = b < 0x80 ? 1 : b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
        if (n == 0 || s.size() - i < n) return false;
        std::uint32_t cp = n == 1 ? b : n == 2 ? (b & 0x1Fu) : n == 3 ? (b & 0x0Fu) : (b & 0x07u);
        for (std::size_t k = 1; k < n; ++k) {
            const auto c = static_cast<unsigned char>(s[i + k]);
            if ((c & 0xC0) != 0x80) return false;
            cp = cp << 6 | (c & 0x3Fu);
        }
        if ((n == 3 && (cp < 0x800 || (cp >= 0xD800 && cp <= 0xDFFF))) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF))) return false;
        i += n;
    }
    return true;
}

/// A JSON number from decimal text (so 2.2 prints as 2.2, not as the float's binary expansion).
double decimal(const std::string& text) {
    double v = 0;
    std::from_chars(text.data(), text.data() + text.size(), v);
    return v;
}

}  // namespace

std::vector<std::string> tiledMapLosses(const Level& level, LevelFormat format) {
    std::vector<std::string> losses;
    for (const auto& [key, value] : headerValues(level)) {
        if (!wellFormedUtf8(value)) {
            losses.push_back(key + " '" + value + "' is not UTF-8 text (a Tiled map is UTF-8)");
            continue;
        }
        if (format == LevelFormat::Tmx)
            for (const char c : value)
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
                    losses.push_back(key + " '" + value + "' holds a control character, which XML cannot carry");
                    break;
                }
    }
    return losses;
}

std::string writeTmx(const Level& level, std::string_view tilesetSource) {
    const Cells cells = cellsOf(level);
    const bool objects = !cells.objects.empty();
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<map version=\"1.8\" tiledversion=\"1.8.2\" orientation=\"orthogonal\" renderorder=\"right-down\"" +
           attr("width", level.width) + attr("height", level.height) + attr("tilewidth", kTilePixels) +
           attr("tileheight", kTilePixels) + " infinite=\"0\"" + attr("nextlayerid", objects ? 4 : 3) +
           attr("nextobjectid", static_cast<int>(cells.objects.size()) + 1) + ">\n";
    const std::vector<MapProperty> props = mapProperties(level);
    if (!props.empty()) {
        out += " <properties>\n";
        for (const MapProperty& p : props) out += tmxProperty("  ", p.name, p.type, p.value);
        out += " </properties>\n";
    }
    out += " <tileset firstgid=\"1\"" + attr("source", std::string(tilesetSource)) + "/>\n";
    int id = 1;
    for (const auto& [name, gids] : {std::pair{"terrain", &cells.terrain}, std::pair{"things", &cells.things}}) {
        out += " <layer" + attr("id", id++) + attr("name", name) + attr("width", level.width) + attr("height", level.height) + ">\n";
        out += "  <data encoding=\"csv\">\n" + csvRows(*gids, level.width) + "</data>\n </layer>\n";
    }
    if (objects) {
        out += " <objectgroup" + attr("id", id) + " name=\"objects\">\n";
        int objectId = 1;
        for (const Placement* p : cells.objects) {
            const ObjectBox box = objectBox(level, *p);
            out += "  <object" + attr("id", objectId++) + attr("gid", static_cast<int>(gidOf(p->cell, p->kind))) + attr("x", box.x) +
                   attr("y", box.y) + attr("width", kTilePixels) + attr("height", kTilePixels) + ">\n   <properties>\n";
            for (const auto& [name, value] : objectProperties(*p))
                out += tmxProperty("    ", name, *objectPropertyType(p->cell, name) == HeaderKeyType::Int ? "int" : "float", value);
            out += "   </properties>\n  </object>\n";
        }
        out += " </objectgroup>\n";
    }
    out += "</map>\n";
    return out;
}

std::string writeTmj(const Level& level, std::string_view tilesetSource) {
    using Json = nlohmann::ordered_json;
    const Cells cells = cellsOf(level);
    auto property = [](const std::string& name, const std::string& type, const std::string& value) {
        Json p;
        p["name"] = name;
        p["type"] = type.empty() ? "string" : type;
        if (type == "int") p["value"] = std::stoll(value);
        else if (type == "float") p["value"] = decimal(value);
        else p["value"] = value;
        return p;
    };
    auto tileLayer = [&](int id, const char* name, const std::vector<std::uint32_t>& gids) {
        return Json{{"data", gids}, {"height", level.height}, {"id", id}, {"name", name}, {"opacity", 1},
                    {"type", "tilelayer"}, {"visible", true}, {"width", level.width}, {"x", 0}, {"y", 0}};
    };
    Json layers = Json::array({tileLayer(1, "terrain", cells.terrain), tileLayer(2, "things", cells.things)});
    if (!cells.objects.empty()) {
        Json objects = Json::array();
        int objectId = 1;
        for (const Placement* p : cells.objects) {
            const ObjectBox box = objectBox(level, *p);
            Json props = Json::array();
            for (const auto& [name, value] : objectProperties(*p))
                props.push_back(property(name, *objectPropertyType(p->cell, name) == HeaderKeyType::Int ? "int" : "float", value));
            objects.push_back(Json{{"gid", gidOf(p->cell, p->kind)}, {"height", kTilePixels}, {"id", objectId++}, {"name", ""},
                                   {"properties", props}, {"rotation", 0}, {"type", ""}, {"visible", true},
                                   {"width", kTilePixels}, {"x", box.x}, {"y", box.y}});
        }
        layers.push_back(Json{{"draworder", "topdown"}, {"id", 3}, {"name", "objects"}, {"objects", objects}, {"opacity", 1},
                              {"type", "objectgroup"}, {"visible", true}, {"x", 0}, {"y", 0}});
    }
    Json props = Json::array();
    for (const MapProperty& p : mapProperties(level)) props.push_back(property(p.name, p.type, p.value));
    Json map{{"compressionlevel", -1}, {"height", level.height}, {"infinite", false}, {"layers", layers},
             {"nextlayerid", static_cast<int>(layers.size()) + 1}, {"nextobjectid", static_cast<int>(cells.objects.size()) + 1},
             {"orientation", "orthogonal"}};
    if (!props.empty()) map["properties"] = props;
    map["renderorder"] = "right-down";
    map["tiledversion"] = "1.8.2";
    map["tileheight"] = kTilePixels;
    map["tilesets"] = Json::array({Json{{"firstgid", 1}, {"source", std::string(tilesetSource)}}});
    map["tilewidth"] = kTilePixels;
    map["type"] = "map";
    map["version"] = "1.8";
    map["width"] = level.width;
    // Text that is not UTF-8 (tiledMapLosses names it) becomes U+FFFD rather than an exception.
    return map.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

int tilesetRows(int columns) {
    const int n = static_cast<int>(legendNames().size());
    return (n + columns - 1) / columns;
}

std::string writeTsx(std::string_view imageSource, int tileSize, int columns) {
    const int count = static_cast<int>(legendNames().size());
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<tileset version=\"1.8\" tiledversion=\"1.8.2\" name=\"deixis\"" + attr("tilewidth", tileSize) +
           attr("tileheight", tileSize) + attr("tilecount", count) + attr("columns", columns) + ">\n";
    out += " <image" + attr("source", std::string(imageSource)) + attr("width", columns * tileSize) +
           attr("height", tilesetRows(columns) * tileSize) + "/>\n";
    // Tiled 1.8 names a tile's class `type`; 1.9 and later read that too.
    for (int i = 0; i < count; ++i) out += " <tile" + attr("id", i) + attr("type", legendNames()[static_cast<std::size_t>(i)].name) + "/>\n";
    out += "</tileset>\n";
    return out;
}

std::string shippedTilesetPath() {
    return (std::filesystem::path(repoRoot()) / "assets" / "tiled" / "deixis.tsx").string();
}

}  // namespace deixis::game
