// Recording a replay in memory with the autopilot (the seek benchmark's and tests' material).
#include "scrub/autopilot_replay.hpp"

#include "input/autopilot.hpp"
#include "replay/replay_run.hpp"

namespace deixis::scrub {

game::Replay recordAutopilot(const game::RunFiles& files, std::uint32_t ticks, std::uint64_t seed) {
    game::Simulation sim(files.level, files.brains);
    game::Recorder recorder(sim, files, files.levelPath);
    game::AutopilotState pilot = game::AutopilotState::forPlayer(seed, 0);
    while (recorder.ticks() < ticks && sim.outcome() == game::Outcome::Running) {
        sim.tick(recorder.push(game::autopilot(sim.world(), pilot)));
        recorder.afterTick(sim);
    }
    recorder.finish(sim);
    return recorder.replay();
}

void makeEndless(game::Level& level) {
    level.params.timeLimit = 0;
    level.params.heroHealth = 1'000'000'000;
    level.params.heroMaxHealth = 1'000'000'000;
    // The autopilot finds the exit in about two and a half minutes of the dungeon: the exit becomes floor.
    for (game::Tile& t : level.tiles)
        if (t == game::Tile::Exit) t = game::Tile::Floor;
}

}  // namespace deixis::scrub
