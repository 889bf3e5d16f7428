// WorkingMemoryPool: appraisal-driven loading, LRU-by-target replacement, pins and change events.
#include "deixis/ai/working_memory.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace deixis::ai {

namespace {

SlotMask bit(int slot) { return SlotMask{1} << slot; }

float worthOf(const Appraisal& a) { return std::fabs(a.interest) + std::fabs(a.valence); }

}  // namespace

WorkingMemoryPool::WorkingMemoryPool(const WorkingMemoryDef& def)
    : slots_(std::clamp(def.slots, 1, kMaxSlots)), minWorth_(def.minWorth) {
    resize(def.npcs);
}

void WorkingMemoryPool::resize(int npcs) {
    npcs_ = std::max(npcs, 0);
    const std::size_t n = static_cast<std::size_t>(npcs_);
    const std::size_t cells = n * static_cast<std::size_t>(slots_);
    handles_.resize(cells, 0);
    lastUsed_.resize(cells, 0);
    interest_.resize(cells, 0.0f);
    valence_.resize(cells, 0.0f);
    occupied_.resize(n, 0);
    pinned_.resize(n, 0);
    changed_.resize(n, 0);
}

int WorkingMemoryPool::find(int npc, Handle handle) const {
    if (handle == 0) return -1;
    const Handle* row = handleRow(npc);
    for (int s = 0; s < slots_; ++s)
        if (row[s] == handle) return s;
    return -1;
}

int WorkingMemoryPool::victim(int npc, SlotMask protectedSlots) const {
    const std::size_t n = static_cast<std::size_t>(npc);
    const SlotMask all = allSlots(slots_);
    const SlotMask empty = ~occupied_[n] & all;
    if (empty != 0) return std::countr_zero(empty);  // an empty slot costs nobody anything
    SlotMask candidates = occupied_[n] & ~pinned_[n] & ~protectedSlots & all;
    int best = -1;
    Tick bestTick = 0;
    const Tick* row = lastUsedRow(npc);
    // Ascending slot order with a strict comparison: ties go to the lowest slot index.
    for (; candidates != 0; candidates &= candidates - 1) {
        const int s = std::countr_zero(candidates);
        if (best < 0 || row[s] < bestTick) {
            best = s;
            bestTick = row[s];
        }
    }
    return best;
}

void WorkingMemoryPool::place(int npc, int slot, Handle handle, Tick tick, float interest, float valence) {
    const std::size_t i = index(npc, slot);
    const std::size_t n = static_cast<std::size_t>(npc);
    handles_[i] = handle;
    lastUsed_[i] = tick;  // loading counts as a use: one LRU generation of grace
    interest_[i] = interest;
    valence_[i] = valence;
    occupied_[n] |= bit(slot);
    pinned_[n] &= ~bit(slot);
    changed_[n] |= bit(slot);
}

OfferResult WorkingMemoryPool::offer(int npc, std::span<const Appraisal> candidates, Tick tick) {
    OfferResult result;
    SlotMask seen = 0;  // slots whose object is among this tick's candidates: this call never evicts them

    // Newcomers worth a slot, best first. At most `slots_` of them can be loaded by one call (each load
    // fills and protects a distinct slot), so a bounded sorted list suffices and nothing allocates.
    int top[kMaxSlots];
    float topWorth[kMaxSlots];
    int topCount = 0;
    int newcomers = 0;

    for (std::size_t c = 0; c < candidates.size(); ++c) {
        const Appraisal& a = candidates[c];
        if (a.handle == 0) continue;
        const int s = find(npc, a.handle);
        if (s >= 0) {
            const std::size_t i = index(npc, s);
            interest_[i] = a.interest;
            valence_[i] = a.valence;
            seen |= bit(s);
            ++result.refreshed;
            continue;
        }
        const float worth = worthOf(a);
        if (!(worth >= minWorth_)) continue;  // also rejects NaN appraisals
        // A handle offered twice counts once, with its better appraisal.
        int dup = -1;
        for (int k = 0; k < topCount; ++k)
            if (candidates[static_cast<std::size_t>(top[k])].handle == a.handle) dup = k;
        if (dup >= 0) {
            if (worth <= topWorth[dup]) continue;
            for (int k = dup; k + 1 < topCount; ++k) {
                top[k] = top[k + 1];
                topWorth[k] = topWorth[k + 1];
            }
            --topCount;
        } else {
            ++newcomers;
        }
        // Insert after every entry of greater or equal worth: equal worth keeps the host's order.
        int at = topCount;
        while (at > 0 && topWorth[at - 1] < worth) --at;
        if (at >= slots_) continue;
        const int end = std::min(topCount, slots_ - 1);
        for (int k = end; k > at; --k) {
            top[k] = top[k - 1];
            topWorth[k] = topWorth[k - 1];
        }
        top[at] = static_cast<int>(c);
        topWorth[at] = worth;
        topCount = std::min(topCount + 1, slots_);
    }

    for (int k = 0; k < topCount; ++k) {
        const Appraisal& a = candidates[static_cast<std::size_t>(top[k])];
        const int s = victim(npc, seen);
        if (s < 0) break;
        if ((occupied_[static_cast<std::size_t>(npc)] >> s) & 1u) ++result.evicted;
        place(npc, s, a.handle, tick, a.interest, a.valence);
        seen |= bit(s);
        ++result.loaded;
    }
    result.dropped = newcomers - result.loaded;
    return result;
}

int WorkingMemoryPool::load(int npc, Handle handle, Tick tick, bool pinIt) {
    if (handle == 0) return -1;
    int s = find(npc, handle);
    if (s >= 0) {
        lastUsed_[index(npc, s)] = tick;  // a higher level attending to it is a use
    } else {
        s = victim(npc, 0);
        if (s < 0) return -1;
        place(npc, s, handle, tick, 0.0f, 0.0f);
    }
    if (pinIt) pin(npc, s);
    return s;
}

void WorkingMemoryPool::markUsed(int npc, int slot, Tick tick) {
    if (slot < 0 || slot >= slots_) return;
    if (((occupied_[static_cast<std::size_t>(npc)] >> slot) & 1u) == 0) return;
    lastUsed_[index(npc, slot)] = tick;
}

void WorkingMemoryPool::pin(int npc, int slot) {
    if (slot < 0 || slot >= slots_) return;
    const std::size_t n = static_cast<std::size_t>(npc);
    pinned_[n] |= bit(slot) & occupied_[n];
}

void WorkingMemoryPool::unpin(int npc, int slot) {
    if (slot < 0 || slot >= slots_) return;
    pinned_[static_cast<std::size_t>(npc)] &= ~bit(slot);
}

void WorkingMemoryPool::forget(int npc, int slot) {
    if (slot < 0 || slot >= slots_) return;
    const std::size_t n = static_cast<std::size_t>(npc);
    const std::size_t i = index(npc, slot);
    if ((occupied_[n] >> slot) & 1u) changed_[n] |= bit(slot);
    handles_[i] = 0;
    lastUsed_[i] = 0;
    interest_[i] = 0.0f;
    valence_[i] = 0.0f;
    occupied_[n] &= ~bit(slot);
    pinned_[n] &= ~bit(slot);
}

void WorkingMemoryPool::clear(int npc) {
    for (int s = 0; s < slots_; ++s) forget(npc, s);
}

}  // namespace deixis::ai
