// Rules of doors: a key opens the whole connected run of door tiles at once, as in Gauntlet.
#include "world_rules.hpp"

namespace deixis::game::rules {

void openDoor(WorldState& w, std::uint32_t door, EventActor by) {
    std::vector<CellPos> todo{w.entities.cells()[door].cell};
    while (!todo.empty()) {
        const CellPos c = todo.back();
        todo.pop_back();
        if (w.grid.tile(c.x, c.y) != Tile::Door) continue;
        const std::uint32_t owner = w.cellOwner(c);
        w.grid.setTile(c.x, c.y, Tile::Floor);
        if (owner != EntityId::kNone && w.entities.aliveAt(owner) && w.entities.kind(owner) == EntityKind::Door)
            w.kill(owner, Cause::Opened, by);
        ++w.doorsOpened;
        for (int k = 0; k < 4; ++k) todo.push_back({c.x + kNeighbourDx[k], c.y + kNeighbourDy[k]});
    }
}

}  // namespace deixis::game::rules
