// StaticIndex: insertion, moves and removal of entities in their position's chunk.
#include "world/static_index.hpp"

#include <algorithm>
#include <cassert>

namespace deixis::game {

StaticIndex::StaticIndex(int width, int height)
    : chunksX_(std::max(1, (width + kChunkSide - 1) / kChunkSide)),
      chunksY_(std::max(1, (height + kChunkSide - 1) / kChunkSide)),
      chunks_(static_cast<std::size_t>(chunksX_) * static_cast<std::size_t>(chunksY_)) {}

void StaticIndex::place(std::uint32_t c, const Record& record) {
    Chunk& chunk = chunks_[c];
    chunkOf_[record.index] = c;
    slotOf_[record.index] = static_cast<std::uint32_t>(chunk.records.size());
    chunk.records.push_back(record);
    chunk.kinds |= std::uint32_t{1} << record.kind;
}

void StaticIndex::unplace(std::uint32_t c, std::uint32_t slot) {
    // Swap-and-pop: record order inside a chunk is irrelevant because every query result is sorted.
    Chunk& chunk = chunks_[c];
    const std::uint8_t kind = chunk.records[slot].kind;
    chunk.records[slot] = chunk.records.back();
    chunk.records.pop_back();
    if (slot < chunk.records.size()) slotOf_[chunk.records[slot].index] = slot;
    // The kind mask only skips chunks, so it stays exact without a pass unless this was possibly the
    // last record of its kind here.
    bool stillThere = false;
    for (const Record& r : chunk.records)
        if (r.kind == kind) {
            stillThere = true;
            break;
        }
    if (!stillThere) chunk.kinds &= ~(std::uint32_t{1} << kind);
}

void StaticIndex::insert(std::uint32_t index, std::uint32_t generation, std::uint8_t kind, float x, float y) {
    assert(!contains(index));
    if (index >= chunkOf_.size()) {
        chunkOf_.resize(static_cast<std::size_t>(index) + 1, kAbsent);
        slotOf_.resize(static_cast<std::size_t>(index) + 1, 0);
    }
    place(chunkAt(x, y), {x, y, index, generation, kind});
    ++size_;
}

bool StaticIndex::remove(std::uint32_t index) {
    if (!contains(index)) return false;
    const std::uint32_t c = chunkOf_[index];
    chunkOf_[index] = kAbsent;
    unplace(c, slotOf_[index]);
    --size_;
    return true;
}

void StaticIndex::move(std::uint32_t index, float x, float y) {
    assert(contains(index));
    const std::uint32_t from = chunkOf_[index], to = chunkAt(x, y);
    Record& r = chunks_[from].records[slotOf_[index]];
    r.x = x;
    r.y = y;
    if (from == to) return;
    const Record moved = r;
    unplace(from, slotOf_[index]);
    place(to, moved);
}

const StaticIndex::Record& StaticIndex::record(std::uint32_t index) const {
    assert(contains(index));
    return chunks_[chunkOf_[index]].records[slotOf_[index]];
}

}  // namespace deixis::game
