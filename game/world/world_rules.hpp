// The game's rules, one room each (private to game/world): the hero, damage, pickups, doors, generators, ice.
#pragma once

#include <cstdint>

#include "core/task_pool.hpp"
#include "core/tick_input.hpp"
#include "world_state.hpp"

namespace deixis::game::rules {

// rules_hero.cpp: what a player's command does, and how a hero's run goes on or ends.
/// Velocity (bounded acceleration toward the stick), facing, firing, pushing.
void heroInput(WorldState& w, HeroRow& hero, TickInput input);
/// Potion time, the slow drain, death and the exit; the run's outcome.
void updateHeroes(WorldState& w);

// rules_damage.cpp: who hurts whom.
/// The bolts' begin-contacts of the last step, in id order: monsters, generators and eggs they hit.
void boltHits(WorldState& w);
/// A monster loses hit points; at zero it dies (score to the hero) and drops what it carried.
void damageMonster(WorldState& w, std::uint32_t monster, std::int32_t damage, Cause cause, EventActor by);
/// A hero loses hit points; the cause is remembered for a death this tick.
void hurtHero(WorldState& w, HeroRow& hero, std::int32_t damage, Cause cause, EventActor by);

// rules_pickups.cpp: everything touching a hero after the step (melee, items, doors), by id.
void heroTouches(WorldState& w, HeroRow& hero);

// rules_doors.cpp
/// A key opens the whole connected door (4-neighbour run of door tiles), as in Gauntlet.
void openDoor(WorldState& w, std::uint32_t door, EventActor by);

// rules_generators.cpp: everything with a timer, in slot order.
/// Bolts fizzle, generators spawn, eggs hatch, monsters rearm.
void updateTimers(WorldState& w);

// rules_ice.cpp: Pengo's ice.
/// The hero shoves the block ahead of it: it slides, or shatters when wedged.
void pushBlock(WorldState& w, HeroRow& hero);
/// Sliding blocks crush monsters and eggs, stop at walls, other blocks or a hero.
void updateBlocks(WorldState& w);

// rules_lod.cpp: simulation level of detail (lod_radius; docs/architecture.md, "Simulation level of detail").
/// Before the step: monsters beyond lod_radius + kLodHysteresis of every hero leave it (kFlagLod),
/// those within lod_radius rejoin it. Does nothing when lod_radius is 0. With a pool the distances
/// are measured in its parts; the bodies change on this thread, in slot order.
void updateLod(WorldState& w, TaskPool* pool);
/// The Box2D step (PhysicsBridge::solve) and, after it on one thread or beside it on a pool, every
/// monster out of the step moving by its velocity, stopped by the grid. The two touch disjoint state
/// (those monsters have no bodies; each writes only its own row), so on a pool the caller solves while
/// the other threads take the moves in chunks, then takes what is left: any thread count, one result.
void solveBesideLodMoves(WorldState& w, TaskPool* pool);

/// The 4-way direction (E, N, W, S) nearest to a facing vector; horizontal wins ties.
Direction cardinal(Vec2 facing);
/// The cell step of a 4-way direction.
CellPos cardinalStep(Direction d);

}  // namespace deixis::game::rules
