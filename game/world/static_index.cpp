// StaticIndex: insertion and removal of resting entities in their position's chunk.
#include "world/static_index.hpp"

#include <algorithm>
#include <cassert>

namespace deixis::game {

StaticIndex::StaticIndex(int width, int height)
    : chunksX_(std::max(1, (width + kChunkSide - 1) / kChunkSide)),
      chunksY_(std::max(1, (height + kChunkSide - 1) / kChunkSide)),
      chunks_(static_cast<std::size_t>(chunksX_) * static_cast<std::size_t>(chunksY_)) {}

void StaticIndex::insert(std::uint32_t index, std::uint32_t generation, std::uint8_t kind, float x, float y) {
    assert(!contains(index));
    if (index >= chunkOf_.size()) chunkOf_.resize(static_cast<std::size_t>(index) + 1, kAbsent);
    const std::uint32_t c = chunkAt(x, y);
    Chunk& chunk = chunks_[c];
    chunk.records.push_back({x, y, index, generation, kind});
    chunk.kinds |= std::uint32_t{1} << kind;
    chunkOf_[index] = c;
    ++size_;
}

bool StaticIndex::remove(std::uint32_t index) {
    if (!contains(index)) return false;
    Chunk& chunk = chunks_[chunkOf_[index]];
    chunkOf_[index] = kAbsent;
    --size_;
    // Swap-and-pop: record order inside a chunk is irrelevant because every query result is sorted.
    std::uint32_t kinds = 0;
    for (std::size_t k = 0; k < chunk.records.size();) {
        if (chunk.records[k].index == index) {
            chunk.records[k] = chunk.records.back();
            chunk.records.pop_back();
            continue;
        }
        kinds |= std::uint32_t{1} << chunk.records[k].kind;
        ++k;
    }
    chunk.kinds = kinds;
    return true;
}

const StaticIndex::Record& StaticIndex::record(std::uint32_t index) const {
    assert(contains(index));
    const Chunk& chunk = chunks_[chunkOf_[index]];
    return *std::find_if(chunk.records.begin(), chunk.records.end(), [&](const Record& r) { return r.index == index; });
}

}  // namespace deixis::game
