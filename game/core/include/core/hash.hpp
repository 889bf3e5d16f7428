// 64-bit state hashing (FNV-1a over exact bit patterns): what replays compare tick by tick.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace deixis::game {

/// Incremental 64-bit hash: FNV-1a for byte strings, a word-wise variant for numbers. Floats are hashed by their bit pattern, so -0.0f and 0.0f differ and
/// nothing goes through decimal text; the same values in the same order give the same hash on
/// every build that follows the determinism rules.
class Hasher {
public:
    static constexpr std::uint64_t kOffset = 0xcbf29ce484222325ull;
    static constexpr std::uint64_t kPrime = 0x100000001b3ull;

    void bytes(const void* data, std::size_t size) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < size; ++i) {
            state_ ^= p[i];
            state_ *= kPrime;
        }
    }
    /// Mixes a whole word at once (FNV-style xor-multiply plus a rotation so high bits feed back):
    /// the per-tick state hash covers hundreds of entities, and byte-wise FNV there costs 8x more.
    void u64(std::uint64_t v) {
        state_ ^= v * 0x9e3779b97f4a7c15ull;
        state_ = ((state_ << 27) | (state_ >> 37)) * kPrime + 0x632be59bd9b4e019ull;
    }
    void u32(std::uint32_t v) { u64(v); }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void text(std::string_view s) { bytes(s.data(), s.size()); }

    std::uint64_t value() const { return state_; }

private:
    std::uint64_t state_ = kOffset;
};

/// A Hasher in four lanes: words go to the lanes in turn and value() chains the four states. The same
/// mixing with a quarter of the dependent chain, for records hashed one by one into words (the minds'
/// part of the state hash: NpcSystem::hashInto), where the chain's latency, not the words, is the cost.
class LaneHasher {
public:
    /// Into the front lane, which then goes to the back: the lanes rotate as values, not through an
    /// index, so a compiler keeps all four in registers.
    void u64(std::uint64_t v) {
        Hasher fed = a_;
        fed.u64(v);
        a_ = b_;
        b_ = c_;
        c_ = d_;
        d_ = fed;
        ++count_;
    }
    void u32(std::uint32_t v) { u64(v); }
    void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }

    std::uint64_t value() const {
        Hasher h;
        h.u32(count_);
        h.u64(a_.value());
        h.u64(b_.value());
        h.u64(c_.value());
        h.u64(d_.value());
        return h.value();
    }

private:
    Hasher a_, b_, c_, d_;
    std::uint32_t count_ = 0;
};

/// FNV-1a 64 of a byte buffer (level and brain file content hashes in replay headers).
inline std::uint64_t hashBytes(std::string_view data) {
    Hasher h;
    h.text(data);
    return h.value();
}

}  // namespace deixis::game
