// Signal flags for the watch loops and the play session (async-signal-safe: each handler sets one flag).
#include "signals.hpp"

#include <csignal>

namespace deixis::app {

namespace {

volatile std::sig_atomic_t stopFlag = 0;
volatile std::sig_atomic_t shotFlag = 0;

extern "C" void onStop(int) { stopFlag = 1; }
extern "C" void onShot(int) { shotFlag = 1; }

}  // namespace

void installStopSignals() {
    std::signal(SIGINT, onStop);
    std::signal(SIGTERM, onStop);
    std::signal(SIGUSR1, onShot);
}

bool stopRequested() { return stopFlag != 0; }

bool takeScreenshotRequest() {
    if (!shotFlag) return false;
    shotFlag = 0;
    return true;
}

}  // namespace deixis::app
