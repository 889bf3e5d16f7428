// The mixer: the cue ring, voice allocation with stealing, and the mix itself.
#include "audio/mixer.hpp"

#include <algorithm>
#include <cmath>

namespace deixis::audio {

Mixer::Mixer(const SoundBank& bank, int voiceLimit) : bank_(bank), voiceLimit_(std::clamp(voiceLimit, 1, kMaxVoices)) {}

bool Mixer::submit(const Cue& cue, std::uint64_t startFrame) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= kQueue) {
        dropped_.fetch_add(1, std::memory_order_relaxed);
        return false;
    }
    queue_[head % kQueue] = {cue, startFrame};
    head_.store(head + 1, std::memory_order_release);
    return true;
}

void Mixer::setVolume(float volume) { volume_.store(std::clamp(volume, 0.0f, 1.0f), std::memory_order_relaxed); }

void Mixer::startVoice(const Command& command, std::uint64_t bufferStart) {
    // A free voice, else the oldest one (the smallest start order) is stolen.
    Voice* voice = nullptr;
    for (int i = 0; i < voiceLimit_ && !voice; ++i)
        if (!voices_[i].active) voice = &voices_[i];
    if (!voice) {
        voice = &*std::min_element(voices_.begin(), voices_.begin() + voiceLimit_,
                                   [](const Voice& a, const Voice& b) { return a.order < b.order; });
        stolen_.fetch_add(1, std::memory_order_relaxed);
    }
    const std::vector<std::int16_t>& sound = bank_.sound(command.cue.effect);
    const float gain = std::clamp(command.cue.gain, 0.0f, 1.0f);
    const float pan = std::clamp(command.cue.pan, -1.0f, 1.0f);
    voice->samples = sound.data();
    voice->length = sound.size();
    voice->position = 0;
    // A balance pan: the centre plays both sides at full gain, a side source fades the other ear.
    voice->left = gain * std::min(1.0f, 1.0f - pan);
    voice->right = gain * std::min(1.0f, 1.0f + pan);
    voice->order = ++order_;
    voice->active = true;
    if (command.startFrame == kNow) {
        voice->startFrame = bufferStart;
    } else {
        voice->startFrame = std::max(command.startFrame, bufferStart);
        if (command.startFrame < bufferStart) late_.fetch_add(1, std::memory_order_relaxed);
    }
    started_.fetch_add(1, std::memory_order_relaxed);
}

void Mixer::render(std::int16_t* out, std::size_t frames) {
    std::size_t done = 0;
    while (done < frames) {  // in chunks of the scratch buffer
        const std::size_t n = std::min(frames - done, scratch_.size() / 2);
        const std::uint64_t bufferStart = frames_.load(std::memory_order_relaxed);
        const std::uint64_t bufferEnd = bufferStart + n;
        // Cues that are due in this chunk (or late) start now; later ones wait in the ring, in order.
        for (std::size_t tail = tail_.load(std::memory_order_relaxed); tail != head_.load(std::memory_order_acquire);) {
            const Command& command = queue_[tail % kQueue];
            if (command.startFrame != kNow && command.startFrame >= bufferEnd) break;
            startVoice(command, bufferStart);
            tail_.store(++tail, std::memory_order_release);
        }
        std::fill(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(2 * n), 0.0f);
        int active = 0;
        for (int v = 0; v < voiceLimit_; ++v) {
            Voice& voice = voices_[v];
            if (!voice.active) continue;
            const std::size_t from = static_cast<std::size_t>(voice.startFrame > bufferStart ? voice.startFrame - bufferStart : 0);
            for (std::size_t f = from; f < n && voice.position < voice.length; ++f) {
                const float s = static_cast<float>(voice.samples[voice.position++]);
                scratch_[2 * f] += s * voice.left;
                scratch_[2 * f + 1] += s * voice.right;
            }
            if (voice.position >= voice.length) voice.active = false;
            else ++active;
        }
        const float gain = muted() ? 0.0f : volume();
        for (std::size_t i = 0; i < 2 * n; ++i)
            out[2 * done + i] = static_cast<std::int16_t>(std::lround(std::clamp(scratch_[i] * gain, -32767.0f, 32767.0f)));
        active_.store(active, std::memory_order_relaxed);
        frames_.store(bufferEnd, std::memory_order_release);
        done += n;
    }
}

}  // namespace deixis::audio
