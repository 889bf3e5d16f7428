// The synth (envelopes end in silence, nothing clips, the same every time) and the mixer (voice limit,
// mute, volume, scheduled starts) as a user would hear them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

#include "audio/mixer.hpp"
#include "audio/synth.hpp"

using namespace deixis::audio;

namespace {

constexpr int kRate = 48000;

int peak(const std::vector<std::int16_t>& s, std::size_t from = 0, std::size_t to = SIZE_MAX) {
    int p = 0;
    for (std::size_t i = from; i < std::min(to, s.size()); ++i) p = std::max(p, std::abs(static_cast<int>(s[i])));
    return p;
}

std::vector<std::int16_t> mix(Mixer& m, std::size_t frames) {
    std::vector<std::int16_t> out(2 * frames);
    m.render(out.data(), frames);
    return out;
}

}  // namespace

TEST_CASE("every effect is audible, ends in silence and never clips", "[audio][synth]") {
    const SoundBank bank(kRate);
    for (int e = 0; e < kEffectCount; ++e) {
        const Effect effect = static_cast<Effect>(e);
        INFO(effectName(effect));
        const std::vector<std::int16_t>& s = bank.sound(effect);
        const SfxParams p = effectParams(effect);
        REQUIRE(s.size() > static_cast<std::size_t>(kRate / 50));  // longer than 20 ms
        CHECK(s.size() < static_cast<std::size_t>(kRate * 2));     // shorter than 2 s
        CHECK(peak(s) > 3000);                                     // clearly audible
        // No clipping: the peak stays within the recipe's volume, below int16's limits.
        CHECK(peak(s) <= static_cast<int>(p.volume * 32767.0f) + 1);
        CHECK(std::none_of(s.begin(), s.end(), [](std::int16_t v) { return v == 32767 || v <= -32767; }));
        // The envelope decays to nothing: the last sample is silent and the last 2 ms nearly so.
        CHECK(s.back() == 0);
        CHECK(peak(s, s.size() - kRate / 500) < 0.05 * peak(s));
        CHECK(s.front() == 0);  // the attack starts from silence too (no click)
    }
}

TEST_CASE("synthesis is deterministic and the noise has its own seed", "[audio][synth]") {
    for (int e = 0; e < kEffectCount; ++e) {
        const SfxParams p = effectParams(static_cast<Effect>(e));
        CHECK(synthesize(p, kRate) == synthesize(p, kRate));
    }
    SfxParams noisy = effectParams(Effect::MonsterDeath);
    const std::vector<std::int16_t> a = synthesize(noisy, kRate);
    noisy.seed += 1;
    CHECK(synthesize(noisy, kRate) != a);
    CHECK(SoundBank(44100).sound(Effect::Fire).size() < SoundBank(kRate).sound(Effect::Fire).size());
}

TEST_CASE("the mixer plays a cue at once, and silence when nothing plays", "[audio][mixer]") {
    const SoundBank bank(kRate);
    Mixer m(bank);
    CHECK(peak(mix(m, 1024)) == 0);
    REQUIRE(m.submit({Effect::Fire, 0, 1}));
    const std::vector<std::int16_t> out = mix(m, 1024);
    CHECK(peak(out) > 1000);
    CHECK(m.activeVoices() == 1);
    mix(m, bank.sound(Effect::Fire).size());  // it ends
    CHECK(m.activeVoices() == 0);
    CHECK(peak(mix(m, 1024)) == 0);
    CHECK(m.started() == 1);
}

TEST_CASE("a scheduled cue starts on its frame, a late one at once", "[audio][mixer]") {
    const SoundBank bank(kRate);
    Mixer m(bank);
    const std::size_t onset = static_cast<std::size_t>(
        std::find_if(bank.sound(Effect::Pickup).begin(), bank.sound(Effect::Pickup).end(), [](std::int16_t v) { return v != 0; }) -
        bank.sound(Effect::Pickup).begin());
    REQUIRE(m.submit({Effect::Pickup, 0, 1}, 1500));  // due in the second buffer
    const std::vector<std::int16_t> a = mix(m, 1024);
    CHECK(peak(a) == 0);
    const std::vector<std::int16_t> b = mix(m, 1024);
    const std::size_t first = static_cast<std::size_t>(std::find_if(b.begin(), b.end(), [](std::int16_t v) { return v != 0; }) - b.begin()) / 2;
    CHECK(1024 + first == 1500 + onset);
    CHECK(m.late() == 0);
    REQUIRE(m.submit({Effect::Pickup, 0, 1}, 100));  // long past
    CHECK(peak(mix(m, 256)) > 0);
    CHECK(m.late() == 1);
}

TEST_CASE("the voice limit steals the oldest voice", "[audio][mixer]") {
    const SoundBank bank(kRate);
    Mixer m(bank, 3);
    for (int i = 0; i < 5; ++i) REQUIRE(m.submit({Effect::Death, 0, 0.2f}));
    mix(m, 256);
    CHECK(m.activeVoices() == 3);
    CHECK(m.stolen() == 2);
    CHECK(m.started() == 5);
    // The two stolen were the first two: what still plays are the last three, which end together.
    mix(m, bank.sound(Effect::Death).size());
    CHECK(m.activeVoices() == 0);
}

TEST_CASE("many overlapping voices are summed without wrapping around", "[audio][mixer]") {
    const SoundBank bank(kRate);
    Mixer m(bank, Mixer::kMaxVoices);
    m.setVolume(1);
    for (int i = 0; i < Mixer::kMaxVoices; ++i) REQUIRE(m.submit({Effect::LevelComplete, 0, 1}));
    const std::vector<std::int16_t> out = mix(m, 4096);
    CHECK(m.activeVoices() == Mixer::kMaxVoices);
    // Square waves in phase: the sum saturates at the limit instead of wrapping to the other sign.
    CHECK(*std::max_element(out.begin(), out.end()) == 32767);
    CHECK(*std::min_element(out.begin(), out.end()) == -32767);
}

TEST_CASE("mute is silence, volume scales, pan moves a sound between the ears", "[audio][mixer]") {
    const SoundBank bank(kRate);
    const auto loudness = [&](float volume, bool muted, float pan, int channel) {
        Mixer m(bank);
        m.setVolume(volume);
        m.setMuted(muted);
        m.submit({Effect::Key, pan, 1});
        const std::vector<std::int16_t> out = mix(m, 4096);
        int p = 0;
        for (std::size_t i = static_cast<std::size_t>(channel); i < out.size(); i += 2) p = std::max(p, std::abs(static_cast<int>(out[i])));
        return p;
    };
    CHECK(loudness(0.8f, true, 0, 0) == 0);
    CHECK(loudness(0.8f, true, 0, 1) == 0);
    CHECK(loudness(0.0f, false, 0, 0) == 0);
    const int full = loudness(1.0f, false, 0, 0), half = loudness(0.5f, false, 0, 0);
    CHECK(full > 5000);
    CHECK(std::abs(half * 2 - full) <= 2);
    CHECK(loudness(1.0f, false, -1, 1) == 0);     // hard left: nothing on the right
    CHECK(loudness(1.0f, false, -1, 0) == full);
    CHECK(loudness(1.0f, false, 0.5f, 0) < full);  // right of centre: the left ear is quieter
    CHECK(loudness(1.0f, false, 0.5f, 1) == full);
    Mixer m(bank);
    m.setVolume(7);
    CHECK(m.volume() == 1.0f);
    m.setVolume(-1);
    CHECK(m.volume() == 0.0f);
}

TEST_CASE("a full cue queue drops cues instead of blocking", "[audio][mixer]") {
    const SoundBank bank(kRate);
    Mixer m(bank);
    int accepted = 0;
    for (int i = 0; i < 1000; ++i) accepted += m.submit({Effect::Hit, 0, 1}, 1'000'000);
    CHECK(accepted == 256);
    CHECK(m.dropped() == 1000 - 256);
}

TEST_CASE("mixer thread: cues queued on one thread while another mixes all start, none lost", "[audio][mixer][thread]") {
    // The game's thread and SDL's audio thread, as in play (the TSan build runs this: -R thread).
    const SoundBank bank(kRate);
    Mixer m(bank, 4);
    constexpr int kCues = 5000;
    std::atomic<bool> done{false};
    std::thread audio([&] {
        std::vector<std::int16_t> out(2 * 64);
        // Every cue gets in at last (a full queue refuses it and the producer tries again), so mix until all started.
        while (!done.load() || m.started() < static_cast<std::uint64_t>(kCues)) m.render(out.data(), 64);
    });
    int queued = 0;
    for (int i = 0; i < kCues; ++i) {
        while (!m.submit({static_cast<Effect>(i % kEffectCount), 0, 0.1f})) std::this_thread::yield();  // full: wait
        ++queued;
        m.setVolume(static_cast<float>(i % 10) / 10.0f);
        m.setMuted(i % 2 == 0);
    }
    done.store(true);
    audio.join();
    CHECK(queued == kCues);
    CHECK(m.started() == static_cast<std::uint64_t>(kCues));
    CHECK(m.stolen() <= static_cast<std::uint64_t>(kCues));
}
