// The Tiled JSON reader (nlohmann-json): .tmj/.json maps and .tsj tilesets into the shared form, each value with its JSON path.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "level/level_schema.hpp"
#include "level/tiled_map.hpp"

namespace deixis::game::tiled {

namespace {

using Json = nlohmann::json;

std::string join(const std::string& path, std::string_view key) { return path.empty() ? std::string(key) : path + "." + std::string(key); }
std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

/// A JSON number as text that reads back to the same value: integers as integers, others as the
/// shortest decimal (so 2.2 stays "2.2" and parses to the same float as the .lvl text "2.2").
std::string numberText(const Json& v) {
    if (v.is_number_unsigned()) return std::to_string(v.get<std::uint64_t>());
    if (v.is_number_integer()) return std::to_string(v.get<std::int64_t>());
    char buf[64];
    auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v.get<double>());
    return ec == std::errc() ? std::string(buf, ptr) : std::string("nan");
}

/// A SAX pass that keeps nlohmann's first error and where it is, and builds nothing.
struct ErrorFinder final : nlohmann::json_sax<Json> {
    std::size_t offset = 0;
    std::string message = "JSON syntax error";
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override { return true; }
    bool key(string_t&) override { return true; }
    bool end_object() override { return true; }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) override {
        // `position` is the byte count read so far (after any byte-order mark). A number too large
        // for a double (out_of_range 406) is placed at its first byte (`token` is its text); a syntax
        // error at the last byte read, as nlohmann's own line and column are, and its text
        // "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..." loses
        // everything up to that position.
        if (e.id == 406) {
            offset = position >= token.size() ? position - token.size() : 0;
            message = "JSON number out of range: " + token + " is beyond a double";
            return false;
        }
        offset = position > 0 ? position - 1 : 0;
        message = e.what();
        // A string that runs into a line end: said so, without quoting the line (CR or LF: the same message).
        if (message.find("control character U+000A (LF)") != std::string::npos ||
            message.find("control character U+000D (CR)") != std::string::npos) {
            message = "JSON syntax error: a string runs past the end of its line (close it with \" on the line it starts)";
            return false;
        }
        if (const std::size_t column = message.find("column"); column != std::string::npos)
            if (const std::size_t colon = message.find(": ", column); colon != std::string::npos) message = message.substr(colon + 2);
        // The excerpt nlohmann quotes ("last read: '2,<U+000D><U+000A>y'") shows a line end as the bytes
        // it read: CR LF, or the CR alone when it stopped there. Shown as one LF, the message is the same
        // whichever line ends the file has.
        for (std::size_t at; (at = message.find("<U+000D><U+000A>")) != std::string::npos;) message.erase(at, 8);
        for (std::size_t at; (at = message.find("<U+000D>")) != std::string::npos;) message.replace(at, 8, "<U+000A>");
        message = "JSON syntax error: " + message;
        return false;
    }
};

class JsonReader {
public:
    JsonReader(Reading& reading, int doc) : r_(reading), doc_(doc) {}

    bool load() {
        // Without exceptions: nlohmann reports a syntax error as parse_error but a number too large
        // for a double (`1e400`) as out_of_range, and an exception that escapes is an abort. On a
        // failure a second pass finds where, as every reader of this project says it.
        // A byte-order mark is cut off here rather than left to nlohmann, which would quote it in
        // excerpts and read a file starting with half of one as a broken mark rather than a bad value.
        const std::string& text = r_.document(doc_).text;
        const std::string_view body = ai::withoutByteOrderMark(text);
        const std::size_t bom = text.size() - body.size();
        json_ = Json::parse(body.begin(), body.end(), nullptr, false);
        if (json_.is_discarded()) {
            ErrorFinder finder;
            Json::sax_parse(body.begin(), body.end(), &finder);
            r_.error(Where{doc_, bom + std::min(finder.offset, body.size()), {}}, finder.message);
            return false;
        }
        if (!json_.is_object()) {
            r_.error(where(""), "expected a JSON object (a Tiled map or tileset)");
            return false;
        }
        return true;
    }

    bool map(Map& m) {
        m.at = where("");
        if (const Json* t = member(json_, "", "type", Json::value_t::string); t && t->get<std::string>() != "map") {
            r_.error(where("type"), "expected \"type\": \"map\" (a Tiled map), found " + quoteToken(t->get<std::string>()));
            return false;
        }
        if (const Json* o = member(json_, "", "orientation", Json::value_t::string)) m.orientation = o->get<std::string>();
        m.orientationAt = where("orientation");
        if (const Json* i = member(json_, "", "infinite", Json::value_t::boolean)) m.infinite = i->get<bool>();
        m.infiniteAt = where("infinite");
        bool ok = integer(json_, "", "width", m.width, true);
        ok = integer(json_, "", "height", m.height, true) && ok;
        ok = integer(json_, "", "tilewidth", m.tileWidth, true) && ok;
        ok = integer(json_, "", "tileheight", m.tileHeight, true) && ok;
        m.properties = properties(json_, "");
        if (const Json* sets = member(json_, "", "tilesets", Json::value_t::array)) {
            for (std::size_t i = 0; i < sets->size(); ++i) {
                const std::string path = index("tilesets", i);
                const Json& s = (*sets)[i];
                if (!s.is_object()) {
                    r_.error(where(path), "expected a tileset object");
                    ok = false;
                    continue;
                }
                Tileset t;
                t.at = where(path);
                t.doc = doc_;
                int first = 0;
                ok = integer(s, path, "firstgid", first, true) && ok;
                t.firstGid = static_cast<std::uint32_t>(std::max(first, 0));
                if (const Json* src = member(s, path, "source", Json::value_t::string)) {
                    t.source = src->get<std::string>();
                    t.at = where(join(path, "source"));
                }
                if (t.source.empty()) tileset(s, path, t);
                m.tilesets.push_back(std::move(t));
            }
        }
        if (const Json* layers = member(json_, "", "layers", Json::value_t::array)) layerList(*layers, "layers", m);
        return ok && !r_.failed();
    }

    bool tilesetDocument(Tileset& t) {
        t.doc = doc_;
        tileset(json_, "", t);
        return !r_.failed();
    }

private:
    Where where(const std::string& path) const { return Where{doc_, kNoOffset, path}; }

    /// obj[key] when present with the expected type; a positioned error when present with another type.
    const Json* member(const Json& obj, const std::string& path, const char* key, Json::value_t type) {
        const auto it = obj.find(key);
        if (it == obj.end() || it->is_null()) return nullptr;
        const bool number = type == Json::value_t::number_float && it->is_number();
        if (it->type() != type && !number) {
            r_.error(where(join(path, key)), std::string("expected ") + Json(type).type_name() + " for \"" + key +
                                                 "\", found " + it->type_name());
            return nullptr;
        }
        return &*it;
    }

    bool integer(const Json& obj, const std::string& path, const char* key, int& out, bool required) {
        const auto it = obj.find(key);
        if (it == obj.end()) {
            if (required) r_.error(where(path), std::string("missing \"") + key + "\"");
            return !required;
        }
        // Unsigned first: one beyond INT64_MAX read as a signed number would wrap to a small negative one.
        const bool fits = it->is_number_unsigned() ? it->get<std::uint64_t>() <= 2147483647u
                          : it->is_number_integer() && it->get<std::int64_t>() >= -2147483647 && it->get<std::int64_t>() <= 2147483647;
        if (!fits) {
            r_.error(where(join(path, key)), std::string("expected an integer for \"") + key + "\"");
            return false;
        }
        out = static_cast<int>(it->get<std::int64_t>());
        return true;
    }

    double number(const Json& obj, const std::string& path, const char* key) {
        const Json* v = member(obj, path, key, Json::value_t::number_float);
        return v ? v->get<double>() : 0.0;
    }

    std::string classOf(const Json& obj, const std::string& path, Where& at) {
        for (const char* key : {"class", "type"})
            if (const Json* v = member(obj, path, key, Json::value_t::string); v && !v->get<std::string>().empty()) {
                at = where(join(path, key));
                return v->get<std::string>();
            }
        at = where(path);
        return {};
    }

    std::vector<Property> properties(const Json& owner, const std::string& ownerPath) {
        std::vector<Property> out;
        const Json* list = member(owner, ownerPath, "properties", Json::value_t::array);
        if (!list) return out;
        const std::string listPath = join(ownerPath, "properties");
        for (std::size_t i = 0; i < list->size(); ++i) {
            const std::string path = index(listPath, i);
            const Json& p = (*list)[i];
            if (!p.is_object()) {
                r_.error(where(path), "expected a property object {name, type, value}");
                continue;
            }
            Property prop;
            prop.nameAt = where(join(path, "name"));
            prop.valueAt = where(join(path, "value"));
            if (const Json* n = member(p, path, "name", Json::value_t::string)) prop.name = n->get<std::string>();
            if (const Json* t = member(p, path, "type", Json::value_t::string)) prop.type = t->get<std::string>();
            const auto v = p.find("value");
            if (v == p.end()) {
                prop.type = "missing";
            } else if (v->is_string()) {
                prop.value = v->get<std::string>();
                // A JSON string under a numeric type is a wrong type; the builder says so.
                if (prop.type == "int" || prop.type == "float" || prop.type == "bool") prop.type += " (given as a string)";
            } else if (v->is_number()) {
                prop.value = numberText(*v);
            } else if (v->is_boolean()) {
                prop.value = v->get<bool>() ? "true" : "false";
            } else {
                prop.type = std::string("JSON ") + v->type_name();
            }
            out.push_back(std::move(prop));
        }
        return out;
    }

    void tileset(const Json& s, const std::string& path, Tileset& t) {
        if (const Json* n = member(s, path, "name", Json::value_t::string)) t.name = n->get<std::string>();
        integer(s, path, "tilecount", t.tileCount, false);
        if (const Json* img = member(s, path, "image", Json::value_t::string)) t.images.emplace_back(img->get<std::string>(), where(join(path, "image")));
        const Json* tiles = member(s, path, "tiles", Json::value_t::array);
        if (!tiles) return;
        for (std::size_t i = 0; i < tiles->size(); ++i) {
            const std::string tp = index(join(path, "tiles"), i);
            const Json& tile = (*tiles)[i];
            if (!tile.is_object()) {
                r_.error(where(tp), "expected a tile object");
                continue;
            }
            TileData d;
            d.at = where(tp);
            if (!integer(tile, tp, "id", d.id, true)) continue;
            d.cls = classOf(tile, tp, d.clsAt);
            d.properties = properties(tile, tp);
            if (const Json* img = member(tile, tp, "image", Json::value_t::string)) t.images.emplace_back(img->get<std::string>(), where(join(tp, "image")));
            t.tiles.push_back(std::move(d));
        }
    }

    void layerList(const Json& layers, const std::string& listPath, Map& m, int depth = 0) {
        for (std::size_t i = 0; i < layers.size(); ++i) {
            const std::string path = index(listPath, i);
            const Json& l = layers[i];
            const Json* type = l.is_object() ? member(l, path, "type", Json::value_t::string) : nullptr;
            if (!type) {
                r_.error(where(path), "expected a layer object with a \"type\"");
                continue;
            }
            const std::string kind = type->get<std::string>();
            if (kind == "tilelayer") m.layers.push_back(tileLayer(l, path));
            if (kind == "objectgroup") m.layers.push_back(objectLayer(l, path));
            if (kind == "group" && depth >= kMaxGroupDepth)
                r_.error(where(path), "group layers nested deeper than " + std::to_string(kMaxGroupDepth));
            else if (kind == "group")
                if (const Json* sub = member(l, path, "layers", Json::value_t::array)) layerList(*sub, join(path, "layers"), m, depth + 1);
        }
    }

    Layer tileLayer(const Json& l, const std::string& path) {
        Layer layer;
        layer.at = where(path);
        if (const Json* n = member(l, path, "name", Json::value_t::string)) layer.name = n->get<std::string>();
        if (!integer(l, path, "width", layer.width, true) || !integer(l, path, "height", layer.height, true)) return layer;
        if (!sideOk(layer.width, layer.height)) {
            r_.error(layer.at, "tile layer " + quoteToken(layer.name) + " is " + std::to_string(layer.width) + " x " +
                                   std::to_string(layer.height) + " tiles; expected 1.." + std::to_string(kMaxMapSide) + " on each side");
            return layer;
        }
        if (l.contains("chunks")) {
            r_.error(where(join(path, "chunks")), "tile layer " + quoteToken(layer.name) + " is stored in chunks (an infinite map); "
                                                  "untick Map > Map Properties > Infinite in Tiled");
            return layer;
        }
        layer.dataAt = where(join(path, "data"));
        const auto data = l.find("data");
        if (data == l.end()) {
            r_.error(layer.at, "tile layer " + quoteToken(layer.name) + " has no \"data\"");
        } else if (data->is_array()) {
            layer.jsonArray = true;
            for (std::size_t i = 0; i < data->size(); ++i) {
                const Json& g = (*data)[i];
                if (!g.is_number_unsigned() || g.get<std::uint64_t>() > 0xFFFFFFFFull) {
                    const std::size_t w = static_cast<std::size_t>(layer.width);
                    r_.error(where(index(layer.dataAt.path, i)), "expected a tile number (a non-negative integer) at tile " +
                                                                     std::to_string(i % w) + "," + std::to_string(i / w) +
                                                                     " of layer " + quoteToken(layer.name));
                    layer.gids.clear();
                    return layer;
                }
                layer.gids.push_back(static_cast<std::uint32_t>(g.get<std::uint64_t>()));
            }
        } else if (data->is_string()) {
            std::string encoding, compression;
            if (const Json* e = member(l, path, "encoding", Json::value_t::string)) encoding = e->get<std::string>();
            if (const Json* c = member(l, path, "compression", Json::value_t::string)) compression = c->get<std::string>();
            if (encoding != "base64")
                r_.error(where(join(path, "encoding")), "tile data is a string but \"encoding\" is not \"base64\"");
            else {  // decoded by the builder, one layer at a time
                layer.deferred = true;
                layer.encoded = data->get<std::string>();
                layer.compression = compression;
            }
        } else {
            r_.error(layer.dataAt, "expected an array of tile numbers or a base64 string");
        }
        return layer;
    }

    Layer objectLayer(const Json& l, const std::string& path) {
        Layer layer;
        layer.objects = true;
        layer.at = where(path);
        if (const Json* n = member(l, path, "name", Json::value_t::string)) layer.name = n->get<std::string>();
        const Json* objects = member(l, path, "objects", Json::value_t::array);
        if (!objects) return layer;
        for (std::size_t i = 0; i < objects->size(); ++i) {
            const std::string op = index(join(path, "objects"), i);
            const Json& o = (*objects)[i];
            if (!o.is_object()) {
                r_.error(where(op), "expected an object");
                continue;
            }
            Object obj;
            obj.at = where(op);
            integer(o, op, "id", obj.id, false);
            obj.cls = classOf(o, op, obj.clsAt);
            obj.gidAt = where(join(op, "gid"));
            if (const auto g = o.find("gid"); g != o.end()) {
                if (g->is_number_unsigned() && g->get<std::uint64_t>() <= 0xFFFFFFFFull)
                    obj.gid = static_cast<std::uint32_t>(g->get<std::uint64_t>());
                else
                    r_.error(obj.gidAt, "expected a tile number (a non-negative integer) for \"gid\"");
            }
            obj.x = number(o, op, "x");
            obj.y = number(o, op, "y");
            obj.width = number(o, op, "width");
            obj.height = number(o, op, "height");
            if (const Json* p = member(o, op, "point", Json::value_t::boolean)) obj.point = p->get<bool>();
            for (const char* shape : {"polygon", "polyline", "text", "template"})
                if (o.contains(shape)) obj.unsupported = shape;
            obj.properties = properties(o, op);
            layer.objectList.push_back(std::move(obj));
        }
        return layer;
    }

    Reading& r_;
    int doc_;
    Json json_;
};

/// Skips one JSON value starting at p (after blanks); returns the offset just past it.
std::size_t skipValue(std::string_view t, std::size_t p);

std::size_t skipBlanks(std::string_view t, std::size_t p) {
    while (p < t.size() && (t[p] == ' ' || t[p] == '\n' || t[p] == '\r' || t[p] == '\t')) ++p;
    return p;
}

std::size_t skipString(std::string_view t, std::size_t p) {
    for (++p; p < t.size() && t[p] != '"'; ++p)
        if (t[p] == '\\') ++p;
    return p + 1;
}

std::size_t skipValue(std::string_view t, std::size_t p) {
    p = skipBlanks(t, p);
    if (p >= t.size()) return p;
    if (t[p] == '"') return skipString(t, p);
    if (t[p] == '{' || t[p] == '[') {
        int depth = 0;
        for (; p < t.size(); ++p) {
            if (t[p] == '"') p = skipString(t, p) - 1;
            else if (t[p] == '{' || t[p] == '[') ++depth;
            else if ((t[p] == '}' || t[p] == ']') && --depth == 0) return p + 1;
        }
        return p;
    }
    while (p < t.size() && t[p] != ',' && t[p] != '}' && t[p] != ']' && t[p] != ' ' && t[p] != '\n' && t[p] != '\r' && t[p] != '\t') ++p;
    return p;
}

}  // namespace

bool readJsonMap(Reading& reading, int doc, Map& map) {
    JsonReader reader(reading, doc);
    return reader.load() && reader.map(map);
}

bool readJsonTileset(Reading& reading, int doc, Tileset& tileset) {
    JsonReader reader(reading, doc);
    return reader.load() && reader.tilesetDocument(tileset);
}

std::size_t jsonPathOffset(std::string_view text, std::string_view path) {
    // Walks the text along the path (`key`, `.key`, `[n]` segments) without building a document:
    // only called to place a diagnostic, on text nlohmann has already accepted (which skips a
    // byte-order mark).
    std::size_t p = skipBlanks(text, text.size() - ai::withoutByteOrderMark(text).size());
    std::size_t s = 0;
    while (s < path.size()) {
        if (path[s] == '.') ++s;
        if (s < path.size() && path[s] == '[') {
            const std::size_t close = path.find(']', s);
            std::size_t n = 0;
            std::from_chars(path.data() + s + 1, path.data() + close, n);
            s = close + 1;
            if (p >= text.size() || text[p] != '[') return kNoOffset;
            p = skipBlanks(text, p + 1);
            for (std::size_t i = 0; i < n; ++i) {
                p = skipBlanks(text, skipValue(text, p));
                if (p >= text.size() || text[p] != ',') return kNoOffset;
                p = skipBlanks(text, p + 1);
            }
            continue;
        }
        std::size_t e = s;
        while (e < path.size() && path[e] != '.' && path[e] != '[') ++e;
        const std::string_view key = path.substr(s, e - s);
        s = e;
        if (p >= text.size() || text[p] != '{') return kNoOffset;
        p = skipBlanks(text, p + 1);
        while (true) {
            if (p >= text.size() || text[p] != '"') return kNoOffset;
            const std::size_t end = skipString(text, p);
            const bool match = text.substr(p + 1, end - p - 2) == key;
            p = skipBlanks(text, end);
            if (p >= text.size() || text[p] != ':') return kNoOffset;
            p = skipBlanks(text, p + 1);
            if (match) break;
            p = skipBlanks(text, skipValue(text, p));
            if (p >= text.size() || text[p] != ',') return kNoOffset;
            p = skipBlanks(text, p + 1);
        }
    }
    return p;
}

}  // namespace deixis::game::tiled
