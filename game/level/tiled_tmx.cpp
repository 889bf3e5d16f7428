// The TMX/TSX reader (pugixml): Tiled's XML maps and tilesets into the shared form, every value with its byte offset.
#include <pugixml.hpp>

#include <charconv>
#include <cstring>

#include "level/level_schema.hpp"
#include "level/tiled_map.hpp"

namespace deixis::game::tiled {

namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

class TmxReader {
public:
    TmxReader(Reading& reading, int doc) : r_(reading), doc_(doc), text_(reading.document(doc).text) {}

    /// Parses the XML; false (with a positioned error) when it is not well-formed.
    bool load() {
        const pugi::xml_parse_result res = xml_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
        if (!res) {
            r_.error(Where{doc_, static_cast<std::size_t>(res.offset), {}},
                     std::string("XML syntax error: ") + res.description());
            return false;
        }
        return true;
    }

    bool map(Map& m) {
        const pugi::xml_node root = xml_.document_element();
        if (std::strcmp(root.name(), "map") != 0) {
            r_.error(at(root), "expected a <map> element (a Tiled .tmx map), found <" + clipToken(root.name()) + ">");
            return false;
        }
        m.at = at(root);
        if (root.attribute("orientation")) {
            m.orientation = root.attribute("orientation").value();
            m.orientationAt = attrAt(root, "orientation");
        }
        m.infinite = root.attribute("infinite").as_int(0) != 0;
        m.infiniteAt = attrAt(root, "infinite");
        bool ok = intAttr(root, "width", m.width);
        ok = intAttr(root, "height", m.height) && ok;
        ok = intAttr(root, "tilewidth", m.tileWidth) && ok;
        ok = intAttr(root, "tileheight", m.tileHeight) && ok;
        for (pugi::xml_node child : root.children()) {
            const std::string_view name = child.name();
            if (name == "properties") m.properties = properties(root);
            if (name == "tileset") {
                Tileset t;
                t.at = child.attribute("source") ? attrAt(child, "source") : at(child);
                t.doc = doc_;
                int first = 0;
                ok = intAttr(child, "firstgid", first) && ok;
                t.firstGid = static_cast<std::uint32_t>(std::max(first, 0));
                t.source = child.attribute("source").value();
                if (t.source.empty()) ok = tileset(child, t) && ok;
                m.tilesets.push_back(std::move(t));
            }
        }
        layers(root, m);
        return ok;
    }

    bool tilesetDocument(Tileset& t) {
        const pugi::xml_node root = xml_.document_element();
        if (std::strcmp(root.name(), "tileset") != 0) {
            r_.error(at(root), "expected a <tileset> element (a Tiled .tsx tileset), found <" + clipToken(root.name()) + ">");
            return false;
        }
        t.doc = doc_;
        return tileset(root, t);
    }

private:
    Where at(pugi::xml_node n) const {
        const std::ptrdiff_t off = n.offset_debug();
        return Where{doc_, off < 0 ? kNoOffset : static_cast<std::size_t>(off), {}};
    }

    /// Offset of attribute `name`'s value inside the start tag of `n` (pugixml keeps no attribute
    /// offsets, so the tag is scanned); the element's offset when the attribute is absent.
    Where attrAt(pugi::xml_node n, const char* name) const {
        Where w = at(n);
        if (w.offset == kNoOffset) return w;
        std::size_t p = w.offset;
        while (p < text_.size() && !isSpace(text_[p]) && text_[p] != '>' && text_[p] != '/') ++p;
        while (p < text_.size()) {
            while (p < text_.size() && isSpace(text_[p])) ++p;
            if (p >= text_.size() || text_[p] == '>' || text_[p] == '/') break;
            const std::size_t nameStart = p;
            while (p < text_.size() && !isSpace(text_[p]) && text_[p] != '=' && text_[p] != '>') ++p;
            const std::string_view attr(text_.data() + nameStart, p - nameStart);
            while (p < text_.size() && (isSpace(text_[p]) || text_[p] == '=')) ++p;
            if (p >= text_.size() || (text_[p] != '"' && text_[p] != '\'')) break;
            const char quote = text_[p++];
            if (attr == name) return Where{doc_, p, {}};
            while (p < text_.size() && text_[p] != quote) ++p;
            ++p;
        }
        return w;
    }

    /// A required integer attribute; a positioned error when missing or not an integer.
    bool intAttr(pugi::xml_node n, const char* name, int& out) {
        const pugi::xml_attribute a = n.attribute(name);
        if (!a) {
            r_.error(at(n), std::string("<") + n.name() + "> has no '" + name + "' attribute");
            return false;
        }
        const std::string_view v = a.value();
        auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
        if (ec != std::errc() || ptr != v.data() + v.size()) {
            r_.error(attrAt(n, name), std::string("bad ") + name + " " + quoteToken(v) + ": expected an integer");
            return false;
        }
        return true;
    }

    double numberAttr(pugi::xml_node n, const char* name) { return n.attribute(name).as_double(0.0); }

    std::vector<Property> properties(pugi::xml_node owner) {
        std::vector<Property> out;
        for (pugi::xml_node p : owner.child("properties").children("property")) {
            Property prop;
            prop.name = p.attribute("name").value();
            prop.type = p.attribute("type").value();
            prop.nameAt = attrAt(p, "name");
            if (pugi::xml_attribute v = p.attribute("value")) {
                prop.value = v.value();
                prop.valueAt = attrAt(p, "value");
            } else {
                prop.value = p.text().get();  // multi-line strings are written as element text
                prop.valueAt = at(p);
            }
            out.push_back(std::move(prop));
        }
        return out;
    }

    std::string classOf(pugi::xml_node n, Where& where) {
        // Tiled 1.9 renamed `type` to `class`; either may be present.
        for (const char* attr : {"class", "type"})
            if (const char* v = n.attribute(attr).value(); *v) {
                where = attrAt(n, attr);
                return v;
            }
        where = at(n);
        return {};
    }

    bool tileset(pugi::xml_node n, Tileset& t) {
        t.name = n.attribute("name").value();
        t.tileCount = n.attribute("tilecount").as_int(0);
        if (pugi::xml_node image = n.child("image")) t.images.emplace_back(image.attribute("source").value(), attrAt(image, "source"));
        for (pugi::xml_node tile : n.children("tile")) {
            TileData d;
            d.at = at(tile);
            if (!intAttr(tile, "id", d.id)) return false;
            d.cls = classOf(tile, d.clsAt);
            d.properties = properties(tile);
            if (pugi::xml_node image = tile.child("image"))
                t.images.emplace_back(image.attribute("source").value(), attrAt(image, "source"));
            t.tiles.push_back(std::move(d));
        }
        return true;
    }

    /// Tile and object layers in document order, group layers flattened.
    void layers(pugi::xml_node parent, Map& m, int depth = 0) {
        for (pugi::xml_node child : parent.children()) {
            const std::string_view name = child.name();
            if (name == "layer") m.layers.push_back(tileLayer(child));
            if (name == "objectgroup") m.layers.push_back(objectLayer(child));
            if (name == "group" && depth >= kMaxGroupDepth)
                r_.error(at(child), "group layers nested deeper than " + std::to_string(kMaxGroupDepth));
            else if (name == "group")
                layers(child, m, depth + 1);
        }
    }

    Layer tileLayer(pugi::xml_node n) {
        Layer l;
        l.name = n.attribute("name").value();
        l.at = at(n);
        if (!intAttr(n, "width", l.width) || !intAttr(n, "height", l.height)) return l;
        if (!sideOk(l.width, l.height)) {
            r_.error(l.at, "tile layer " + quoteToken(l.name) + " is " + std::to_string(l.width) + " x " + std::to_string(l.height) +
                               " tiles; expected 1.." + std::to_string(kMaxMapSide) + " on each side");
            return l;
        }
        const pugi::xml_node data = n.child("data");
        l.dataAt = at(data ? data : n);
        if (!data) {
            r_.error(l.at, "tile layer " + quoteToken(l.name) + " has no <data>");
            return l;
        }
        if (data.child("chunk")) {
            r_.error(at(data.child("chunk")), "tile layer " + quoteToken(l.name) + " is stored in chunks (an infinite map); "
                                              "untick Map > Map Properties > Infinite in Tiled");
            return l;
        }
        const std::string_view encoding = data.attribute("encoding").value();
        if (encoding == "csv") {
            csv(data, l);
        } else if (encoding == "base64") {
            // Decoded by the builder, one layer at a time (a 4096 x 4096 layer is 64 MiB of tile numbers).
            l.deferred = true;
            l.encoded = data.text().get();
            l.compression = data.attribute("compression").value();
        } else if (encoding.empty()) {
            for (pugi::xml_node tile : data.children("tile")) {
                l.gids.push_back(static_cast<std::uint32_t>(tile.attribute("gid").as_ullong(0)));
                l.gidOffsets.push_back(at(tile).offset);
            }
        } else {
            r_.error(attrAt(data, "encoding"), "unknown tile data encoding " + quoteToken(encoding) + " (expected csv or base64)");
        }
        return l;
    }

    /// Offsets in the document of the bytes of a text node's value, read left to right. pugixml made
    /// CR LF and a lone CR one LF and decoded entities, so past any of those the value is shorter than
    /// the text it came from: the walk steps over the document's bytes beside the value's. After an
    /// entity (which CSV tile data has no use for) every offset is the text's start.
    class TextOffsets {
    public:
        TextOffsets(std::string_view doc, std::size_t start) : doc_(doc), start_(start), raw_(start) {}
        std::size_t at(std::size_t valueIndex) {
            if (start_ == kNoOffset) return kNoOffset;
            while (!lost_ && value_ < valueIndex) {
                if (raw_ >= doc_.size() || doc_[raw_] == '&') {
                    lost_ = true;
                    break;
                }
                raw_ += doc_[raw_] == '\r' && raw_ + 1 < doc_.size() && doc_[raw_ + 1] == '\n' ? 2 : 1;
                ++value_;
            }
            return lost_ ? start_ : raw_;
        }

    private:
        std::string_view doc_;
        std::size_t start_, raw_, value_ = 0;
        bool lost_ = false;
    };

    void csv(pugi::xml_node data, Layer& l) {
        const pugi::xml_node text = data.first_child();
        if (!text || text.type() != pugi::node_pcdata) return;
        const std::string_view s = text.value();
        TextOffsets where(text_, at(text).offset);
        std::size_t p = 0;
        while (p < s.size()) {
            while (p < s.size() && (isSpace(s[p]) || s[p] == ',')) ++p;
            if (p >= s.size()) break;
            std::uint64_t v = 0;
            auto [ptr, ec] = std::from_chars(s.data() + p, s.data() + s.size(), v);
            const std::size_t end = static_cast<std::size_t>(ptr - s.data());
            if (ec != std::errc() || v > 0xFFFFFFFFull || (end < s.size() && !isSpace(s[end]) && s[end] != ',')) {
                const std::size_t cell = l.gids.size();
                r_.error(Where{doc_, where.at(p), {}}, "tile layer " + quoteToken(l.name) + ": bad CSV tile data at tile " +
                                                           std::to_string(cell % static_cast<std::size_t>(l.width)) + "," +
                                                           std::to_string(cell / static_cast<std::size_t>(l.width)) +
                                                           " (expected comma-separated tile numbers)");
                l.gids.clear();
                l.gidOffsets.clear();
                return;
            }
            l.gids.push_back(static_cast<std::uint32_t>(v));
            l.gidOffsets.push_back(where.at(p));
            p = end;
        }
    }

    Layer objectLayer(pugi::xml_node n) {
        Layer l;
        l.objects = true;
        l.name = n.attribute("name").value();
        l.at = at(n);
        for (pugi::xml_node o : n.children("object")) {
            Object obj;
            obj.at = at(o);
            obj.id = o.attribute("id").as_int(0);
            obj.cls = classOf(o, obj.clsAt);
            obj.gid = static_cast<std::uint32_t>(o.attribute("gid").as_ullong(0));
            obj.gidAt = attrAt(o, "gid");
            obj.x = numberAttr(o, "x");
            obj.y = numberAttr(o, "y");
            obj.width = numberAttr(o, "width");
            obj.height = numberAttr(o, "height");
            obj.point = static_cast<bool>(o.child("point"));
            for (const char* shape : {"polygon", "polyline", "text"})
                if (o.child(shape)) obj.unsupported = shape;
            if (o.attribute("template")) obj.unsupported = "template";
            obj.properties = properties(o);
            l.objectList.push_back(std::move(obj));
        }
        return l;
    }

    Reading& r_;
    int doc_;
    const std::string& text_;
    pugi::xml_document xml_;
};

}  // namespace

bool readTmxMap(Reading& reading, int doc, Map& map) {
    TmxReader reader(reading, doc);
    return reader.load() && reader.map(map);
}

bool readTsxTileset(Reading& reading, int doc, Tileset& tileset) {
    TmxReader reader(reading, doc);
    return reader.load() && reader.tilesetDocument(tileset);
}

}  // namespace deixis::game::tiled
