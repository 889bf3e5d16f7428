// Text and JSON dumps of one NPC's role-passing state, hand-written with the standard library only.
#include "deixis/ai/introspect.hpp"

#include <algorithm>
#include <cmath>
#include <bit>
#include <cstdio>

namespace deixis::ai {

namespace {

// Appends pieces one by one: `"literal" + std::string` trips a false GCC 12 -Wrestrict warning.
template <typename... Parts>
void add(std::string& out, const Parts&... parts) {
    (out.append(std::string_view(parts)), ...);
}

std::string indexed(const std::vector<std::string>& names, int i, char prefix) {
    if (i >= 0 && static_cast<std::size_t>(i) < names.size() && !names[static_cast<std::size_t>(i)].empty())
        return names[static_cast<std::size_t>(i)];
    std::string s(1, prefix);
    s += std::to_string(i);
    return s;
}

std::string resourceName(const NpcView& v, const NameTable& names, int r) {
    if (static_cast<std::size_t>(r) < names.resources.size() && !names.resources[static_cast<std::size_t>(r)].empty())
        return names.resources[static_cast<std::size_t>(r)];
    if (v.arbiter != nullptr && r < v.arbiter->resources() && !v.arbiter->resource(r).name.empty())
        return v.arbiter->resource(r).name;
    return indexed({}, r, 'r');
}

// Text: short and stable (%g). JSON: %.9g round-trips every float; non-finite values become null.
std::string textFloat(float f) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", static_cast<double>(f));
    return buf;
}

void appendJsonFloat(std::string& out, float f) {
    if (!std::isfinite(f)) {
        out += "null";
        return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
    out += buf;
}

void appendJsonHandle(std::string& out, Handle h) {
    constexpr Handle kExactDouble = Handle{1} << 53;  // JSON readers parse numbers as doubles
    if (h <= kExactDouble) {
        out += std::to_string(h);
    } else {
        out += '"';
        out += std::to_string(h);
        out += '"';
    }
}

struct ActiveBehavior {
    int behavior = -1;
    BehaviorChoice choice;
};

// Active behaviors, strongest first (ties: lower behavior index): the first one is the "chosen" behavior.
std::vector<ActiveBehavior> activeBehaviors(const NpcView& v) {
    std::vector<ActiveBehavior> out;
    if (v.goals == nullptr || v.scratch == nullptr) return out;
    const Tick* lastUsed = nullptr;
    if (v.memory != nullptr && v.memory->slots() == v.goals->slots() && v.npc >= 0 && v.npc < v.memory->npcs())
        lastUsed = v.memory->lastUsedRow(v.npc);
    for (int b = 0; b < v.goals->behaviorCount(); ++b) {
        const BehaviorChoice c = v.goals->best(*v.scratch, b, lastUsed);
        if (c.active()) out.push_back({b, c});
    }
    std::stable_sort(out.begin(), out.end(), [](const ActiveBehavior& a, const ActiveBehavior& b) {
        return std::fabs(a.choice.strength) > std::fabs(b.choice.strength);
    });
    return out;
}

bool memoryOk(const NpcView& v) { return v.memory != nullptr && v.npc >= 0 && v.npc < v.memory->npcs(); }
bool functionsOk(const NpcView& v) {
    return v.functions != nullptr && v.npc >= 0 && v.npc < v.functions->npcs() &&
           (v.memory == nullptr || v.functions->slots() == v.memory->slots());
}

bool anyNonzero(std::span<const float> s) {
    return std::any_of(s.begin(), s.end(), [](float f) { return f != 0.0f; });
}

}  // namespace

void appendJsonString(std::string& out, std::string_view text) {
    static constexpr char kHex[] = "0123456789abcdef";
    out += '"';
    for (const char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\b': out += "\\b"; break;
            case '\f': out += "\\f"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20 || c == 0x7f) {
                    out += "\\u00";
                    out += kHex[c >> 4];
                    out += kHex[c & 0xf];
                } else {
                    out += ch;
                }
        }
    }
    out += '"';
}

std::string dumpText(const NpcView& v, const NameTable& names) {
    std::string out;
    add(out, "npc ", std::to_string(v.npc), " tick ", std::to_string(v.tick), "\n");

    if (memoryOk(v)) {
        const WorkingMemoryPool& wm = *v.memory;
        add(out, "memory (", std::to_string(wm.slots()), " slots):\n");
        for (int s = 0; s < wm.slots(); ++s) {
            add(out, "  slot ", std::to_string(s), ": ");
            if (wm.handle(v.npc, s) == 0) {
                out += "empty\n";
                continue;
            }
            add(out, "handle ", std::to_string(wm.handle(v.npc, s)), " last_used ", std::to_string(wm.lastUsed(v.npc, s)));
            if ((wm.pinned(v.npc) >> s) & 1u) out += " pinned";
            add(out, " interest ", textFloat(wm.interest(v.npc, s)), " valence ", textFloat(wm.valence(v.npc, s)));
            if (functionsOk(v))
                for (int f = 0; f < v.functions->count(); ++f)
                    add(out, " ", indexed(names.functions, f, 'f'), "=", textFloat(v.functions->get(v.npc, f, s)));
            out += "\n";
        }
    }

    if (!v.masks.empty()) {
        out += "predicates:\n";
        for (std::size_t p = 0; p < v.masks.size(); ++p) {
            SlotMask m = v.masks[p];
            if (m == 0) continue;
            add(out, "  ", indexed(names.predicates, static_cast<int>(p), 'p'), ":");
            for (; m != 0; m &= m - 1) add(out, " ", std::to_string(std::countr_zero(m)));
            out += "\n";
        }
    }

    if (v.goals != nullptr && v.scratch != nullptr) {
        out += "goals:\n";
        for (int n = 0; n < v.goals->nodeCount(); ++n) {
            const int p = v.goals->nodePredicate(n);
            const std::span<const float> s = v.goals->strength(*v.scratch, p);
            if (!anyNonzero(s)) continue;
            add(out, "  ", indexed(names.predicates, p, 'p'), ": [");
            for (std::size_t i = 0; i < s.size(); ++i) add(out, (i ? " " : ""), textFloat(s[i]));
            out += "]\n";
        }
        out += "behaviors:\n";
        const std::vector<ActiveBehavior> active = activeBehaviors(v);
        for (std::size_t k = 0; k < active.size(); ++k) {
            const ActiveBehavior& a = active[k];
            add(out, "  ", indexed(names.behaviors, a.behavior, 'b'), " -> slot ", std::to_string(a.choice.slot), " strength ", textFloat(a.choice.strength), (k == 0 ? " (chosen)" : ""), "\n");
        }
        if (active.empty()) out += "  (none active)\n";
    }

    if (!v.grants.empty()) {
        out += "resources:\n";
        for (std::size_t r = 0; r < v.grants.size(); ++r) {
            const ResourceGrant& g = v.grants[r];
            add(out, "  ", resourceName(v, names, static_cast<int>(r)), ": ");
            if (g.behavior < 0) {
                out += "idle\n";
                continue;
            }
            add(out, indexed(names.behaviors, g.behavior, 'b'), " slot ", std::to_string(g.slot), " priority ", textFloat(g.priority), "\n");
        }
    }
    return out;
}

namespace {

void jsonSlots(std::string& out, const NpcView& v, const NameTable& names) {
    const WorkingMemoryPool& wm = *v.memory;
    out += ",\"slots\":[";
    for (int s = 0; s < wm.slots(); ++s) {
        if (s) out += ',';
        add(out, "{\"slot\":", std::to_string(s), ",\"handle\":");
        appendJsonHandle(out, wm.handle(v.npc, s));
        add(out, ",\"last_used\":", std::to_string(wm.lastUsed(v.npc, s)));
        out += ",\"pinned\":";
        out += ((wm.pinned(v.npc) >> s) & 1u) ? "true" : "false";
        out += ",\"interest\":";
        appendJsonFloat(out, wm.interest(v.npc, s));
        out += ",\"valence\":";
        appendJsonFloat(out, wm.valence(v.npc, s));
        if (functionsOk(v)) {
            out += ",\"functions\":{";
            for (int f = 0; f < v.functions->count(); ++f) {
                if (f) out += ',';
                appendJsonString(out, indexed(names.functions, f, 'f'));
                out += ':';
                appendJsonFloat(out, v.functions->get(v.npc, f, s));
            }
            out += '}';
        }
        out += '}';
    }
    out += ']';
}

void jsonPredicates(std::string& out, const NpcView& v, const NameTable& names) {
    out += ",\"predicates\":{";
    bool first = true;
    for (std::size_t p = 0; p < v.masks.size(); ++p) {
        SlotMask m = v.masks[p];
        if (m == 0) continue;
        if (!first) out += ',';
        first = false;
        appendJsonString(out, indexed(names.predicates, static_cast<int>(p), 'p'));
        out += ":[";
        for (bool firstSlot = true; m != 0; m &= m - 1, firstSlot = false) {
            if (!firstSlot) out += ',';
            out += std::to_string(std::countr_zero(m));
        }
        out += ']';
    }
    out += '}';
}

void jsonGoals(std::string& out, const NpcView& v, const NameTable& names) {
    out += ",\"goals\":{";
    bool first = true;
    for (int n = 0; n < v.goals->nodeCount(); ++n) {
        const int p = v.goals->nodePredicate(n);
        const std::span<const float> s = v.goals->strength(*v.scratch, p);
        if (!anyNonzero(s)) continue;
        if (!first) out += ',';
        first = false;
        appendJsonString(out, indexed(names.predicates, p, 'p'));
        out += ":[";
        for (std::size_t i = 0; i < s.size(); ++i) {
            if (i) out += ',';
            appendJsonFloat(out, s[i]);
        }
        out += ']';
    }
    out += "},\"behaviors\":[";
    const std::vector<ActiveBehavior> active = activeBehaviors(v);
    auto appendBehavior = [&](const ActiveBehavior& a) {
        out += "{\"name\":";
        appendJsonString(out, indexed(names.behaviors, a.behavior, 'b'));
        add(out, ",\"slot\":", std::to_string(a.choice.slot), ",\"strength\":");
        appendJsonFloat(out, a.choice.strength);
        out += '}';
    };
    for (std::size_t k = 0; k < active.size(); ++k) {
        if (k) out += ',';
        appendBehavior(active[k]);
    }
    out += "],\"chosen\":";
    if (active.empty())
        out += "null";
    else
        appendBehavior(active.front());
}

void jsonResources(std::string& out, const NpcView& v, const NameTable& names) {
    out += ",\"resources\":[";
    for (std::size_t r = 0; r < v.grants.size(); ++r) {
        const ResourceGrant& g = v.grants[r];
        if (r) out += ',';
        out += "{\"name\":";
        appendJsonString(out, resourceName(v, names, static_cast<int>(r)));
        out += ",\"behavior\":";
        if (g.behavior < 0)
            out += "null";
        else
            appendJsonString(out, indexed(names.behaviors, g.behavior, 'b'));
        add(out, ",\"slot\":", std::to_string(g.slot), ",\"priority\":");
        appendJsonFloat(out, g.priority);
        out += '}';
    }
    out += ']';
}

}  // namespace

std::string dumpJson(const NpcView& v, const NameTable& names) {
    std::string out;
    add(out, "{\"npc\":", std::to_string(v.npc), ",\"tick\":", std::to_string(v.tick));
    if (memoryOk(v)) jsonSlots(out, v, names);
    if (!v.masks.empty()) jsonPredicates(out, v, names);
    if (v.goals != nullptr && v.scratch != nullptr) jsonGoals(out, v, names);
    if (!v.grants.empty()) jsonResources(out, v, names);
    out += '}';
    return out;
}

}  // namespace deixis::ai
