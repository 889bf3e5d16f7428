// Frames and minds of a replay tick: built from a simulation in the seek runner, coded for the socket.
#include "scrub/scrub_frame.hpp"

#include <cstring>
#include <type_traits>

#include "npc/npc_why.hpp"
#include "sim/simulation.hpp"

namespace deixis::scrub {

namespace {

/// Appends plain values and strings; the reader below takes them back in the same order. Both ends are
/// the same binary on the same machine (a forked process), so raw host layout is the format.
struct Writer {
    std::vector<std::uint8_t>& out;
    // resize + memcpy rather than insert: GCC 12 warns falsely about insert into a just-cleared vector.
    void raw(const void* p, std::size_t n) {
        if (!n) return;
        const std::size_t at = out.size();
        out.resize(at + n);
        std::memcpy(out.data() + at, p, n);
    }
    template <typename T>
    void pod(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        raw(&v, sizeof v);
    }
    template <typename T>
    void pods(const T* data, std::size_t n) {
        pod(static_cast<std::uint32_t>(n));
        raw(data, n * sizeof(T));
    }
    void str(const std::string& s) { pods(s.data(), s.size()); }
    void head(MessageType type, std::uint32_t request) {
        out.clear();
        pod(type);
        pod(request);
    }
};

struct Reader {
    std::span<const std::uint8_t> in;
    std::size_t at = 0;
    bool ok = true;
    template <typename T>
    void pod(T& v) {
        if (!ok || in.size() - at < sizeof v) {
            ok = false;
            return;
        }
        std::memcpy(&v, in.data() + at, sizeof v);
        at += sizeof v;
    }
    template <typename T>
    void pods(std::vector<T>& v) {
        std::uint32_t n = 0;
        pod(n);
        if (!ok || (in.size() - at) / sizeof(T) < n) {
            ok = false;
            return;
        }
        v.resize(n);
        if (n) std::memcpy(v.data(), in.data() + at, n * sizeof(T));
        at += n * sizeof(T);
    }
    void str(std::string& s) {
        std::vector<char> chars;
        pods(chars);
        s.assign(chars.begin(), chars.end());
    }
    bool head(MessageType want) {
        MessageHead h;
        pod(h.type);
        pod(h.request);
        return ok && h.type == want;
    }
};

void writeHud(Writer& w, const render::Hud& hud) {
    w.str(hud.levelName);
    w.pod(hud.score), w.pod(hud.health), w.pod(hud.maxHealth), w.pod(hud.keys), w.pod(hud.tick);
    w.pod(hud.poweredTicks);
    w.pods(hud.players.data(), hud.players.size());
    w.str(hud.status);
}

void readHud(Reader& r, render::Hud& hud) {
    r.str(hud.levelName);
    r.pod(hud.score), r.pod(hud.health), r.pod(hud.maxHealth), r.pod(hud.keys), r.pod(hud.tick);
    r.pod(hud.poweredTicks);
    r.pods(hud.players);
    r.str(hud.status);
}

static_assert(std::is_trivially_copyable_v<render::HudPlayer>);
static_assert(std::is_trivially_copyable_v<audio::Cue>);
static_assert(std::is_trivially_copyable_v<render::OverlayOps::Line>);

}  // namespace

Frame makeFrame(const game::Simulation& sim) {
    Frame f;
    f.tick = sim.tickCount();
    f.hash = sim.lastHash();
    render::buildScene(sim.world(), f.scene);
    const game::World& world = sim.world();
    for (const game::EntityId id : world.monsters()) {
        if (!world.alive(id)) continue;
        const game::EntityView m = world.entity(id);
        f.monsters.push_back({id.index, m.position.x, m.position.y, m.radius});
    }
    render::collectNpcOverlay(sim, f.overlay);
    return f;
}

Mind makeMind(const game::Simulation& sim, std::uint32_t npc, const std::string& atom, bool whyNot,
              const std::string& relativeTo) {
    Mind m;
    m.tick = sim.tickCount();
    m.npc = npc;
    m.hash = sim.lastHash();
    game::WhyQuery q;
    q.atom = atom;
    q.whyNot = whyNot;
    q.relativeTo = relativeTo;
    const game::WhyAnswer a = game::explainMonster(sim.npcs(), sim.world(), npc, q);
    m.ok = a.ok;
    m.error = a.error;
    m.whyText = a.text;
    m.whyJson = a.json;
    if (a.ok) {
        m.inspector = sim.npcs().traceText(sim.world(), npc);
        m.memory = render::memoryLines(sim, npc);
    }
    return m;
}

void encodeFrame(std::uint32_t request, const Frame& f, std::vector<std::uint8_t>& out) {
    Writer w{out};
    w.head(MessageType::Frame, request);
    w.pod(f.tick), w.pod(f.hash);
    w.pod(f.scene.mapWidth), w.pod(f.scene.mapHeight), w.pod(f.scene.hasHero), w.pod(f.scene.hero);
    w.pods(f.scene.entities.data(), f.scene.entities.size());
    writeHud(w, f.scene.hud);
    w.pods(f.monsters.data(), f.monsters.size());
    w.pods(f.overlay.lines.data(), f.overlay.lines.size());
    w.pod(static_cast<std::uint32_t>(f.overlay.callouts.size()));
    for (const render::OverlayOps::Callout& c : f.overlay.callouts) {
        w.pod(c.centre), w.pod(c.radius), w.pod(c.colour);
        w.str(c.text);
    }
    w.pods(f.cues.data(), f.cues.size());
}

bool decodeFrame(std::span<const std::uint8_t> bytes, Frame& f) {
    Reader r{bytes};
    if (!r.head(MessageType::Frame)) return false;
    r.pod(f.tick), r.pod(f.hash);
    r.pod(f.scene.mapWidth), r.pod(f.scene.mapHeight), r.pod(f.scene.hasHero), r.pod(f.scene.hero);
    r.pods(f.scene.entities);
    readHud(r, f.scene.hud);
    r.pods(f.monsters);
    r.pods(f.overlay.lines);
    std::uint32_t callouts = 0;
    r.pod(callouts);
    f.overlay.callouts.clear();
    for (std::uint32_t i = 0; r.ok && i < callouts; ++i) {
        render::OverlayOps::Callout c;
        r.pod(c.centre), r.pod(c.radius), r.pod(c.colour);
        r.str(c.text);
        f.overlay.callouts.push_back(std::move(c));
    }
    r.pods(f.cues);
    return r.ok && r.at == bytes.size();
}

void encodeTiles(std::uint32_t request, const std::vector<render::Instance>& tiles, std::size_t first,
                 std::vector<std::uint8_t>& out) {
    Writer w{out};
    w.head(MessageType::Tiles, request);
    w.pod(static_cast<std::uint64_t>(tiles.size()));
    w.pod(static_cast<std::uint64_t>(first));
    const std::size_t n = std::min(kTilesPerChunk, tiles.size() - first);
    w.pods(tiles.data() + first, n);
}

bool decodeTiles(std::span<const std::uint8_t> bytes, std::size_t& total, std::size_t& first,
                 std::vector<render::Instance>& chunk) {
    Reader r{bytes};
    if (!r.head(MessageType::Tiles)) return false;
    std::uint64_t t = 0, f = 0;
    r.pod(t), r.pod(f);
    r.pods(chunk);
    total = t;
    first = f;
    return r.ok && r.at == bytes.size() && f + chunk.size() <= t;
}

void encodeMind(std::uint32_t request, const Mind& m, std::vector<std::uint8_t>& out) {
    Writer w{out};
    w.head(MessageType::Mind, request);
    w.pod(m.tick), w.pod(m.npc), w.pod(m.hash), w.pod(m.ok);
    w.str(m.error), w.str(m.inspector), w.str(m.whyText), w.str(m.whyJson);
    w.pods(m.memory.data(), m.memory.size());
}

bool decodeMind(std::span<const std::uint8_t> bytes, Mind& m) {
    Reader r{bytes};
    if (!r.head(MessageType::Mind)) return false;
    r.pod(m.tick), r.pod(m.npc), r.pod(m.hash), r.pod(m.ok);
    r.str(m.error), r.str(m.inspector), r.str(m.whyText), r.str(m.whyJson);
    r.pods(m.memory);
    return r.ok && r.at == bytes.size();
}

void encodeText(MessageType type, std::uint32_t request, const std::string& text, std::vector<std::uint8_t>& out) {
    Writer w{out};
    w.head(type, request);
    w.str(text);
}

bool decodeHead(std::span<const std::uint8_t> bytes, MessageHead& head) {
    Reader r{bytes};
    r.pod(head.type);
    r.pod(head.request);
    return r.ok;
}

bool decodeText(std::span<const std::uint8_t> bytes, std::string& text) {
    Reader r{bytes};
    MessageHead h;
    r.pod(h.type), r.pod(h.request);
    r.str(text);
    return r.ok && r.at == bytes.size();
}

}  // namespace deixis::scrub
