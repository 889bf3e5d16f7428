// Design checks of a level: a search over what the hero can reach with the keys on the map, and what
// that leaves out (exits, items), generators walled in, and a hero who starves.
#include "level/level_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <set>

#include "level/level_schema.hpp"

namespace deixis::game {

namespace {

constexpr int kDx[4] = {1, 0, -1, 0}, kDy[4] = {0, 1, 0, -1};

/// The map as the search sees it: tiles, door runs, keys per tile.
struct Board {
    const Level& level;
    int w, h;
    std::vector<int> run;         // per tile: index of its door run, -1 when it is no door
    std::vector<std::vector<int>> runTiles;
    std::vector<std::uint8_t> key;  // per tile: a key lies there

    explicit Board(const Level& l) : level(l), w(l.width), h(l.height) {
        const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
        run.assign(n, -1);
        key.assign(n, 0);
        for (const Placement& p : l.placements)
            if (p.cell == Cell::Key) key[index(p.x, p.y)] = 1;
        // Door runs: 4-connected door tiles, the unit a key opens (World::openDoor).
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (l.tile(x, y) != Tile::Door || run[index(x, y)] >= 0) continue;
                const int r = static_cast<int>(runTiles.size());
                runTiles.emplace_back();
                std::vector<int> todo{static_cast<int>(index(x, y))};
                run[index(x, y)] = r;
                while (!todo.empty()) {
                    const int i = todo.back();
                    todo.pop_back();
                    runTiles[static_cast<std::size_t>(r)].push_back(i);
                    forNeighbours(i, [&](int j) {
                        if (l.tiles[static_cast<std::size_t>(j)] == Tile::Door && run[static_cast<std::size_t>(j)] < 0) {
                            run[static_cast<std::size_t>(j)] = r;
                            todo.push_back(j);
                        }
                    });
                }
            }
    }
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x); }
    template <class F>
    void forNeighbours(int i, F&& f) const {
        const int x = i % w, y = i / w;
        for (int k = 0; k < 4; ++k) {
            const int nx = x + kDx[k], ny = y + kDy[k];
            if (nx >= 0 && ny >= 0 && nx < w && ny < h) f(ny * w + nx);
        }
    }
    bool walkable(int i) const { return level.tiles[static_cast<std::size_t>(i)] != Tile::Wall && run[static_cast<std::size_t>(i)] < 0; }
};

/// Depth-first over sets of open door runs. The region grows by flood fill as doors open and shrinks
/// back (undo) when the search returns, so one state's memory is a list of the tiles it added.
class DoorSearch {
public:
    /// `reachable`: the tiles besides doors reachable with every door open (an upper bound): once all of
    /// them are reached no other order of opening doors can add anything, and the search stops.
    DoorSearch(const Board& b, std::size_t reachable) : b_(b), reachable_(reachable) {
        const std::size_t n = b.run.size();
        in_.assign(n, 0);
        out_.reached.assign(n, 0);
        adjacent_.assign(b.runTiles.size(), 0);
        open_.assign(b.runTiles.size(), '\0');
        out_.doorRuns = static_cast<int>(b.runTiles.size());
    }

    LevelReach run() {
        std::vector<int> added;
        grow({static_cast<int>(b_.index(b_.level.heroX, b_.level.heroY))}, added);
        explore();
        return std::move(out_);
    }

private:
    // Adds the tiles reachable from `seeds` (which join the region themselves) to the region.
    void grow(std::vector<int> seeds, std::vector<int>& added) {
        std::vector<int> todo;
        for (const int s : seeds) enter(s, added, todo);
        while (!todo.empty()) {
            const int i = todo.back();
            todo.pop_back();
            b_.forNeighbours(i, [&](int j) {
                if (!in_[static_cast<std::size_t>(j)] && b_.walkable(j)) enter(j, added, todo);
            });
        }
    }
    void enter(int i, std::vector<int>& added, std::vector<int>& todo) {
        if (in_[static_cast<std::size_t>(i)]) return;
        in_[static_cast<std::size_t>(i)] = 1;
        if (!out_.reached[static_cast<std::size_t>(i)] && b_.run[static_cast<std::size_t>(i)] < 0) ++reachedCount_;
        out_.reached[static_cast<std::size_t>(i)] = 1;
        keys_ += b_.key[static_cast<std::size_t>(i)];
        added.push_back(i);
        todo.push_back(i);
        b_.forNeighbours(i, [&](int j) {
            if (const int r = b_.run[static_cast<std::size_t>(j)]; r >= 0) ++adjacent_[static_cast<std::size_t>(r)];
        });
    }
    void undo(const std::vector<int>& added) {
        for (const int i : added) {
            in_[static_cast<std::size_t>(i)] = 0;
            keys_ -= b_.key[static_cast<std::size_t>(i)];
            b_.forNeighbours(i, [&](int j) {
                if (const int r = b_.run[static_cast<std::size_t>(j)]; r >= 0) --adjacent_[static_cast<std::size_t>(r)];
            });
        }
    }

    // Whether opening door run `r` lets the hero onto a tile it cannot reach now. A door between two
    // places already reached only costs a key (nothing stands on a door), so the search never opens it.
    bool leadsSomewhere(std::size_t r) const {
        for (const int i : b_.runTiles[r]) {
            bool beyond = false;
            b_.forNeighbours(i, [&](int j) { beyond = beyond || (!in_[static_cast<std::size_t>(j)] && b_.walkable(j)); });
            if (beyond) return true;
        }
        return false;
    }

    void explore() {
        out_.keys = std::max(out_.keys, keys_);
        if (reachedCount_ >= reachable_) return;  // everything there is to reach is reached
        if (!seen_.insert(open_).second) return;
        if (seen_.size() > LevelReach::kMaxDoorStates) {
            out_.complete = false;
            return;
        }
        if (keys_ - opened_ <= 0) return;
        for (std::size_t r = 0; r < open_.size(); ++r) {
            if (open_[r] || adjacent_[r] == 0 || !leadsSomewhere(r)) continue;
            if (!out_.complete || reachedCount_ >= reachable_) return;
            std::vector<int> added;
            open_[r] = 1;
            ++opened_;
            grow(b_.runTiles[r], added);
            explore();
            undo(added);
            open_[r] = 0;
            --opened_;
        }
    }

    const Board& b_;
    LevelReach out_;
    std::vector<std::uint8_t> in_;         // the current state's region
    std::vector<int> adjacent_;            // per door run: region tiles next to it (> 0: the hero can touch it)
    std::string open_;                     // per door run: 1 when opened in the current state
    std::set<std::string> seen_;           // every set of open door runs explored
    std::size_t reachable_, reachedCount_ = 0;
    int keys_ = 0, opened_ = 0;
};

/// How the hero gets to each tile with the fewest door runs crossed (0-1 breadth-first: stepping onto a
/// door tile from elsewhere costs one), and the first door tile on that way.
struct DoorWays {
    std::vector<int> doors;      // per tile: door runs crossed, -1 when no way exists even through doors
    std::vector<int> firstDoor;  // per tile: the first door tile crossed, -1 when none
};

DoorWays doorWays(const Board& b) {
    const std::size_t n = b.run.size();
    DoorWays d{std::vector<int>(n, -1), std::vector<int>(n, -1)};
    std::deque<int> q;
    const int start = static_cast<int>(b.index(b.level.heroX, b.level.heroY));
    d.doors[static_cast<std::size_t>(start)] = 0;
    q.push_back(start);
    std::vector<std::uint8_t> done(n, 0);
    while (!q.empty()) {
        const int i = q.front();
        q.pop_front();
        if (done[static_cast<std::size_t>(i)]) continue;
        done[static_cast<std::size_t>(i)] = 1;
        const bool inDoor = b.run[static_cast<std::size_t>(i)] >= 0;
        b.forNeighbours(i, [&](int j) {
            const auto J = static_cast<std::size_t>(j);
            if (b.level.tiles[J] == Tile::Wall) return;
            const bool door = b.run[J] >= 0;
            const int cost = door && !inDoor ? 1 : 0;
            const int via = d.doors[static_cast<std::size_t>(i)] + cost;
            if (d.doors[J] >= 0 && d.doors[J] <= via) return;
            d.doors[J] = via;
            d.firstDoor[J] = d.firstDoor[static_cast<std::size_t>(i)] >= 0 ? d.firstDoor[static_cast<std::size_t>(i)] : door ? j : -1;
            cost ? q.push_back(j) : q.push_front(j);
        });
    }
    return d;
}

std::string tileName(const Level& l, int x, int y) { return "tile " + std::to_string(x) + "," + std::to_string(l.height - 1 - y); }
std::string tileName(const Level& l, int i) { return tileName(l, i % l.width, i / l.width); }

std::string plural(int n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, s == std::floor(s) ? "%.0f" : "%.1f", s);
    return buf;
}

/// Why the tile `i` stays out of reach, for a message after "cannot be reached" / "no path reaches it".
std::string whyUnreached(const Board& b, const LevelReach& reach, const DoorWays& ways, int i) {
    const auto I = static_cast<std::size_t>(i);
    if (!reach.throughAll[I]) return "it is walled in (no path leads there, even through every door)";
    const int doors = ways.doors[I];
    const std::string first = ways.firstDoor[I] >= 0 ? tileName(b.level, ways.firstDoor[I]) : "?";
    const std::string keys = plural(reach.keys, "key", "keys");
    if (doors > reach.keys)
        return "the way there crosses " + plural(doors, "door", "doors") + " (the first at " + first + ") and the hero can collect " +
               (reach.keys == 0 ? std::string("no key") : "only " + keys);
    return "no order of opening doors with the " + keys + " the hero can collect gets there (the way crosses " +
           plural(doors, "door", "doors") + ", the first at " + first + ")";
}

const char* itemName(Cell c) {
    switch (c) {
        case Cell::Key: return "key";
        case Cell::Treasure: return "treasure";
        case Cell::Food: return "food";
        case Cell::Potion: return "potion";
        default: return nullptr;
    }
}

/// A generator spawns into one of the 8 tiles around it that is floor (or exit) without a block, egg or
/// generator on it (World::spawnFromGenerator): none means it never spawns, or only once a door opens.
void generatorFindings(const Level& level, std::vector<LevelFinding>& out) {
    std::vector<std::uint8_t> solid(level.tiles.size(), 0);
    for (const Placement& p : level.placements)
        if (p.cell == Cell::Block || p.cell == Cell::Egg || p.cell == Cell::Generator)
            solid[static_cast<std::size_t>(p.y * level.width + p.x)] = 1;
    for (const Placement& g : level.placements) {
        if (g.cell != Cell::Generator) continue;
        bool open = false;
        int door = -1;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = g.x + dx, y = g.y + dy;
                if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= level.width || y >= level.height) continue;
                const Tile t = level.tile(x, y);
                if (t == Tile::Door && door < 0) door = y * level.width + x;
                if ((t == Tile::Floor || t == Tile::Exit) && !solid[static_cast<std::size_t>(y * level.width + x)]) open = true;
            }
        if (open) continue;
        const std::string what = std::string(legendNameOf(g.cell, g.kind).name) + " at " + tileName(level, g.x, g.y);
        out.push_back({LevelFinding::Kind::WalledInGenerator, g.x, g.y,
                       door >= 0 ? what + " has no open tile around it to spawn into until the door at " + tileName(level, door) + " opens"
                                 : what + " is walled in: none of the 8 tiles around it is open floor (walls, doors, ice "
                                          "blocks, eggs or generators), so it never spawns"});
    }
}

void starvationFinding(const Level& level, const LevelReach& reach, std::vector<LevelFinding>& out) {
    const GameParams& P = level.params;
    if (!(P.healthDrain > 0)) return;
    bool anyFood = false, reachable = false;
    for (const Placement& p : level.placements) {
        if (p.cell != Cell::Food) continue;
        anyFood = true;
        const auto i = static_cast<std::size_t>(p.y * level.width + p.x);
        // Undecided (the search gave up) counts as reachable: a warning must be true.
        reachable = reachable || reach.reached[i] || (!reach.complete && reach.throughAll[i]);
    }
    if (reachable) return;
    const double life = static_cast<double>(P.heroHealth) / static_cast<double>(P.healthDrain);
    std::string message = std::string(anyFood ? "no food the hero can reach" : "no food on the map") + " and health_drain = " +
                          floatText(P.healthDrain) + " per second: the hero lives at most " + seconds(life) + " s (hero_health " +
                          std::to_string(P.heroHealth) + " / health_drain " + floatText(P.healthDrain) + ")";
    if (P.timeLimit > 0 && life < static_cast<double>(P.timeLimit))
        message += ", less than the time_limit of " + seconds(static_cast<double>(P.timeLimit)) + " s";
    out.push_back({LevelFinding::Kind::Starvation, -1, -1, std::move(message)});
}

/// The door search, then every door open for the upper bound ("walled in" or "behind doors").
LevelReach reachOf(const Board& b, const DoorWays& ways) {
    std::vector<std::uint8_t> throughAll(ways.doors.size(), 0);
    std::size_t reachable = 0;
    for (std::size_t i = 0; i < ways.doors.size(); ++i) {
        throughAll[i] = ways.doors[i] >= 0;
        reachable += throughAll[i] && b.run[i] < 0;  // door tiles hold nothing: not worth reaching
    }
    LevelReach reach = DoorSearch(b, reachable).run();
    reach.throughAll = std::move(throughAll);
    for (std::size_t i = 0; i < b.key.size(); ++i) reach.keysOnMap += b.key[i] && reach.throughAll[i];
    return reach;
}

}  // namespace

LevelReach searchReach(const Level& level) {
    const Board b(level);
    return reachOf(b, doorWays(b));
}

std::vector<LevelFinding> designFindings(const Level& level) {
    std::vector<LevelFinding> out;
    if (level.width <= 0 || level.height <= 0) return out;
    const Board b(level);
    const DoorWays ways = doorWays(b);
    const LevelReach reach = reachOf(b, ways);
    auto unreached = [&](int i) {
        const auto I = static_cast<std::size_t>(i);
        // Beyond the search's limit only what is proved counts (undecided: no warning): walled in, or
        // more doors on the shortest way than keys anywhere the hero could ever get.
        return !reach.reached[I] && (reach.complete || !reach.throughAll[I] || ways.doors[I] > reach.keysOnMap);
    };
    // Exits and items in map order: rows north to south, west to east (as the file lists them).
    std::vector<std::pair<int, std::string>> cells;  // (tile index, what stands there)
    for (int y = level.height - 1; y >= 0; --y)
        for (int x = 0; x < level.width; ++x)
            if (level.tile(x, y) == Tile::Exit) cells.emplace_back(y * level.width + x, "exit");
    for (const Placement& p : level.placements)
        if (const char* name = itemName(p.cell)) cells.emplace_back(p.y * level.width + p.x, name);
    std::stable_sort(cells.begin(), cells.end(), [&](const auto& a, const auto& c) {
        const int ay = a.first / level.width, cy = c.first / level.width;
        return ay != cy ? ay > cy : a.first % level.width < c.first % level.width;
    });
    // One exit the hero reaches is enough: others out of reach are only worth a warning when none is.
    bool anExitReached = false;
    for (const auto& [i, what] : cells)
        anExitReached = anExitReached || (what == "exit" && !unreached(i));
    for (const auto& [i, what] : cells) {
        if (!unreached(i)) continue;
        const bool exit = what == "exit";
        if (exit && anExitReached) continue;
        const std::string why = whyUnreached(b, reach, ways, i);
        out.push_back({exit ? LevelFinding::Kind::UnreachableExit : LevelFinding::Kind::UnreachableItem, i % level.width, i / level.width,
                       what + " at " + tileName(level, i) + " cannot be reached" +
                           (reach.throughAll[static_cast<std::size_t>(i)] ? " with the keys on the map: " : ": ") + why});
    }
    generatorFindings(level, out);
    starvationFinding(level, reach, out);
    if (!reach.complete)
        out.push_back({LevelFinding::Kind::Undecided, -1, -1,
                       "the map has " + std::to_string(reach.doorRuns) + " door runs: the key search gave up after " +
                           std::to_string(LevelReach::kMaxDoorStates) + " sets of open doors, so what lies behind doors is not all checked"});
    return out;
}

}  // namespace deixis::game
