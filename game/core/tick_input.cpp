// Runs of TickInputs: quantizing, appending and walking them (replays, input scripts, recorders).
#include "core/tick_input.hpp"

namespace deixis::game {

TickInput quantize(TickInput input) {
    TickInput q;
    q.move = input.move <= TickInput::kMaxMove ? input.move : 0;
    q.buttons = input.buttons & TickInput::kButtonMask;
    return q;
}

void appendInput(std::vector<InputRun>& runs, TickInput input) {
    if (!runs.empty() && runs.back().input == input && runs.back().count < 0xFFFFFFFFu) {
        ++runs.back().count;
        return;
    }
    runs.push_back({input, 1});
}

TickInput InputCursor::next() {
    while (run_ < runs_->size() && used_ >= (*runs_)[run_].count) {
        ++run_;
        used_ = 0;
    }
    if (run_ >= runs_->size()) return TickInput{};
    ++used_;
    return (*runs_)[run_].input;
}

}  // namespace deixis::game
