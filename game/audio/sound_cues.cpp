// The mapping from WorldEvents to effects: which event sounds like what, and where it sits in the stereo.
#include "audio/sound_cues.hpp"

#include <algorithm>
#include <array>
#include <optional>

namespace deixis::audio {

namespace {

using game::Cause;
using game::EntityKind;
using game::EventKind;
using game::WorldEvent;

/// The effect an event plays, if any. `killed`: the subject also died this tick (its hit is not heard).
std::optional<Effect> effectOf(const WorldEvent& e, bool killed) {
    switch (e.kind) {
        case EventKind::Spawned:
            if (e.cause == Cause::Fired) return Effect::Fire;
            return std::nullopt;
        case EventKind::DamageDealt:
            if (e.subjectKind == EntityKind::Hero)
                return e.cause == Cause::Drain ? std::nullopt : std::optional(Effect::HeroHurt);  // the drain ticks each second
            if ((e.subjectKind == EntityKind::Monster || e.subjectKind == EntityKind::Generator) && !killed) return Effect::Hit;
            return std::nullopt;
        case EventKind::Died:
            switch (e.subjectKind) {
                case EntityKind::Hero: return Effect::Death;
                case EntityKind::Monster:  // a ghost that spent itself on the hero is heard as the hurt
                    return e.cause == Cause::Ghost ? std::nullopt : std::optional(Effect::MonsterDeath);
                case EntityKind::Generator: return Effect::GeneratorDestroyed;
                case EntityKind::Door: return e.cause == Cause::Opened ? std::optional(Effect::Door) : std::nullopt;
                case EntityKind::Key: return e.cause == Cause::PickedUp ? std::optional(Effect::Key) : std::nullopt;
                case EntityKind::Treasure:
                case EntityKind::Food:
                case EntityKind::Potion: return e.cause == Cause::PickedUp ? std::optional(Effect::Pickup) : std::nullopt;
                default: return std::nullopt;
            }
        case EventKind::BlockPushed:
        case EventKind::LootTaken: return std::nullopt;
    }
    return std::nullopt;
}

}  // namespace

float SoundCues::panOf(const game::World& world, float x) {
    const float width = static_cast<float>(std::max(1, world.width()));
    const float half = std::min(width * 0.5f, kMaxHalfView);
    float centre = width * 0.5f;
    const game::HeroView hero = world.hero();
    if (half < width * 0.5f && hero.alive) centre = std::clamp(hero.position.x, half, width - half);
    return std::clamp((x - centre) / half, -1.0f, 1.0f) * 0.75f;
}

void SoundCues::map(const game::World& world, std::vector<Cue>& out) {
    const std::uint32_t tick = world.tickCount();
    if (tick <= lastTick_) *this = SoundCues{};  // a new run: forget the old one's outcome and warning
    lastTick_ = tick;

    std::array<bool, kEffectCount> played{};
    const auto play = [&](Effect effect, float x) {
        if (played[static_cast<int>(effect)]) return;
        played[static_cast<int>(effect)] = true;
        out.push_back({effect, panOf(world, x), 1.0f});
    };
    const std::vector<WorldEvent>& events = world.events();
    for (const WorldEvent& e : events) {
        bool killed = false;
        if (e.kind == EventKind::DamageDealt)  // a lethal blow reports damage, then the death: hear the death
            killed = std::any_of(events.begin(), events.end(),
                                 [&](const WorldEvent& d) { return d.kind == EventKind::Died && d.subject == e.subject; });
        if (const std::optional<Effect> effect = effectOf(e, killed)) play(*effect, e.position.x);
    }

    const game::HeroView hero = world.hero();
    const game::Outcome outcome = world.outcome();
    if (outcome != lastOutcome_) {
        if (outcome == game::Outcome::Completed) play(Effect::LevelComplete, hero.position.x);
        if (outcome == game::Outcome::TimeUp) play(Effect::Death, hero.position.x);  // a lost run sounds as one
        lastOutcome_ = outcome;
    }
    // Low health: on falling below the threshold, then every few seconds while it stays there.
    const float threshold = static_cast<float>(world.params().heroHealth) * kLowHealthFraction;
    const bool low = hero.alive && outcome == game::Outcome::Running && static_cast<float>(hero.health) < threshold;
    if (low && (!low_ || tick - lowSoundedAt_ >= kLowHealthRepeatTicks)) {
        play(Effect::LowHealth, hero.position.x);
        lowSoundedAt_ = tick;
    }
    low_ = low;
}

}  // namespace deixis::audio
