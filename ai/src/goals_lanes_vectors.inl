// The vector types of the goal lane kernel (V8: one NPC's 8 float lanes; B64: a byte per NPC of a 64-NPC block),
// one definition per instruction set. Included by goals_lanes.inl inside its per-ISA namespace, no guard on
// purpose (see there).
#if DEIXIS_LANES_ISA >= 2  // 3 (AVX-512) uses this AVX2 V8; its whole-block loops are in goals_lanes.inl
struct V8 {
    __m256 v;
    static V8 load(const float* p) { return {_mm256_load_ps(p)}; }
    static V8 broadcast(float x) { return {_mm256_set1_ps(x)}; }
    void store(float* p) const { _mm256_store_ps(p, v); }
    V8 operator+(V8 o) const { return {_mm256_add_ps(v, o.v)}; }
    V8 select(unsigned mask) const {
        return {_mm256_and_ps(v, _mm256_load_ps(reinterpret_cast<const float*>(kLaneMasks.lanes[mask])))};
    }
    V8 negated() const { return {_mm256_xor_ps(v, _mm256_set1_ps(-0.0f))}; }
    V8 magnitude() const { return {_mm256_andnot_ps(_mm256_set1_ps(-0.0f), v)}; }
    unsigned positive() const { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(v, _mm256_setzero_ps(), _CMP_GT_OQ))); }
    unsigned negative() const { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(v, _mm256_setzero_ps(), _CMP_LT_OQ))); }
    unsigned equal(float x) const { return static_cast<unsigned>(_mm256_movemask_ps(_mm256_cmp_ps(v, _mm256_set1_ps(x), _CMP_EQ_OQ))); }
    float max() const {  // of lanes that are not NaN (the caller passes none)
        __m128 m = _mm_max_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
        m = _mm_max_ps(m, _mm_movehl_ps(m, m));
        m = _mm_max_ss(m, _mm_shuffle_ps(m, m, 1));
        return _mm_cvtss_f32(m);
    }
    // Of the `tied` slots, the lowest one whose recency is the largest (8 recency values at r).
    static int mostRecent(const Tick* r, unsigned tied) {
        const __m256i all = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(r));
        const __m256i keep = _mm256_load_si256(reinterpret_cast<const __m256i*>(kLaneMasks.lanes[tied]));
        const __m256i ticks = _mm256_and_si256(all, keep);
        __m128i m = _mm_max_epu32(_mm256_castsi256_si128(ticks), _mm256_extracti128_si256(ticks, 1));
        m = _mm_max_epu32(m, _mm_shuffle_epi32(m, 0x4e));
        m = _mm_max_epu32(m, _mm_shuffle_epi32(m, 0xb1));
        const __m256i top = _mm256_broadcastd_epi32(m);
        const unsigned at = static_cast<unsigned>(_mm256_movemask_ps(_mm256_castsi256_ps(_mm256_cmpeq_epi32(ticks, top))));
        return std::countr_zero(at & tied);
    }
    // n choices from the block buffer to the caller's array; `stream`: with non-temporal stores, which do
    // not read the destination lines first (a large output is written to memory anyway).
    static void copyOut(BehaviorChoice* out, const BehaviorChoice* from, std::size_t n, bool stream) {
        if (!stream) {
            std::memcpy(out, from, n * sizeof(BehaviorChoice));
            return;
        }
        std::size_t i = 0;
        for (; i < n && reinterpret_cast<std::uintptr_t>(out + i) % 32 != 0; ++i) out[i] = from[i];
        for (; i + 4 <= n; i += 4)
            _mm256_stream_si256(reinterpret_cast<__m256i*>(out + i), _mm256_loadu_si256(reinterpret_cast<const __m256i*>(from + i)));
        for (; i < n; ++i) out[i] = from[i];
        _mm_sfence();
    }
};

#if DEIXIS_LANES_ISA == 3
// A block's byte column in one 512-bit register (AVX-512BW for the byte tests); "which bytes are 0" is a
// mask register, not two compares and two movemasks.
struct B64 {
    __m512i v;
    static B64 load(const std::uint8_t* p) { return {_mm512_loadu_si512(p)}; }
    static B64 splat(unsigned x) { return {_mm512_set1_epi8(static_cast<char>(x))}; }
    void store(std::uint8_t* p) const { _mm512_store_si512(p, v); }
    B64 operator&(B64 o) const { return {_mm512_and_si512(v, o.v)}; }
    B64 operator|(B64 o) const { return {_mm512_or_si512(v, o.v)}; }
    B64 operator~() const { return {_mm512_xor_si512(v, _mm512_set1_epi8(-1))}; }
    // v AND NOT o as a truth table (GCC 12's _mm512_andnot_si512 passes an undefined vector and warns).
    B64 without(B64 o) const { return {_mm512_ternarylogic_epi64(v, o.v, o.v, 0x30)}; }
    std::uint64_t zeroBits() const { return _cvtmask64_u64(_mm512_testn_epi8_mask(v, v)); }
    B64 nonzeroToOne() const { return {_mm512_maskz_mov_epi8(_mm512_test_epi8_mask(v, v), _mm512_set1_epi8(1))}; }
};
#else
struct B64 {
    __m256i a, b;
    static B64 load(const std::uint8_t* p) {
        return {_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)), _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 32))};
    }
    static B64 splat(unsigned x) {
        const __m256i v = _mm256_set1_epi8(static_cast<char>(x));
        return {v, v};
    }
    void store(std::uint8_t* p) const {
        _mm256_store_si256(reinterpret_cast<__m256i*>(p), a);
        _mm256_store_si256(reinterpret_cast<__m256i*>(p + 32), b);
    }
    B64 operator&(B64 o) const { return {_mm256_and_si256(a, o.a), _mm256_and_si256(b, o.b)}; }
    B64 operator|(B64 o) const { return {_mm256_or_si256(a, o.a), _mm256_or_si256(b, o.b)}; }
    B64 operator~() const {
        const __m256i ones = _mm256_set1_epi8(-1);
        return {_mm256_xor_si256(a, ones), _mm256_xor_si256(b, ones)};
    }
    B64 without(B64 o) const { return {_mm256_andnot_si256(o.a, a), _mm256_andnot_si256(o.b, b)}; }
    std::uint64_t zeroBits() const {
        const __m256i z = _mm256_setzero_si256();
        const auto lo = static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(a, z)));
        const auto hi = static_cast<std::uint32_t>(_mm256_movemask_epi8(_mm256_cmpeq_epi8(b, z)));
        return static_cast<std::uint64_t>(hi) << 32 | lo;
    }
    B64 nonzeroToOne() const {  // 1 where a byte is nonzero, else 0
        const __m256i z = _mm256_setzero_si256();
        const __m256i one = _mm256_set1_epi8(1);
        return {_mm256_andnot_si256(_mm256_cmpeq_epi8(a, z), one), _mm256_andnot_si256(_mm256_cmpeq_epi8(b, z), one)};
    }
};
#endif
#elif DEIXIS_LANES_ISA == 1
struct V8 {
    __m128 lo, hi;
    static V8 load(const float* p) { return {_mm_load_ps(p), _mm_load_ps(p + 4)}; }
    static V8 broadcast(float x) { return {_mm_set1_ps(x), _mm_set1_ps(x)}; }
    void store(float* p) const {
        _mm_store_ps(p, lo);
        _mm_store_ps(p + 4, hi);
    }
    V8 operator+(V8 o) const { return {_mm_add_ps(lo, o.lo), _mm_add_ps(hi, o.hi)}; }
    V8 select(unsigned mask) const {
        const float* m = reinterpret_cast<const float*>(kLaneMasks.lanes[mask]);
        return {_mm_and_ps(lo, _mm_load_ps(m)), _mm_and_ps(hi, _mm_load_ps(m + 4))};
    }
    V8 negated() const {
        const __m128 sign = _mm_set1_ps(-0.0f);
        return {_mm_xor_ps(lo, sign), _mm_xor_ps(hi, sign)};
    }
    V8 magnitude() const {
        const __m128 sign = _mm_set1_ps(-0.0f);
        return {_mm_andnot_ps(sign, lo), _mm_andnot_ps(sign, hi)};
    }
    static unsigned bits(__m128 a, __m128 b) {
        return static_cast<unsigned>(_mm_movemask_ps(a)) | static_cast<unsigned>(_mm_movemask_ps(b)) << 4;
    }
    unsigned positive() const { return bits(_mm_cmpgt_ps(lo, _mm_setzero_ps()), _mm_cmpgt_ps(hi, _mm_setzero_ps())); }
    unsigned negative() const { return bits(_mm_cmplt_ps(lo, _mm_setzero_ps()), _mm_cmplt_ps(hi, _mm_setzero_ps())); }
    unsigned equal(float x) const {
        const __m128 b = _mm_set1_ps(x);
        return bits(_mm_cmpeq_ps(lo, b), _mm_cmpeq_ps(hi, b));
    }
    float max() const {
        __m128 m = _mm_max_ps(lo, hi);
        m = _mm_max_ps(m, _mm_movehl_ps(m, m));
        m = _mm_max_ss(m, _mm_shuffle_ps(m, m, 1));
        return _mm_cvtss_f32(m);
    }
    static int mostRecent(const Tick* r, unsigned tied) {  // SSE2 has no unsigned 32-bit max: a short scan
        int slot = std::countr_zero(tied);
        for (tied &= tied - 1; tied != 0; tied &= tied - 1) {
            const int i = std::countr_zero(tied);
            if (r[i] > r[slot]) slot = i;
        }
        return slot;
    }
    static void copyOut(BehaviorChoice* out, const BehaviorChoice* from, std::size_t n, bool stream) {
        if (!stream) {
            std::memcpy(out, from, n * sizeof(BehaviorChoice));
            return;
        }
        std::size_t i = 0;
        for (; i < n && reinterpret_cast<std::uintptr_t>(out + i) % 16 != 0; ++i) out[i] = from[i];
        for (; i + 2 <= n; i += 2)
            _mm_stream_si128(reinterpret_cast<__m128i*>(out + i), _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + i)));
        for (; i < n; ++i) out[i] = from[i];
        _mm_sfence();
    }
};

struct B64 {
    __m128i v[4];
    static B64 load(const std::uint8_t* p) {
        B64 r;
        for (int i = 0; i < 4; ++i) r.v[i] = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * i));
        return r;
    }
    static B64 splat(unsigned x) {
        B64 r;
        for (__m128i& q : r.v) q = _mm_set1_epi8(static_cast<char>(x));
        return r;
    }
    void store(std::uint8_t* p) const {
        for (int i = 0; i < 4; ++i) _mm_store_si128(reinterpret_cast<__m128i*>(p + 16 * i), v[i]);
    }
    B64 operator&(B64 o) const {
        B64 r;
        for (int i = 0; i < 4; ++i) r.v[i] = _mm_and_si128(v[i], o.v[i]);
        return r;
    }
    B64 operator|(B64 o) const {
        B64 r;
        for (int i = 0; i < 4; ++i) r.v[i] = _mm_or_si128(v[i], o.v[i]);
        return r;
    }
    B64 operator~() const {
        B64 r;
        for (int i = 0; i < 4; ++i) r.v[i] = _mm_xor_si128(v[i], _mm_set1_epi8(-1));
        return r;
    }
    B64 without(B64 o) const {
        B64 r;
        for (int i = 0; i < 4; ++i) r.v[i] = _mm_andnot_si128(o.v[i], v[i]);
        return r;
    }
    std::uint64_t zeroBits() const {
        std::uint64_t m = 0;
        for (int i = 0; i < 4; ++i)
            m |= static_cast<std::uint64_t>(static_cast<std::uint16_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(v[i], _mm_setzero_si128()))))
                 << (16 * i);
        return m;
    }
    B64 nonzeroToOne() const {
        B64 r;
        for (int i = 0; i < 4; ++i) r.v[i] = _mm_andnot_si128(_mm_cmpeq_epi8(v[i], _mm_setzero_si128()), _mm_set1_epi8(1));
        return r;
    }
};
#else
struct V8 {
    float v[8];
    static V8 load(const float* p) {
        V8 r;
        std::memcpy(r.v, p, sizeof r.v);
        return r;
    }
    static V8 broadcast(float x) {
        V8 r;
        for (float& f : r.v) f = x;
        return r;
    }
    void store(float* p) const { std::memcpy(p, v, sizeof v); }
    V8 operator+(V8 o) const {
        V8 r;
        for (int i = 0; i < 8; ++i) r.v[i] = v[i] + o.v[i];
        return r;
    }
    V8 select(unsigned mask) const {
        V8 r;
        for (int i = 0; i < 8; ++i) r.v[i] = ((mask >> i) & 1u) ? v[i] : 0.0f;
        return r;
    }
    V8 negated() const {
        V8 r;
        for (int i = 0; i < 8; ++i) r.v[i] = -v[i];
        return r;
    }
    V8 magnitude() const {
        V8 r;
        for (int i = 0; i < 8; ++i) r.v[i] = std::fabs(v[i]);
        return r;
    }
    unsigned positive() const {
        unsigned m = 0;
        for (int i = 0; i < 8; ++i) m |= static_cast<unsigned>(v[i] > 0.0f) << i;
        return m;
    }
    unsigned negative() const {
        unsigned m = 0;
        for (int i = 0; i < 8; ++i) m |= static_cast<unsigned>(v[i] < 0.0f) << i;
        return m;
    }
    unsigned equal(float x) const {
        unsigned m = 0;
        for (int i = 0; i < 8; ++i) m |= static_cast<unsigned>(v[i] == x) << i;
        return m;
    }
    float max() const {
        float m = v[0];
        for (int i = 1; i < 8; ++i) m = v[i] > m ? v[i] : m;
        return m;
    }
    static int mostRecent(const Tick* r, unsigned tied) {
        int slot = std::countr_zero(tied);
        for (tied &= tied - 1; tied != 0; tied &= tied - 1) {
            const int i = std::countr_zero(tied);
            if (r[i] > r[slot]) slot = i;
        }
        return slot;
    }
    static void copyOut(BehaviorChoice* out, const BehaviorChoice* from, std::size_t n, bool) {
        std::memcpy(out, from, n * sizeof(BehaviorChoice));
    }
};

struct B64 {
    std::uint8_t v[64];
    static B64 load(const std::uint8_t* p) {
        B64 r;
        std::memcpy(r.v, p, sizeof r.v);
        return r;
    }
    static B64 splat(unsigned x) {
        B64 r;
        std::memset(r.v, static_cast<int>(x & 0xffu), sizeof r.v);
        return r;
    }
    void store(std::uint8_t* p) const { std::memcpy(p, v, sizeof v); }
    template <class F>
    B64 map(B64 o, F f) const {
        B64 r;
        for (int i = 0; i < 64; ++i) r.v[i] = static_cast<std::uint8_t>(f(v[i], o.v[i]));
        return r;
    }
    B64 operator&(B64 o) const { return map(o, [](unsigned x, unsigned y) { return x & y; }); }
    B64 operator|(B64 o) const { return map(o, [](unsigned x, unsigned y) { return x | y; }); }
    B64 operator~() const { return map(*this, [](unsigned x, unsigned) { return ~x; }); }
    B64 without(B64 o) const { return map(o, [](unsigned x, unsigned y) { return x & ~y; }); }
    std::uint64_t zeroBits() const {
        std::uint64_t m = 0;
        for (int i = 0; i < 64; ++i) m |= static_cast<std::uint64_t>(v[i] == 0) << i;
        return m;
    }
    B64 nonzeroToOne() const { return map(*this, [](unsigned x, unsigned) { return x != 0 ? 1u : 0u; }); }
};
#endif
