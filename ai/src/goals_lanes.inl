// The block kernel of evaluateBatch, written once and compiled per instruction set by goals_lanes.cpp.
// No include guard on purpose: goals_lanes.cpp includes this file once per ISA, with DEIXIS_LANES_NS naming
// the namespace and DEIXIS_LANES_ISA choosing the vector types (0 plain C++, 1 SSE2, 2 AVX2, 3 AVX2 plus
// AVX-512F loops over whole blocks; the AVX2 and AVX-512 copies inside a region with their target:
// `#pragma GCC target`, or `#pragma clang attribute` for clang). The vector types: goals_lanes_vectors.inl.
// Every version performs the same IEEE additions, negations and comparisons in the same order (no
// multiply-add, no reassociation), so all give identical bits.
//
// Two kinds of lanes. Which slots a strength goes to is bit logic on one byte per NPC (8 slots), done for
// the whole block at once in byte columns (B64: 64 NPCs, 32 per AVX2 instruction). The strengths
// themselves are 8 float lanes per NPC (V8), touched only for the NPCs a node received strength for.

namespace DEIXIS_LANES_NS {

#include "goals_lanes_vectors.inl"  // V8 and B64 for this DEIXIS_LANES_ISA

inline float finiteOr0(float v) { return std::isfinite(v) ? v : 0.0f; }

inline float* rowOf(const LaneRun& run, int row) { return run.rows + static_cast<std::size_t>(row) * kLaneRowFloats; }
inline float* constantOf(const LaneRun& run, int row) { return run.constants + static_cast<std::size_t>(row) * kConstantFloats; }
// Row `row` becomes a constant row of `value` (LaneRun::constant): its slots are its activeOf column.
inline void makeConstant(const LaneRun& run, int row, float value) {
    float* const c = constantOf(run, row);
    for (std::size_t i = 0; i < kConstantFloats; ++i) c[i] = value;
    run.constant[row] = 1;
}

// The lanes to keep of NPC k's entry in a row whose NPCs `held` hold strength: all of them, or none (a
// stale entry, left by an earlier block, counts as 0). Rows are never cleared: a first contribution
// reads its entry as +0.0 exactly as a cleared one (0 + s), so the sums keep their bits.
inline unsigned heldBy(std::uint64_t held, int k) { return (held >> k & 1) != 0 ? 0xffu : 0u; }

#if DEIXIS_LANES_ISA == 3
// NPCs k and k + 1's two bytes of a byte column (k even) as one 16-lane mask.
inline __mmask16 columnPair(const std::uint8_t* column, int k) {
    std::uint16_t two;
    std::memcpy(&two, column + k, 2);
    return _cvtu32_mask16(two);
}
// A word of NPCs as a byte column (0xff where its bit is set), so each pair's lane mask is columnPair's
// one load rather than a shift, two tests and two selects: once per loop over a block, not per pair.
inline void npcColumn(std::uint64_t npcs, std::uint8_t* column) {
    // Byte j of each 16-byte lane takes byte j / 8 of its half word (the low lane bytes 0-1, the high 2-3).
    const __m256i spread = _mm256_setr_epi8(0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1,
                                            2, 2, 2, 2, 2, 2, 2, 2, 3, 3, 3, 3, 3, 3, 3, 3);
    const __m256i bit = _mm256_set1_epi64x(static_cast<long long>(0x8040201008040201ull));
    for (int half = 0; half < 2; ++half) {
        const __m256i word = _mm256_set1_epi32(static_cast<int>(static_cast<std::uint32_t>(npcs >> (32 * half))));
        const __m256i bits = _mm256_and_si256(_mm256_shuffle_epi8(word, spread), bit);
        _mm256_store_si256(reinterpret_cast<__m256i*>(column + 32 * half), _mm256_cmpeq_epi8(bits, bit));
    }
}
#endif

#if DEIXIS_LANES_ISA != 3
inline void npcColumn(std::uint64_t npcs, std::uint8_t* column) {
    for (int k = 0; k < 64; ++k) column[k] = static_cast<std::uint8_t>(heldBy(npcs, k));
}
#endif

// One block's byte columns: column(p)[k] = the slot bits of predicate p for NPC k of the block.
struct Block {
    int first = 0;
    int count = 0;
    std::uint64_t valid = 0;           // bit k: NPC k exists
    const std::uint8_t* direct = nullptr;  // the batch's predicate-major bytes at NPC `first`, or null: staged
    std::size_t stride = 0;
    std::uint8_t* staged = nullptr;    // [predicate][64], zero past count
    std::uint8_t* pos = nullptr;       // [64] slots with strength > 0 of the node at hand (0 outside its NPCs)
    std::uint8_t* neg = nullptr;       // [64] slots with strength < 0
    std::uint8_t* fire = nullptr;      // [64] slots whose strength goes to the behavior
    std::uint8_t* when = nullptr;      // [64] slots an asserted goal lands on
    std::uint8_t* occupied = nullptr;  // [64] the batch's occupancy, slot bits
    std::uint8_t* exists = nullptr;    // [64] every slot, for the NPCs of the block (0 past the last one)
    std::uint8_t* give = nullptr;      // [64] slots whose strength goes to the precondition at hand
    std::uint8_t* active = nullptr;    // [row][64] slots that received strength (0 after the row's node)
    std::uint8_t* activeOf(int row) const { return active + static_cast<std::size_t>(row) * 64; }
    const std::uint8_t* column(int p) const {
        return direct != nullptr ? direct + static_cast<std::size_t>(p) * stride : staged + static_cast<std::size_t>(p) * 64;
    }
};

Block makeBlock(const LaneRun& run, int first, int count) {
    const GoalBatch& batch = *run.batch;
    Block b;
    b.first = first;
    b.count = count;
    b.valid = count >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << count) - 1;
    std::uint8_t* bytes = run.bytes;
    b.pos = bytes;
    b.neg = bytes + 64;
    b.fire = bytes + 128;
    b.when = bytes + 192;
    b.occupied = bytes + 256;
    b.give = bytes + 320;
    b.exists = bytes + 384;
    b.active = bytes + 448;
    b.staged = b.active + static_cast<std::size_t>(run.program->rows) * 64;
    const unsigned all = static_cast<unsigned>(allSlots(run.slots));
    npcColumn(b.valid, b.exists);  // every slot of the block's NPCs, 0 past the last one
    (B64::load(b.exists) & B64::splat(all)).store(b.exists);
    if (batch.occupied == nullptr) {
        B64::load(b.exists).store(b.occupied);
    } else {
        for (int k = 0; k < 64; ++k)
            b.occupied[k] = static_cast<std::uint8_t>(k >= count ? 0u : all & static_cast<unsigned>(batch.occupied[first + k] & 0xffu));
    }
    if (batch.masks == nullptr && first + 64 <= batch.npcs) {
        // The caller's columns are read in place (64 bytes from `first`, lanes past the block are ignored);
        // near the end of the batch they are staged, so no read passes its end.
        b.stride = batch.byteMaskStride != 0 ? batch.byteMaskStride : static_cast<std::size_t>(batch.npcs);
        b.direct = batch.byteMasks + first;
        // Each predicate is its own stream, too many for the hardware prefetcher: fetch the next block's
        // bytes now, while this block is worked on.
        if (first + kGoalLaneBlock + 64 <= batch.npcs)
            for (int p : run.program->predicates) __builtin_prefetch(b.direct + static_cast<std::size_t>(p) * b.stride + kGoalLaneBlock);
        return b;
    }
    const std::size_t byteStride = batch.byteMaskStride != 0 ? batch.byteMaskStride : static_cast<std::size_t>(batch.npcs);
    for (int p : run.program->predicates) {
        std::uint8_t* out = b.staged + static_cast<std::size_t>(p) * 64;
        for (int k = 0; k < 64; ++k) {
            std::uint8_t m = 0;
            if (k < count)
                m = batch.masks != nullptr
                        ? static_cast<std::uint8_t>(batch.masks[static_cast<std::size_t>(first + k) * batch.maskStride + static_cast<std::size_t>(p)])
                        : batch.byteMasks[static_cast<std::size_t>(p) * byteStride + static_cast<std::size_t>(first + k)];
            out[k] = m;
        }
    }
    return b;
}

// A constant row (LaneRun::constant) written out as the entries it stands for, before anything else adds
// to it: its strength on each NPC's active slots, +0.0 on the rest, as the first assertion stored it.
void materialize(const LaneRun& run, const Block& blk, int row) {
    run.constant[row] = 0;
    float* const out = rowOf(run, row);
    const std::uint8_t* const active = blk.activeOf(row);
#if DEIXIS_LANES_ISA == 3
    const __m512 wide = _mm512_load_ps(constantOf(run, row));
    for (int k = 0; k < kGoalLaneBlock; k += 2)
        _mm512_store_ps(out + static_cast<std::size_t>(k) * 8, _mm512_maskz_mov_ps(columnPair(active, k), wide));
#else
    const V8 strength = V8::load(constantOf(run, row));
    for (int k = 0; k < kGoalLaneBlock; ++k) strength.select(active[k]).store(out + static_cast<std::size_t>(k) * 8);
#endif
}

// Host-asserted strengths start the rows (assignment: no NPC holds strength yet); non-finite ones count as 0.
void hostGoals(const LaneRun& run, const Block& blk) {
    const LaneProgram& prog = *run.program;
    const std::size_t slots = static_cast<std::size_t>(run.slots);
    const std::size_t perNpc = static_cast<std::size_t>(run.nodes) * slots;
    for (int node = 0; node < run.nodes; ++node) {
        const int row = prog.nodeRow[static_cast<std::size_t>(node)];
        if (row < 0) continue;
        std::uint64_t touched = 0;
        for (int k = 0; k < blk.count; ++k) {
            const float* in = run.batch->hostGoals + static_cast<std::size_t>(blk.first + k) * perNpc +
                              static_cast<std::size_t>(node) * slots;
            float* out = rowOf(run, row) + static_cast<std::size_t>(k) * 8;
            bool any = false;
            for (std::size_t i = 0; i < 8; ++i) {  // lanes past the slots too: rows are never cleared
                out[i] = i < slots ? finiteOr0(in[i]) : 0.0f;
                any = any || out[i] != 0.0f;
            }
            touched |= static_cast<std::uint64_t>(any) << k;
        }
        run.npcsOf[row] |= touched;
    }
}

// Brain-asserted goals, in declaration order (the summation order of evaluate()).
void assertions(const LaneRun& run, const Block& blk) {
    const GoalBatch& batch = *run.batch;
    const B64 all = B64::load(blk.exists);
    const B64 universe = B64::load(blk.occupied);
    const std::size_t functionRow = static_cast<std::size_t>(run.functions) * static_cast<std::size_t>(run.slots);
    for (const LaneAssertion& a : run.program->assertions) {
        if (run.constant[a.row]) materialize(run, blk, a.row);  // a second goal on the row
        B64 when = B64::load(blk.column(a.whenPredicate));
        if (a.whenNegated) when = ~when;
        when = a.self ? (when & (a.nullaryWhen ? all : universe)).nonzeroToOne() : when & universe;
        when.store(blk.when);
        (B64::load(blk.activeOf(a.row)) | when).store(blk.activeOf(a.row));
        const std::uint64_t touched = ~when.zeroBits() & blk.valid;
        float* row = rowOf(run, a.row);
        const V8 strength = V8::broadcast(a.strength);
        const bool scaled = a.scaleFunction >= 0 && batch.functions != nullptr;
        if (!scaled && run.npcsOf[a.row] == 0) {
            // The row's first contribution this block (no NPC holds strength on it): a constant row, its
            // strength on the slots in activeOf (which is `when` now), not 2 KB of entries stored.
            if (touched != 0) makeConstant(run, a.row, a.strength);
            run.npcsOf[a.row] = touched;
            continue;
        }
        for (std::uint64_t todo = touched; todo != 0; todo &= todo - 1) {
            const int k = std::countr_zero(todo);
            V8 add = strength;
            if (scaled) {
                alignas(32) float lanes[8] = {};
                const float* f = batch.functions + static_cast<std::size_t>(blk.first + k) * functionRow +
                                 static_cast<std::size_t>(a.scaleFunction) * static_cast<std::size_t>(run.slots);
                for (int i = 0; i < run.slots; ++i) lanes[i] = finiteOr0(a.strength * f[i]);
                add = V8::load(lanes);
            }
            float* target = row + static_cast<std::size_t>(k) * 8;
            (V8::load(target).select(heldBy(run.npcsOf[a.row], k)) + add.select(blk.when[k])).store(target);
        }
        run.npcsOf[a.row] |= touched;
    }
}

// row[k] = kept[k] on the slots in keptSlots[k] + sign * own[k] on the slots in column[k], for every NPC k
// of the block (a slot left out is +0.0, as an AND with a clear mask gives). NPC k's entries are at
// kept + k * keptStep and own + k * step: a step of 0 reads a constant row.
template <bool Negate>
void addDense(float* row, const float* kept, std::size_t keptStep, const std::uint8_t* keptSlots, const float* own,
              std::size_t step, const std::uint8_t* column) {
#if DEIXIS_LANES_ISA == 3
    // Two NPCs per instruction: their two column bytes are the 16-lane mask, the same additions.
    const __m512i sign = _mm512_set1_epi32(static_cast<int>(0x80000000u));
    for (int k = 0; k < kGoalLaneBlock; k += 2) {
        const std::size_t npc = static_cast<std::size_t>(k);
        __m512 s = _mm512_load_ps(own + npc * step);
        if constexpr (Negate) s = _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(s), sign));
        const __m512 held = _mm512_maskz_mov_ps(columnPair(keptSlots, k), _mm512_load_ps(kept + npc * keptStep));
        _mm512_store_ps(row + npc * 8, _mm512_add_ps(held, _mm512_maskz_mov_ps(columnPair(column, k), s)));
    }
#else
    for (int k = 0; k < kGoalLaneBlock; ++k) {
        const std::size_t npc = static_cast<std::size_t>(k);
        V8 s = V8::load(own + npc * step);
        if constexpr (Negate) s = s.negated();
        (V8::load(kept + npc * keptStep).select(keptSlots[k]) + s.select(column[k])).store(row + npc * 8);
    }
#endif
}

// row[k] += sign * own[k] on the slots in column[k], for the NPCs k in `npcs` (where the column is not 0);
// `held`: the NPCs whose entry of `row` holds strength already (the others are stale: they count as 0).
// NPC k's entry of `own` is at own + k * step (a step of 0: a constant row).
template <bool Negate>
void addSelected(float* row, const float* own, std::size_t step, const std::uint8_t* column, std::uint64_t npcs,
                 std::uint64_t held) {
    if (std::popcount(npcs) > kGoalLaneBlock / 2) {
        // Most NPCs receive: every entry of the block, with no bit scan. An NPC outside `npcs` has column 0
        // (its own entry, stale or not, is masked to +0.0), so its entry gets +0.0 added: a held value keeps
        // its bits (x + 0 = x, NaN stays that NaN) but for -0.0, which turns +0.0 -- a zero, which no sign
        // test and no choice can tell apart. A stale entry becomes +0.0 and stays unheld.
        alignas(64) std::uint8_t heldColumn[64];
        npcColumn(held, heldColumn);
        addDense<Negate>(row, row, 8, heldColumn, own, step, column);
        return;
    }
    for (; npcs != 0; npcs &= npcs - 1) {
        const int k = std::countr_zero(npcs);
        const std::size_t lane = static_cast<std::size_t>(k) * 8;
        V8 s = V8::load(own + static_cast<std::size_t>(k) * step);
        if constexpr (Negate) s = s.negated();
        (V8::load(row + lane).select(heldBy(held, k)) + s.select(column[k])).store(row + lane);
    }
}

// A contribution of node row `own` (NPC k's entry at own + k * step) to row `child`, on the slots in
// blk.give, for the NPCs `npcs` that receive (not none). Constants stay constants where they can: a first
// contribution from a constant row makes the child one (0 + s = s, and s is not 0: it was pending), and a
// constant child is written out with its second contribution in the same pass.
template <bool Negate>
void contribute(const LaneRun& run, const Block& blk, int child, const float* own, std::size_t step, std::uint64_t npcs) {
    const std::uint64_t held = run.npcsOf[child];
    if (held == 0 && step == 0) {
        makeConstant(run, child, Negate ? -own[0] : own[0]);
    } else if (run.constant[child]) {
        run.constant[child] = 0;
        addDense<Negate>(rowOf(run, child), constantOf(run, child), 0, blk.activeOf(child), own, step, blk.give);
    } else {
        addSelected<Negate>(rowOf(run, child), own, step, blk.give, npcs, held);
    }
    run.npcsOf[child] = held | npcs;
}

// Of the slots in `tied` (not none), the most recently used one (lastUsed: the NPC's `slots` ticks, or
// null: no recency), the lower one on equal ticks: best()'s tie-break.
inline int mostRecentIn(unsigned tied, const Tick* lastUsed, int slots) {
    if (lastUsed == nullptr) return std::countr_zero(tied);
#if DEIXIS_LANES_ISA == 3
    // A masked load of just the tied slots' ticks: fewer than 8 slots need no copy.
    (void)slots;
    const __mmask16 in = _cvtu32_mask16(tied);
    const __m512i ticks = _mm512_maskz_loadu_epi32(in, lastUsed);
    const __m256i t = _mm512_mask_extracti64x4_epi64(_mm256_setzero_si256(), 0xf, ticks, 0);
    __m128i x = _mm_max_epu32(_mm256_castsi256_si128(t), _mm256_extracti128_si256(t, 1));
    x = _mm_max_epu32(x, _mm_shuffle_epi32(x, 0x4e));
    x = _mm_max_epu32(x, _mm_shuffle_epi32(x, 0xb1));
    return std::countr_zero(_cvtmask16_u32(_mm512_mask_cmpeq_epi32_mask(in, ticks, _mm512_set1_epi32(_mm_cvtsi128_si32(x)))));
#else
    if (slots == 8) return V8::mostRecent(lastUsed, tied);  // branch-free where it is vector code: ties are common
    if ((tied & (tied - 1)) == 0) return std::countr_zero(tied);
    alignas(32) Tick recency[8] = {};  // mostRecent reads 8 values; this NPC has fewer
    std::copy(lastUsed, lastUsed + slots, recency);
    return V8::mostRecent(recency, tied);
#endif
}

// best(): the largest |strength| of s, ties to the more recent slot, then the lower one. The strength
// returned is values[slot] (s's lane, from memory).
BehaviorChoice bestIn(V8 s, const float* values, const Tick* lastUsed, int slots) {
    const V8 mag = s.magnitude();
    const unsigned valid = mag.positive();  // not 0, not NaN
    BehaviorChoice c;
    if (valid != 0) {
        const float top = mag.select(valid).max();
        c.slot = mostRecentIn(mag.equal(top) & valid, lastUsed, slots);
        c.strength = values[c.slot];
    }
    return c;
}

#if DEIXIS_LANES_ISA == 3
// bestIn of the slots in `lanes` of the 8 strengths at `values` (the rest count as 0), the same choice:
// with mask registers where bestIn's dependency chain loads three lane masks from a table.
BehaviorChoice bestInLanes(const float* values, unsigned lanes, const Tick* lastUsed) {
    const __mmask16 in = _cvtu32_mask16(lanes & 0xffu);
    const __m512 mag = _mm512_abs_ps(_mm512_maskz_loadu_ps(in, values));
    const __mmask16 valid = _mm512_mask_cmp_ps_mask(in, mag, _mm512_setzero_ps(), _CMP_GT_OQ);  // not 0, not NaN
    BehaviorChoice c;
    if (_cvtmask16_u32(valid) == 0) return c;
    const __m512 kept = _mm512_maskz_mov_ps(valid, mag);
    // The low 8 lanes, by masked extracts: GCC 12's casts pass an undefined vector through and warn.
    const __m256 low = _mm256_castpd_ps(_mm512_mask_extractf64x4_pd(_mm256_setzero_pd(), 0xf, _mm512_castps_pd(kept), 0));
    __m128 m = _mm_max_ps(_mm256_castps256_ps128(low), _mm256_extractf128_ps(low, 1));
    m = _mm_max_ps(m, _mm_movehl_ps(m, m));
    m = _mm_max_ss(m, _mm_shuffle_ps(m, m, 1));
    const __mmask16 tied = _mm512_mask_cmp_ps_mask(valid, kept, _mm512_set1_ps(_mm_cvtss_f32(m)), _CMP_EQ_OQ);
    c.slot = mostRecentIn(_cvtmask16_u32(tied), lastUsed, 8);
    c.strength = values[c.slot];
    return c;
}
#endif

// Where one block's choices go, copied out of the LaneRun into locals: the stores of a choice cannot
// alias them, so nothing is reloaded between one NPC's choice and the next.
struct Recorder {
    BehaviorChoice* dense = nullptr;  // the block buffer (dense output), or null
    ActiveChoice* list = nullptr;     // the NPCs' lists (compact output), or null
    int* listCount = nullptr;
    std::size_t behaviors = 0;
    const Tick* recency = nullptr;    // the block's first NPC's recency, or null
    std::size_t slots = 0;
    Recorder(const LaneRun& run, const Block& blk)
        : dense(run.dense ? run.choices : nullptr), list(run.list), listCount(run.listCount),
          behaviors(static_cast<std::size_t>(run.behaviors)),
          recency(run.batch->lastUsed != nullptr ? run.batch->lastUsed + static_cast<std::size_t>(blk.first) * static_cast<std::size_t>(run.slots) : nullptr),
          slots(static_cast<std::size_t>(run.slots)) {}
    const Tick* recencyOf(int k) const { return recency != nullptr ? recency + static_cast<std::size_t>(k) * slots : nullptr; }
    // NPC k's choice for a behavior, into the block buffer and/or the NPC's list.
    void operator()(int k, int behavior, BehaviorChoice c) const {
        if (dense != nullptr) dense[static_cast<std::size_t>(k) * behaviors + static_cast<std::size_t>(behavior)] = c;
        if (list != nullptr) {
            // Written always, kept when active (strengths that summed to 0 leave no choice): no branch to
            // mispredict. Each behavior is recorded once per NPC, so a list never passes `behaviors` entries.
            int& n = listCount[k];
            list[static_cast<std::size_t>(k) * behaviors + static_cast<std::size_t>(n)] = ActiveChoice{behavior, c};
            n += c.active() ? 1 : 0;
        }
    }
};

// The sole node reaching a behavior picks its slots here: the behavior's strength is this node's on the
// slots that fire (0 + s = s), so its choice needs no row. NPC k's entry of `own` is at own + k * step.
void chooseDirect(const LaneRun& run, const Block& blk, const float* own, std::size_t step, int behavior, std::uint64_t npcs) {
    const Recorder record(run, blk);
    const std::uint8_t* const fire = blk.fire;
    if (step == 0) {
        // A constant row: every slot that fires holds the one strength (not 0: it fired), so all are tied
        // and the most recent wins, with no magnitudes to compare.
        const float strength = own[0];
        for (; npcs != 0; npcs &= npcs - 1) {
            const int k = std::countr_zero(npcs);
            record(k, behavior, BehaviorChoice{mostRecentIn(fire[k], record.recencyOf(k), run.slots), strength});
        }
        return;
    }
    for (; npcs != 0; npcs &= npcs - 1) {
        const int k = std::countr_zero(npcs);
        const std::size_t lane = static_cast<std::size_t>(k) * step;
#if DEIXIS_LANES_ISA == 3
        record(k, behavior, bestInLanes(own + lane, fire[k], record.recencyOf(k)));
#else
        const V8 s = V8::load(own + lane).select(fire[k]);
        record(k, behavior, bestIn(s, own + lane, record.recencyOf(k), run.slots));
#endif
    }
}

// One node for the NPCs that received strength on it (goals.hpp): its signs per NPC, then where each slot's
// strength goes -- nothing (satisfied), the first unsatisfied precondition, or the behavior -- decided for
// the whole block at once in byte columns, then one float addition per NPC and destination it reaches.
// The row is left as it is: its NPC word is 0, so the next block reads none of its entries.
void propagate(const LaneRun& run, const Block& blk, const LaneNode& node) {
    const std::uint64_t todo = run.npcsOf[node.row];
    if (todo == 0) return;
    run.npcsOf[node.row] = 0;
    const bool constant = run.constant[node.row] != 0;
    float* const own = constant ? constantOf(run, node.row) : rowOf(run, node.row);
    const std::size_t step = constant ? 0 : 8;
    const B64 zero = B64::splat(0);
    B64 positive = zero;
    B64 negative = zero;
    if (constant) {
        // One strength on the active slots: its sign is theirs (a 0 has none).
        run.constant[node.row] = 0;
        const B64 active = B64::load(blk.activeOf(node.row));
        if (own[0] > 0.0f) positive = active;
        else if (own[0] < 0.0f) negative = active;
    } else if (node.sign != 0 && run.batch->hostGoals == nullptr) {
        (node.sign > 0 ? positive : negative) = B64::load(blk.activeOf(node.row));
    } else if (std::popcount(todo) > kGoalLaneBlock / 2) {
        // Most NPCs hold strength: every entry's signs, with no bit scan (a stale entry's are dropped).
#if DEIXIS_LANES_ISA == 3
        alignas(64) std::uint8_t todoColumn[64];
        npcColumn(todo, todoColumn);
        for (int k = 0; k < kGoalLaneBlock; k += 2) {
            const __m512 s = _mm512_load_ps(own + static_cast<std::size_t>(k) * 8);
            const __mmask16 held = columnPair(todoColumn, k);
            const auto pos = static_cast<std::uint16_t>(_mm512_mask_cmp_ps_mask(held, s, _mm512_setzero_ps(), _CMP_GT_OQ));
            const auto neg = static_cast<std::uint16_t>(_mm512_mask_cmp_ps_mask(held, s, _mm512_setzero_ps(), _CMP_LT_OQ));
            std::memcpy(blk.pos + k, &pos, 2);  // NPC k's slots in the low byte, k + 1's in the high one
            std::memcpy(blk.neg + k, &neg, 2);
        }
#else
        for (int k = 0; k < kGoalLaneBlock; ++k) {
            const V8 s = V8::load(own + static_cast<std::size_t>(k) * 8);
            const unsigned held = heldBy(todo, k);
            blk.pos[k] = static_cast<std::uint8_t>(s.positive() & held);
            blk.neg[k] = static_cast<std::uint8_t>(s.negative() & held);
        }
#endif
        positive = B64::load(blk.pos);
        negative = B64::load(blk.neg);
        zero.store(blk.pos);
        zero.store(blk.neg);
    } else {
        for (std::uint64_t t = todo; t != 0; t &= t - 1) {
            const int k = std::countr_zero(t);
            const V8 s = V8::load(own + static_cast<std::size_t>(k) * 8);
            blk.pos[k] = static_cast<std::uint8_t>(s.positive());
            blk.neg[k] = static_cast<std::uint8_t>(s.negative());
        }
        positive = B64::load(blk.pos);
        negative = B64::load(blk.neg);
        zero.store(blk.pos);
        zero.store(blk.neg);
    }
    zero.store(blk.activeOf(node.row));
    const B64 holds = B64::load(blk.column(node.predicate));
    B64 pending = positive.without(holds);    // want P, P false: walk the preconditions
    const B64 undo = negative & holds;        // want not-P, P true: the behavior undoes it
    const LanePre* pre = run.program->pres.data() + node.firstPre;
    for (int i = 0; i < node.preCount && (todo & ~pending.zeroBits()) != 0; ++i) {
        const B64 q = B64::load(blk.column(pre[i].predicate));
        const B64 unsatisfied = pre[i].negated ? q : ~q;
        const B64 give = pending & unsatisfied;
        pending = pending.without(unsatisfied);
        if (pre[i].childRow < 0) continue;  // leads to no behavior: only its mask mattered
        const std::uint64_t npcs = ~give.zeroBits() & todo;
        if (npcs == 0) continue;  // give is 0 outside todo: no slot and no NPC to add
        give.store(blk.give);
        if (pre[i].negated)
            contribute<true>(run, blk, pre[i].childRow, own, step, npcs);
        else
            contribute<false>(run, blk, pre[i].childRow, own, step, npcs);
        // After the contribution: a constant child's entries were its strength on the slots active before.
        (B64::load(blk.activeOf(pre[i].childRow)) | give).store(blk.activeOf(pre[i].childRow));
    }
    if (node.behavior >= 0) {
        const B64 fire = pending | undo;
        fire.store(blk.fire);
        const int row = run.program->rows + node.behavior;
        const std::uint64_t npcs = ~fire.zeroBits() & todo;
        const std::uint64_t held = run.npcsOf[row];
        run.npcsOf[row] = held | npcs;  // for a sole source: which choices to reset after the block
        if (node.soleSource)
            chooseDirect(run, blk, own, step, node.behavior, npcs);
        else
            addSelected<false>(rowOf(run, row), own, step, blk.fire, npcs, held);
    }
}

// The compact output of a block: each NPC's list, in ascending behavior order (lists are filled in node
// order, then the summed behaviors: nearly sorted, and a few entries long; made sorted when the network
// allows it, LaneProgram::listsMadeSorted), after the previous NPC's. Only the active choices are written,
// not every behavior's.
void listActive(const LaneRun& run, const Block& blk) {
    const GoalBatch& batch = *run.batch;
    const std::size_t behaviors = static_cast<std::size_t>(run.behaviors);
    int listed = blk.first == 0 ? 0 : batch.activeEnd[blk.first - 1];
    for (int k = 0; k < blk.count; ++k) {
        ActiveChoice* const mine = run.list + static_cast<std::size_t>(k) * behaviors;
        const int n = run.listCount[k];
        if (!run.program->listsMadeSorted) {
            for (int i = 1; i < n; ++i)
                for (int j = i; j > 0 && mine[j - 1].behavior > mine[j].behavior; --j) std::swap(mine[j - 1], mine[j]);
        }
        std::copy(mine, mine + n, batch.active + listed);
        listed += n;
        run.listCount[k] = 0;
        batch.activeEnd[blk.first + k] = listed;
    }
}

// Each block's choices are assembled in a buffer that stays in cache (all inactive between blocks) and
// copied out whole: the output is written once, front to back, instead of filled and then revisited.
void choices(const LaneRun& run, const Block& blk) {
    const GoalBatch& batch = *run.batch;
    const std::size_t behaviors = static_cast<std::size_t>(run.behaviors);
    BehaviorChoice* const buf = run.choices;
    const Recorder record(run, blk);
    for (int b = 0; b < run.behaviors; ++b) {
        if (run.program->soleBehavior[static_cast<std::size_t>(b)]) continue;  // chosen in propagate
        const int row = run.program->rows + b;
        float* const lanes = rowOf(run, row);
        for (std::uint64_t todo = run.npcsOf[row]; todo != 0; todo &= todo - 1) {
            const int k = std::countr_zero(todo);
            float* at = lanes + static_cast<std::size_t>(k) * 8;
#if DEIXIS_LANES_ISA == 3
            record(k, b, bestInLanes(at, 0xffu, record.recencyOf(k)));
#else
            record(k, b, bestIn(V8::load(at), at, record.recencyOf(k), run.slots));
#endif
        }
    }
    if (batch.choices != nullptr)
        V8::copyOut(batch.choices + static_cast<std::size_t>(blk.first) * behaviors, buf,
                    static_cast<std::size_t>(blk.count) * behaviors, run.streamChoices);
    if (run.list != nullptr) listActive(run, blk);
    for (int b = 0; b < run.behaviors; ++b) {
        const int row = run.program->rows + b;
        if (run.dense)
            for (std::uint64_t todo = run.npcsOf[row]; todo != 0; todo &= todo - 1)
                buf[static_cast<std::size_t>(std::countr_zero(todo)) * behaviors + static_cast<std::size_t>(b)] = BehaviorChoice{};
        run.npcsOf[row] = 0;
    }
}


void runBlocks(const LaneRun& run) {
    const int npcs = run.batch->npcs;
    for (int first = 0; first < npcs; first += kGoalLaneBlock) {
        const Block blk = makeBlock(run, first, std::min(kGoalLaneBlock, npcs - first));
        if (run.batch->hostGoals != nullptr) hostGoals(run, blk);
        assertions(run, blk);
        for (const LaneNode& node : run.program->nodes) propagate(run, blk, node);
        choices(run, blk);
    }
}

}  // namespace DEIXIS_LANES_NS
