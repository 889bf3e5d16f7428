// The tick, read top to bottom: input, sense, think, act, physics, game mechanics, hash.
#include "sim/simulation.hpp"

namespace deixis::game {

const char* tickPhaseName(TickPhase phase) {
    static constexpr const char* kNames[kTickPhaseCount] = {"input", "sense", "think", "act", "physics", "mechanics", "hash"};
    return kNames[static_cast<int>(phase)];
}

Simulation::Simulation(const Level& level, std::shared_ptr<const BrainSet> brains, NpcOptions options, int players)
    : brains_(brains ? std::move(brains) : std::make_shared<const BrainSet>()),
      world_(std::make_unique<World>(level, players)),
      npcs_(std::make_unique<NpcSystem>(*world_, brains_, options)) {
    for (const HeroRow& hero : world_->heroes()) stats_.heroes.push_back({hero.entity});
    lastHash_ = stateHash();
}

Simulation::~Simulation() = default;

int Simulation::joinPlayer() {
    if (world_->tickCount() == 0) return -1;
    const int player = world_->joinPlayer();
    if (player < 0) return -1;
    stats_.heroes.push_back({world_->hero(player).id});
    npcs_->heroesChanged(*world_);
    return player;
}

std::uint64_t Simulation::tick(TickInput input, TickObserver* observer) {
    PlayerInputs inputs{};
    inputs[0] = input;
    return tickPlayers(inputs, observer);
}

std::uint64_t Simulation::tickPlayers(const PlayerInputs& inputs, TickObserver* observer) {
    if (world_->outcome() != Outcome::Running) return lastHash_;
    auto done = [observer](TickPhase p) {
        if (observer) observer->phaseDone(p);
    };
    world_->beginTick();
    world_->applyInputs(inputs);  // the heroes move, fire, push
    done(TickPhase::Input);
    npcs_->sense(*world_);      // perception into working memory, sensor masks
    done(TickPhase::Sense);
    npcs_->think(*world_);           // rules to closure, goals -> each behavior's target
    done(TickPhase::Think);
    npcs_->act(*world_);        // arbitration -> steering, loot, broken ice
    done(TickPhase::Act);
    world_->physics(npcs_->pool());  // level of detail, b2World::Step
    done(TickPhase::Physics);
    world_->mechanics();        // contacts, damage, pickups, doors, sliding ice, timers, the outcome
    npcs_->track(*world_);      // the tick's births and deaths, from the world's events
    stats_.count(world_->events(), world_->tickCount());
    done(TickPhase::Mechanics);
    lastHash_ = stateHash();
    done(TickPhase::Hash);
    return lastHash_;
}

void Simulation::replaceBrains(std::shared_ptr<const BrainSet> brains) {
    if (!brains) return;
    for (int k = 0; k < kMonsterKindCount; ++k) {
        const auto& def = brains->kinds[static_cast<std::size_t>(k)];
        if (def && def != brains_->kinds[static_cast<std::size_t>(k)]) npcs_->replaceBrain(def);
    }
    brains_ = std::move(brains);
}

void Simulation::hashMindsInto(Hasher& h) const {
    npcs_->hashInto(h);
    h.i32(stats_.lootStolen);
    h.i32(stats_.blocksBroken);
}

std::uint64_t Simulation::stateHash() const {
    Hasher h;
    world_->hashInto(h, npcs_->pool());
    hashMindsInto(h);
    return h.value();
}

std::uint64_t Simulation::stateHashUncached() const {
    Hasher h;
    world_->hashIntoUncached(h);
    hashMindsInto(h);
    return h.value();
}

}  // namespace deixis::game
