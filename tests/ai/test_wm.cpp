// WorkingMemoryPool tests: appraisal loading, LRU by behavior target, pinning, change events, determinism.
#include <catch2/catch.hpp>

#include <vector>

#include "deixis/ai/functions.hpp"
#include "deixis/ai/working_memory.hpp"

using namespace deixis::ai;

namespace {

WorkingMemoryPool pool(int npcs, int slots, float minWorth = 0.1f) {
    WorkingMemoryDef def;
    def.npcs = npcs;
    def.slots = slots;
    def.minWorth = minWorth;
    return WorkingMemoryPool(def);
}

std::vector<Handle> handles(const WorkingMemoryPool& wm, int npc) {
    std::vector<Handle> out;
    for (int s = 0; s < wm.slots(); ++s) out.push_back(wm.handle(npc, s));
    return out;
}

}  // namespace

TEST_CASE("Objects worth a slot load into empty slots in order, unworthy ones are ignored", "[wm]") {
    WorkingMemoryPool wm = pool(2, 4);
    const std::vector<Appraisal> seen = {{101, 0.95f, 0.0f}, {102, 0.0f, 0.05f}, {103, 0.0f, -0.9f}, {0, 1.0f, 0.0f}};
    const OfferResult r = wm.offer(0, seen, 10);
    CHECK(r.loaded == 2);
    CHECK(r.evicted == 0);
    CHECK(handles(wm, 0) == std::vector<Handle>{101, 103, 0, 0});  // the chaser (valence -0.9) is tracked
    CHECK(wm.find(0, 103) == 1);
    CHECK(wm.find(0, 102) == -1);
    CHECK(wm.find(0, 0) == -1);
    CHECK(wm.occupied(0) == 0b11);
    CHECK(wm.lastUsed(0, 1) == 10);
    CHECK(wm.valence(0, 1) == -0.9f);
    CHECK(handles(wm, 1) == std::vector<Handle>{0, 0, 0, 0});  // NPCs are independent

    SECTION("offering again refreshes the appraisal and keeps the slot") {
        const std::vector<Appraisal> again = {{103, 0.2f, -0.1f}};
        const OfferResult r2 = wm.offer(0, again, 11);
        CHECK(r2.refreshed == 1);
        CHECK(r2.loaded == 0);
        CHECK(wm.find(0, 103) == 1);
        CHECK(wm.interest(0, 1) == 0.2f);
        CHECK(wm.lastUsed(0, 1) == 10);  // being seen is not being used as a target
    }
}

TEST_CASE("A full memory replaces the slot least recently used as a behavior target", "[wm]") {
    WorkingMemoryPool wm = pool(1, 3);
    wm.offer(0, std::vector<Appraisal>{{1, 1, 0}, {2, 1, 0}, {3, 1, 0}}, 0);
    wm.markUsed(0, 0, 5);  // goto targeted object 1
    wm.markUsed(0, 2, 7);  // gaze targeted object 3
    wm.acknowledge(0);

    const OfferResult r = wm.offer(0, std::vector<Appraisal>{{4, 1, 0}}, 8);
    CHECK(r.loaded == 1);
    CHECK(r.evicted == 1);
    CHECK(handles(wm, 0) == std::vector<Handle>{1, 4, 3});  // object 2 was never a target
    CHECK(wm.changed(0) == 0b010);                          // the host must clear slot 1's facts

    wm.offer(0, std::vector<Appraisal>{{5, 1, 0}}, 9);
    CHECK(handles(wm, 0) == std::vector<Handle>{5, 4, 3});  // object 1 (used at 5) was now the oldest

    SECTION("ties go to the lowest slot index") {
        WorkingMemoryPool t = pool(1, 3);
        t.offer(0, std::vector<Appraisal>{{1, 1, 0}, {2, 1, 0}, {3, 1, 0}}, 4);
        t.offer(0, std::vector<Appraisal>{{9, 1, 0}}, 5);
        CHECK(handles(t, 0) == std::vector<Handle>{9, 2, 3});
    }
}

TEST_CASE("Objects seen in the same offer are never evicted by it: no thrashing with more objects than slots", "[wm]") {
    WorkingMemoryPool wm = pool(1, 4);
    std::vector<Appraisal> crowd;
    for (Handle h = 1; h <= 10; ++h) crowd.push_back({h, 0.1f * static_cast<float>(h), 0.0f});
    const OfferResult first = wm.offer(0, crowd, 0);
    CHECK(first.loaded == 4);
    CHECK(first.dropped == 6);
    CHECK(handles(wm, 0) == std::vector<Handle>{10, 9, 8, 7});  // most worth-while first
    for (Tick t = 1; t < 20; ++t) {
        const OfferResult r = wm.offer(0, crowd, t);
        CHECK(r.loaded == 0);
        CHECK(r.refreshed == 4);
    }
    CHECK(handles(wm, 0) == std::vector<Handle>{10, 9, 8, 7});

    SECTION("an object that left the view gives its slot to a newcomer") {
        crowd.erase(crowd.begin() + 9);  // object 10 is gone
        const OfferResult r = wm.offer(0, crowd, 20);
        CHECK(r.loaded == 1);
        CHECK(handles(wm, 0) == std::vector<Handle>{6, 9, 8, 7});
    }
    SECTION("equal worth keeps the host's candidate order, and a duplicate counts once") {
        WorkingMemoryPool t = pool(1, 2);
        const std::vector<Appraisal> same = {{30, 0.5f, 0}, {20, 0.5f, 0}, {30, 0.5f, 0}, {10, 0.5f, 0}};
        t.offer(0, same, 0);
        CHECK(handles(t, 0) == std::vector<Handle>{30, 20});
    }
}

TEST_CASE("Pinned slots are never evicted, when everything is pinned newcomers are dropped", "[wm]") {
    WorkingMemoryPool wm = pool(1, 2);
    const int chair = wm.load(0, 77, 0, true);  // a higher level asserted "sit on chair 77"
    CHECK(chair == 0);
    CHECK(wm.pinned(0) == 0b01);
    wm.offer(0, std::vector<Appraisal>{{1, 1, 0}}, 1);
    wm.offer(0, std::vector<Appraisal>{{2, 1, 0}}, 100);  // chair is the oldest, but pinned
    CHECK(handles(wm, 0) == std::vector<Handle>{77, 2});
    wm.pin(0, 1);
    const OfferResult r = wm.offer(0, std::vector<Appraisal>{{3, 1, 0}}, 101);
    CHECK(r.loaded == 0);
    CHECK(r.dropped == 1);
    CHECK(wm.load(0, 4, 102) == -1);
    CHECK(handles(wm, 0) == std::vector<Handle>{77, 2});
    wm.unpin(0, 0);
    CHECK(wm.load(0, 4, 103) == 0);
    CHECK(wm.pinned(0) == 0b10);
    CHECK(wm.load(0, 2, 104) == 1);  // already there: same slot, marked used
    CHECK(wm.lastUsed(0, 1) == 104);
}

TEST_CASE("forget and clear empty slots and report the change", "[wm]") {
    WorkingMemoryPool wm = pool(3, 8);
    wm.offer(2, std::vector<Appraisal>{{5, 1, 0}, {6, 1, 0}, {7, 1, 0}}, 0);
    CHECK(wm.changed(2) == 0b111);
    wm.acknowledge(2);
    CHECK(wm.changed(2) == 0);
    wm.pin(2, 1);
    wm.forget(2, 1);
    CHECK(wm.handle(2, 1) == 0);
    CHECK(wm.pinned(2) == 0);
    CHECK(wm.changed(2) == 0b010);
    wm.forget(2, 4);  // already empty: no event
    CHECK(wm.changed(2) == 0b010);
    wm.clear(2);
    CHECK(wm.occupied(2) == 0);
    CHECK(wm.changed(2) == 0b111);
    wm.pin(2, 3);  // empty slots cannot be pinned
    CHECK(wm.pinned(2) == 0);
    wm.markUsed(2, 99, 5);  // out of range: ignored
    wm.resize(5);
    CHECK(wm.npcs() == 5);
    CHECK(wm.occupied(4) == 0);
}

TEST_CASE("64 slots use the whole mask word", "[wm]") {
    WorkingMemoryPool wm = pool(1, 64);
    std::vector<Appraisal> many;
    for (Handle h = 1; h <= 64; ++h) many.push_back({h, 1, 0});
    CHECK(wm.offer(0, many, 0).loaded == 64);
    CHECK(wm.occupied(0) == ~SlotMask{0});
    CHECK(wm.find(0, 64) == 63);
    CHECK(allSlots(64) == ~SlotMask{0});
    CHECK(allSlots(8) == 0xffu);
}

TEST_CASE("Per-slot functions: host-written values, cleared when the slot's object changes", "[wm]") {
    WorkingMemoryPool wm = pool(2, 4);
    FloatFunctions fn(2, 4, 2, -1.0f);  // distance, angle; -1 = unknown
    wm.offer(1, std::vector<Appraisal>{{9, 1, 0}, {8, 1, 0}}, 0);
    wm.acknowledge(1);
    fn.set(1, 0, 0, 3.5f);
    fn.set(1, 0, 1, 7.0f);
    fn.set(1, 1, 1, 0.25f);
    CHECK(fn.row(1)[1] == 7.0f);
    CHECK(fn.row(1)[4 + 1] == 0.25f);
    wm.forget(1, 1);
    fn.clearSlots(1, wm.changed(1));
    CHECK(fn.get(1, 0, 0) == 3.5f);
    CHECK(fn.get(1, 0, 1) == -1.0f);
    CHECK(fn.get(1, 1, 1) == -1.0f);
    CHECK(fn.get(0, 0, 0) == -1.0f);
}
