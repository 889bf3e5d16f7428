// StaticIndex: a chunked grid of entity positions (the resting ones, or the moving ones), so a radius query touches only nearby memory.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace deixis::game {

/// Entity positions bucketed into square chunks of kChunkSide metres. Each chunk is one small
/// contiguous array of compact records, so a query reads a few hundred bytes per chunk it overlaps
/// instead of chasing Box2D tree nodes, fixtures and bodies scattered over a world-sized heap.
/// World keeps two: the resting entities (pickups, generators, eggs, doors, resting ice blocks: they
/// have no Box2D body of their own) and the moving ones (hero, monsters, bolts: moved after each step).
///
/// The index knows nothing of World's types: kinds are the EntityKind values as small integers and
/// `kinds` is the KindMask of World's queries (bit k = kind k). It never moves a record on its own:
/// World inserts, moves and removes entities as they appear, move and vanish.
class StaticIndex {
public:
    /// Chunk side in metres (one tile is one metre). A perception query of radius ~8 m then overlaps
    /// 3x3 chunks: few enough chunk headers, and little data outside the circle.
    static constexpr int kChunkSide = 8;
    static constexpr std::uint32_t kAbsent = 0xffffffffu;

    /// One resting entity: what a query needs to test and report it without touching anything else.
    struct Record {
        float x = 0, y = 0;             // the body's position, bit for bit as Box2D reports it
        std::uint32_t index = 0;        // entity slot
        std::uint32_t generation = 0;   // slot generation when inserted
        std::uint8_t kind = 0;          // EntityKind value
    };

    StaticIndex() = default;
    /// An empty index covering a width x height tile map. Positions outside it land in the edge chunks.
    StaticIndex(int width, int height);

    /// Adds entity `index` at (x, y). It must not be in the index already. O(1) amortised.
    void insert(std::uint32_t index, std::uint32_t generation, std::uint8_t kind, float x, float y);
    /// Removes entity `index` if present (returns whether it was). O(1) plus a pass over its chunk's
    /// records when the removed kind may have been the chunk's last of that kind.
    bool remove(std::uint32_t index);
    /// Gives indexed entity `index` a new position (contains(index) must hold): in place while it stays
    /// in its chunk, else it changes chunk. O(1) in place.
    void move(std::uint32_t index, float x, float y);
    bool contains(std::uint32_t index) const { return index < chunkOf_.size() && chunkOf_[index] != kAbsent; }
    /// The record of an indexed entity (contains(index) must hold).
    const Record& record(std::uint32_t index) const;
    /// Number of records.
    std::size_t size() const { return size_; }
    /// Number of chunks (grid cells of the index), for tests and memory estimates.
    std::size_t chunkCount() const { return chunks_.size(); }

    /// Calls visit(const Record&, float distance) for every record whose kind bit is in `kinds` and
    /// whose position p satisfies d2 <= radius * radius, d2 = dx * dx + dy * dy with dx = p.x - cx,
    /// dy = p.y - cy; distance = std::sqrt(d2). This is exactly the float arithmetic of World's Box2D
    /// query, so both give the same set and the same distances. Order: chunk by chunk (callers sort).
    /// `radius` must be >= 0 (or +inf); a NaN centre finds nothing.
    template <class Visit>
    void forEachWithin(float cx, float cy, float radius, std::uint32_t kinds, Visit&& visit) const {
        const float r2 = radius * radius;
        // The chunk range comes from the box [c - r, c + r] widened by a margin far larger than the
        // rounding of dx and d2, so no record that passes the exact test can lie in a chunk not visited.
        const float padX = (std::fabs(cx) + radius) * 1e-5f + 1e-3f;
        const float padY = (std::fabs(cy) + radius) * 1e-5f + 1e-3f;
        const int x0 = chunkCoord(cx - radius - padX, chunksX_), x1 = chunkCoord(cx + radius + padX, chunksX_);
        const int y0 = chunkCoord(cy - radius - padY, chunksY_), y1 = chunkCoord(cy + radius + padY, chunksY_);
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                const Chunk& chunk = chunks_[static_cast<std::size_t>(y * chunksX_ + x)];
                if (!(chunk.kinds & kinds)) continue;  // e.g. a thief looking for treasure among ice
                for (const Record& r : chunk.records) {
                    if (!(kinds & (std::uint32_t{1} << r.kind))) continue;
                    const float dx = r.x - cx, dy = r.y - cy;
                    const float d2 = dx * dx + dy * dy;
                    if (d2 <= r2) visit(r, std::sqrt(d2));
                }
            }
        }
    }

private:
    struct Chunk {
        std::vector<Record> records;
        std::uint32_t kinds = 0;  // union of the records' kind bits: skip chunks without a wanted kind
    };

    void place(std::uint32_t chunk, const Record& record);
    /// Takes the record at `slot` out of chunk `chunk` (swap-and-pop) and fixes the moved record's slot.
    void unplace(std::uint32_t chunk, std::uint32_t slot);

    /// Chunk column/row of a coordinate, clamped to the grid (NaN goes to 0).
    static int chunkCoord(float v, int count) {
        const float c = std::floor(v * (1.0f / static_cast<float>(kChunkSide)));
        if (!(c >= 0.0f)) return 0;
        if (c >= static_cast<float>(count - 1)) return count - 1;
        return static_cast<int>(c);
    }
    std::uint32_t chunkAt(float x, float y) const {
        return static_cast<std::uint32_t>(chunkCoord(y, chunksY_) * chunksX_ + chunkCoord(x, chunksX_));
    }

    int chunksX_ = 1, chunksY_ = 1;
    std::vector<Chunk> chunks_ = std::vector<Chunk>(1);
    std::vector<std::uint32_t> chunkOf_;  // per entity slot: its chunk, or kAbsent
    std::vector<std::uint32_t> slotOf_;   // per entity slot: its position in its chunk's records
    std::size_t size_ = 0;
};

}  // namespace deixis::game
