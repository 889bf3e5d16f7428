// Per-slot functions (the paper's Function<T>): host-written values such as distance or angle, per NPC and slot.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "deixis/ai/working_memory.hpp"

namespace deixis::ai {

/// `count` functions from working-memory objects to T, for many NPCs. Layout [npc][function][slot], so one
/// NPC's functions are contiguous (row(npc) is what GoalNetwork::evaluate reads, count*slots values).
/// The host writes them during sensing; when a slot's object changes (WorkingMemoryPool::changed) it
/// calls clearSlot so the new object does not inherit the old one's distance.
template <typename T>
class SlotFunctions {
public:
    SlotFunctions() = default;
    /// `count` functions for `npcs` NPCs of `slots` slots each, all values `initial`.
    SlotFunctions(int npcs, int slots, int count, T initial = T{})
        : npcs_(npcs), slots_(slots), count_(count), initial_(initial),
          values_(static_cast<std::size_t>(npcs) * static_cast<std::size_t>(slots) * static_cast<std::size_t>(count),
                  initial) {}

    int npcs() const { return npcs_; }
    int slots() const { return slots_; }
    int count() const { return count_; }

    /// Value of function f for the object in `slot` of NPC `npc`.
    T get(int npc, int f, int slot) const { return values_[index(npc, f, slot)]; }
    void set(int npc, int f, int slot, T value) { values_[index(npc, f, slot)] = value; }

    /// The count*slots values of one NPC ([function][slot]).
    const T* row(int npc) const { return values_.data() + index(npc, 0, 0); }
    T* row(int npc) { return values_.data() + index(npc, 0, 0); }

    /// Reset every function of one slot to the initial value (its object changed).
    void clearSlot(int npc, int slot) {
        for (int f = 0; f < count_; ++f) values_[index(npc, f, slot)] = initial_;
    }
    /// Reset the slots in `mask` (typically WorkingMemoryPool::changed(npc)).
    void clearSlots(int npc, SlotMask mask) {
        for (int s = 0; s < slots_; ++s)
            if ((mask >> s) & 1u) clearSlot(npc, s);
    }

private:
    std::size_t index(int npc, int f, int slot) const {
        return (static_cast<std::size_t>(npc) * static_cast<std::size_t>(count_) + static_cast<std::size_t>(f)) *
                   static_cast<std::size_t>(slots_) +
               static_cast<std::size_t>(slot);
    }

    int npcs_ = 0;
    int slots_ = kDefaultSlots;
    int count_ = 0;
    T initial_{};
    std::vector<T> values_;
};

/// Float functions are the ones goals read (a goal's strength scaled by e.g. interest or 1/distance).
using FloatFunctions = SlotFunctions<float>;

}  // namespace deixis::ai
