// The batched executor: every instruction is a branch-free loop over a block of NPC lanes (SSE2-vectorized).
#include <algorithm>
#include <cstring>
#include <memory>

#include "deixis/ai/rules.hpp"
#include "batched_plan.hpp"
#include "exec_jit.hpp"

namespace deixis::ai {
namespace {

constexpr int kBlock = BatchedExecutor::kBatchBlock;

template <class L>
using Kernel = void (*)(L* base, const std::uint32_t* off, std::uint32_t dst, int lanes);

// Lanes per inner chunk: 64 bytes, four SSE2 vectors. Blocks are processed in whole chunks.
template <class L>
constexpr int kChunk = 64 / static_cast<int>(sizeof(L));

// Bytes of lanes per sub-block: the closure of kSubBytes / laneBytes NPCs (256 up to 8 slots) runs at
// once in a scratch of ClosurePlan::rows rows of kSubBytes; the block's storage only sees its sensor rows
// read and its kept rows written. Measured on the 1000-rule bench brain (400 rows), AVX-512, cpu ns per
// NPC tick: 64 bytes 71 (a 25 KB scratch, in L1, but a kernel call per vector), 128 bytes 51 (50 KB),
// 256 bytes 39 (100 KB, in L2: four vectors per call hide its latency), against 64 before any scratch.
constexpr int kSubBytes = 256;
// Row pitch of the scratch. Padding it by a cache line (against 4K aliasing) measured no faster.
constexpr int kRowStride = kSubBytes;

// dst (|)= p0 & ... & p{NP-1} & ~(n0 | ... | n{NN-1}) over `lanes` lanes (a multiple of kChunk). The
// fixed operand counts and chunk length let GCC unroll the operand loops and vectorize across lanes;
// ivdep because dst may be an operand (recursive rules), which is harmless: lane v only reads lane v.
// Defined three times: SSE2 (the x86-64 baseline), AVX2 and AVX-512 (BW), the widest the CPU has picked at
// run time. Only bitwise integer operations, so all give identical bits (determinism does not depend on
// the CPU).
#define DEIXIS_CONJ_KERNEL(NAME, ATTR)                                                     \
    template <class L, int NP, int NN, bool Acc, int Fixed>                                \
    ATTR void NAME(L* base, const std::uint32_t* off, std::uint32_t dst, int lanesArg) {   \
        const int lanes = Fixed > 0 ? Fixed : lanesArg;                                    \
        const L* p[NP > 0 ? NP : 1];                                                       \
        const L* q[NN > 0 ? NN : 1];                                                       \
        for (int i = 0; i < NP; ++i) p[i] = base + off[i];                                 \
        for (int i = 0; i < NN; ++i) q[i] = base + off[NP + i];                            \
        L* d = base + dst;                                                                 \
        for (int v0 = 0; v0 < lanes; v0 += kChunk<L>) {                                    \
            _Pragma("GCC ivdep") for (int v = v0; v < v0 + kChunk<L>; ++v) {               \
                L acc = static_cast<L>(~L{0});                                             \
                for (int i = 0; i < NP; ++i) acc = static_cast<L>(acc & p[i][v]);          \
                L neg = 0;                                                                 \
                for (int i = 0; i < NN; ++i) neg = static_cast<L>(neg | q[i][v]);          \
                acc = static_cast<L>(acc & static_cast<L>(~neg));                          \
                if constexpr (Acc) d[v] = static_cast<L>(d[v] | acc);                      \
                else d[v] = acc;                                                           \
            }                                                                              \
        }                                                                                  \
    }

DEIXIS_CONJ_KERNEL(conjKernel, )
#if defined(__x86_64__) && defined(__GNUC__)
DEIXIS_CONJ_KERNEL(conjKernelAvx2, __attribute__((target("avx2"))))
DEIXIS_CONJ_KERNEL(conjKernelAvx512, __attribute__((target("avx512f,avx512bw"))))
#define DEIXIS_HAVE_AVX2_KERNELS 1
#endif
#undef DEIXIS_CONJ_KERNEL

template <class L>
struct KernelSet {
    Kernel<L> k[2][kMaxInstrOperands + 1][kMaxInstrOperands + 1] = {};  // [accumulate][positives][negatives]
};

// Isa: 0 SSE2, 1 AVX2, 2 AVX-512 (BW). Fixed > 0: kernels for exactly that many lanes (the sub-block),
// fully unrolled; 0: any multiple of kChunk (the floor's 512-lane blocks).
template <class L, int Isa, int Fixed>
struct KernelTable : KernelSet<L> {
    template <int NP, int NN>
    constexpr void put() {
        if constexpr (NP + NN <= kMaxInstrOperands) {
#ifdef DEIXIS_HAVE_AVX2_KERNELS
            if constexpr (Isa == 2) {
                this->k[0][NP][NN] = &conjKernelAvx512<L, NP, NN, false, Fixed>;
                this->k[1][NP][NN] = &conjKernelAvx512<L, NP, NN, true, Fixed>;
            } else if constexpr (Isa == 1) {
                this->k[0][NP][NN] = &conjKernelAvx2<L, NP, NN, false, Fixed>;
                this->k[1][NP][NN] = &conjKernelAvx2<L, NP, NN, true, Fixed>;
            } else
#endif
            {
                this->k[0][NP][NN] = &conjKernel<L, NP, NN, false, Fixed>;
                this->k[1][NP][NN] = &conjKernel<L, NP, NN, true, Fixed>;
            }
        }
        if constexpr (NN < kMaxInstrOperands) put<NP, NN + 1>();
        else if constexpr (NP < kMaxInstrOperands) put<NP + 1, 0>();
    }
    constexpr KernelTable() { put<0, 0>(); }
};

// The widest kernels this CPU runs: 0 SSE2, 1 AVX2, 2 AVX-512 (F and BW).
int widestKernels() {
#ifdef DEIXIS_HAVE_AVX2_KERNELS
    return __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512f") ? 2
           : __builtin_cpu_supports("avx2")                                          ? 1
                                                                                     : 0;
#else
    return 0;
#endif
}

// What run() may use: the kernels, or 3, the closure compiled to machine code (exec_jit.hpp).
int widestIsa() { return detail::columnCodeAvailable() ? 3 : widestKernels(); }

int& chosenIsa() {
    static int isa = widestIsa();
    return isa;
}

// The kernel set: the chosen one, or the widest when run() takes the compiled code (the floor's shapes
// and any executor without code still use kernels).
int cpuIsa() {
    static const int widest = widestKernels();
    return std::min(chosenIsa(), widest);
}

bool columnCodeChosen() { return chosenIsa() == 3; }

template <class L, int Fixed>
const KernelSet<L>& kernels() {
    static constexpr KernelTable<L, 0, Fixed> sse2;
    static constexpr KernelTable<L, 1, Fixed> avx2;
    static constexpr KernelTable<L, 2, Fixed> avx512;
    const int isa = cpuIsa();
    return isa == 2 ? static_cast<const KernelSet<L>&>(avx512) : isa == 1 ? static_cast<const KernelSet<L>&>(avx2) : sse2;
}

// A thread's scratch, 64-byte aligned: threads run disjoint blocks at once (run(first, last)), each in its own.
unsigned char* threadScratch(std::size_t bytes) {
    thread_local std::vector<unsigned char> buffer;
    if (buffer.size() < bytes + 64) buffer.assign(bytes + 64, 0);
    const auto at = reinterpret_cast<std::uintptr_t>(buffer.data());
    return buffer.data() + ((64 - at % 64) % 64);
}

// Copies of whole sub-block rows between a block's storage (rows rowBytes apart) and the scratch: into the
// scratch (`in`; a kZeroRow input is cleared) or out of it. Compiled per instruction set like the kernels,
// so a 256-byte row moves in eight AVX loads and stores rather than sixteen SSE2 ones. On the 1000-rule
// bench brain (64 rows in and 163 out per sub-block, AVX-512 CPU) run() went from 39.3 to 37.8 ns per NPC.
using RowCopies = void (*)(const detail::RowCopy* c, const detail::RowCopy* last, unsigned char* scratch,
                           unsigned char* column, std::size_t rowBytes, bool in);
#define DEIXIS_ROW_COPIES(NAME, ATTR)                                                                        \
    ATTR void NAME(const detail::RowCopy* c, const detail::RowCopy* last, unsigned char* scratch,          \
                   unsigned char* column, std::size_t rowBytes, bool in) {                                 \
        for (; c != last; ++c) {                                                                           \
            unsigned char* row = scratch + static_cast<std::size_t>(c->row) * kRowStride;                  \
            if (c->predicate == detail::kZeroRow) std::memset(row, 0, kSubBytes);                          \
            else if (in) std::memcpy(row, column + c->predicate * rowBytes, kSubBytes);                    \
            else std::memcpy(column + c->predicate * rowBytes, row, kSubBytes);                            \
        }                                                                                                  \
    }
DEIXIS_ROW_COPIES(rowCopiesSse2, )
#ifdef DEIXIS_HAVE_AVX2_KERNELS
DEIXIS_ROW_COPIES(rowCopiesAvx2, __attribute__((target("avx2"))))
DEIXIS_ROW_COPIES(rowCopiesAvx512, __attribute__((target("avx512f,avx512bw"))))
#endif
#undef DEIXIS_ROW_COPIES

RowCopies rowCopies() {
#ifdef DEIXIS_HAVE_AVX2_KERNELS
    const int isa = cpuIsa();
    return isa == 2 ? &rowCopiesAvx512 : isa == 1 ? &rowCopiesAvx2 : &rowCopiesSse2;
#else
    return &rowCopiesSse2;
#endif
}

// The closure of one sub-block (kSubBytes of lanes) in the scratch `base`: instructions in program order,
// a recursive block to its fixpoint, each block's kept predicates copied out to `column` once it is done.
template <class L>
void runSub(const detail::ClosurePlan& plan, const KernelSet<L>& table, RowCopies copy, const std::uint32_t* offsets, L* base,
            L* before, unsigned char* column) {
    constexpr int kLanes = kSubBytes / static_cast<int>(sizeof(L));
    constexpr int kStride = kRowStride / static_cast<int>(sizeof(L));
    constexpr std::size_t kRowBytes = sizeof(L) * kBlock;  // a storage row: one predicate of a block
    unsigned char* scratch = reinterpret_cast<unsigned char*>(base);
    copy(plan.inputs.data(), plan.inputs.data() + plan.inputs.size(), scratch, column, kRowBytes, true);
    auto runInstr = [&](const Instr& in) {
        const std::uint32_t dst = in.dst * static_cast<std::uint32_t>(kStride);
        if (in.clear) std::memset(base + dst, 0, kSubBytes);
        else table.k[in.accumulate][in.numPositive][in.numNegative](base, offsets + in.firstOperand, dst, kLanes);
    };
    for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
        const ProgramBlock& blk = plan.blocks[b];
        const Instr* first = plan.instrs.data() + blk.firstInstr;
        if (!blk.recursive) {
            for (std::uint32_t i = 0; i < blk.numInstrs; ++i) runInstr(first[i]);
        } else {
            // Fixpoint per sub-block.
            detail::runToFixpoint(blk.heads, kSubBytes, reinterpret_cast<unsigned char*>(before),
                                  [&](std::uint32_t head) { return base + head * kStride; },
                                  [&](bool firstPass) {
                                      for (std::uint32_t i = 0; i < blk.numInstrs; ++i)
                                          if (firstPass || !first[i].clear) runInstr(first[i]);
                                  });
        }
        if (plan.outputStart[b] != plan.outputStart[b + 1])
            copy(plan.outputs.data() + plan.outputStart[b], plan.outputs.data() + plan.outputStart[b + 1], scratch, column, kRowBytes, false);
    }
}

// Blocks [firstBlock, lastBlock) of `storage` (rowsPerBlock predicate rows each), a sub-block at a time.
template <class L>
void runAll(const detail::ClosurePlan& plan, const std::uint32_t* offsets, unsigned char* storage, std::size_t rowsPerBlock,
            int npcs, int firstBlock, int lastBlock) {
    constexpr int kLanes = kSubBytes / static_cast<int>(sizeof(L));
    const KernelSet<L>& table = kernels<L, kLanes>();
    const RowCopies copy = rowCopies();
    unsigned char* scratch = threadScratch(static_cast<std::size_t>(plan.rows) * kRowStride + plan.maxHeads * kSubBytes);
    L* base = reinterpret_cast<L*>(scratch);
    L* before = base + static_cast<std::size_t>(plan.rows) * kRowStride / sizeof(L);
    for (int b = firstBlock; b < lastBlock; ++b) {
        unsigned char* block = storage + static_cast<std::size_t>(b) * rowsPerBlock * kBlock * sizeof(L);
        // A partial last block only runs the sub-blocks holding NPCs.
        const int lanes = std::min(kBlock, npcs - b * kBlock);
        for (int s = 0; s < lanes; s += kLanes)
            runSub(plan, table, copy, offsets, base, before, block + static_cast<std::size_t>(s) * sizeof(L));
    }
}

// Blocks [firstBlock, lastBlock) through the compiled closure, a 64-byte column at a time (a partial last
// block: only the columns holding NPCs).
void runColumns(const detail::ColumnProgram& code, unsigned char* storage, std::size_t rowsPerBlock, std::size_t laneBytes,
                int npcs, int firstBlock, int lastBlock) {
    unsigned char* scratch = threadScratch((static_cast<std::size_t>(code.rows) + code.maxHeads) * detail::kJitColumnBytes);
    for (int b = firstBlock; b < lastBlock; ++b) {
        unsigned char* block = storage + static_cast<std::size_t>(b) * rowsPerBlock * kBlock * laneBytes;
        const std::size_t bytes = static_cast<std::size_t>(std::min(kBlock, npcs - b * kBlock)) * laneBytes;
        for (std::size_t c = 0; c < bytes; c += detail::kJitColumnBytes) detail::runColumn(code, scratch, block + c);
    }
}

}  // namespace

namespace {
// The floor's two shapes over a 4 KB window (L1-resident on any core, and within one 4 KB span, so no
// load is held back by a store to an address 4 KB apart: "4K aliasing" made a 16 KB window 1.8x
// slower). Lanes = kBlock: each instruction over a whole block in one call; Lanes = the sub-block:
// run()'s own loop (per sub-block, every instruction). Both do the same lane operations.
// Operands fold into the window's first three quarters and destinations into its last quarter, so the
// folding adds no dependency through memory that the program does not have (an instruction never reads
// what an unrelated one just stored; `|=` still reads its own destination).
template <class L, int Lanes>
std::uint64_t floorPasses(const Program& program, int passes) {
    const std::uint32_t rows = static_cast<std::uint32_t>(std::max<std::size_t>(4, 4096 / (sizeof(L) * Lanes)));
    const std::uint32_t reads = rows - rows / 4, writes = rows / 4;
    std::vector<L> storage(static_cast<std::size_t>(rows) * Lanes + 4096 / sizeof(L));
    const auto at = reinterpret_cast<std::uintptr_t>(storage.data());
    std::span<L> regs(storage.data() + (4096 - at % 4096) % 4096 / sizeof(L), static_cast<std::size_t>(rows) * Lanes);
    for (std::size_t i = 0; i < regs.size(); ++i) regs[i] = static_cast<L>(detail::floorFill(i));
    std::vector<std::uint32_t> offsets;
    offsets.reserve(program.operands.size());
    for (std::uint32_t r : program.operands) offsets.push_back(r % reads * static_cast<std::uint32_t>(Lanes));
    const KernelSet<L>& table = kernels<L, Lanes>();
    for (int pass = 0; pass < passes; ++pass)
        for (int sub = 0; sub < kBlock / Lanes; ++sub)
            for (const Instr& in : program.instrs) {
                const std::uint32_t dst = (reads + in.dst % writes) * static_cast<std::uint32_t>(Lanes);
                if (in.clear) std::memset(regs.data() + dst, 0, sizeof(L) * Lanes);
                else table.k[in.accumulate][in.numPositive][in.numNegative](regs.data(), offsets.data() + in.firstOperand, dst, Lanes);
            }
    std::uint64_t sum = 0;
    for (L v : regs) sum = sum * 31 + v;
    return sum;
}

template <class L>
std::uint64_t floorOf(const Program& program, int passes, bool wholeBlocks) {
    return wholeBlocks ? floorPasses<L, kBlock>(program, passes)
                       : floorPasses<L, kSubBytes / static_cast<int>(sizeof(L))>(program, passes);
}
}  // namespace

namespace detail {
std::uint64_t runRuleFloor(const Program& program, int slots, int passes, bool wholeBlocks) {
    if (slots <= 8) return floorOf<std::uint8_t>(program, passes, wholeBlocks);
    if (slots <= 16) return floorOf<std::uint16_t>(program, passes, wholeBlocks);
    if (slots <= 32) return floorOf<std::uint32_t>(program, passes, wholeBlocks);
    return floorOf<std::uint64_t>(program, passes, wholeBlocks);
}

void useRuleKernels(int which) {
    const int widest = widestIsa();
    chosenIsa() = which <= 0 ? widest : std::min(which - 1, widest);
}

RuleFloorColumns::RuleFloorColumns(const Program& program, int slots) : code_(compileFloorColumns(program)) {
    // The window as floorPasses fills it; a block's lanes are kBlock lanes of the slots' width, one
    // 64-byte column at a time, every column on the same window.
    columns_ = static_cast<std::size_t>(kBlock) * laneBytesFor(slots) / kJitColumnBytes;
    storage_.assign(4096 + 64, 0);
    const auto at = reinterpret_cast<std::uintptr_t>(storage_.data());
    window_ = storage_.data() + (64 - at % 64) % 64;
    for (std::size_t i = 0; i < 4096; ++i) window_[i] = static_cast<unsigned char>(floorFill(i));
}

RuleFloorColumns::~RuleFloorColumns() = default;

std::uint64_t RuleFloorColumns::run(int passes) {
    if (!code_) return 0;
    const ColumnSegment::Fn fn = code_->segments.front().fn;
    for (int pass = 0; pass < passes; ++pass)
        for (std::size_t c = 0; c < columns_; ++c) callColumnCode(fn, window_, nullptr);
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < 4096; ++i) sum = sum * 31 + window_[i];
    return sum;
}
}  // namespace detail

BatchedExecutor::BatchedExecutor(const Program& program, int npcs, int slots)
    : BatchedExecutor(program, npcs, slots, {}, true) {}

BatchedExecutor::BatchedExecutor(const Program& program, int npcs, int slots, std::span<const int> keep)
    : BatchedExecutor(program, npcs, slots, keep, false) {}

BatchedExecutor::BatchedExecutor(const Program& program, int npcs, int slots, std::span<const int> keep, bool keepAll)
    : program_(&program),
      npcs_(npcs < 0 ? 0 : npcs),
      slots_(slots < 1 ? 1 : (slots > kMaxRuleSlots ? kMaxRuleSlots : slots)),
      laneBytes_(static_cast<int>(detail::laneBytesFor(slots_))),
      numBlocks_((npcs_ + kBlock - 1) / kBlock),
      rows_(program.numPredicates),
      plan_(std::make_shared<const detail::ClosurePlan>(detail::planClosure(program, keep, keepAll))),
      columns_(detail::compileColumns(*plan_, static_cast<std::size_t>(kBlock) * static_cast<std::size_t>(laneBytes_))) {
    const std::size_t bytes = static_cast<std::size_t>(numBlocks_) * static_cast<std::size_t>(rows_) *
                              kBlock * static_cast<std::size_t>(laneBytes_);
    storage_.assign(bytes, 0);
    const auto lanes = static_cast<std::uint32_t>(kRowStride / laneBytes_);
    offsets_.reserve(plan_->operands.size());
    for (std::uint32_t r : plan_->operands) offsets_.push_back(r * lanes);
}

std::size_t BatchedExecutor::scratchBytes() const {
    if (columns_ && columnCodeChosen()) return (static_cast<std::size_t>(plan_->rows) + plan_->maxHeads) * detail::kJitColumnBytes;
    return static_cast<std::size_t>(plan_->rows) * kRowStride + plan_->maxHeads * kSubBytes;
}

namespace {
inline RuleMask lowBits(int slots) { return slots >= 64 ? ~RuleMask{0} : (RuleMask{1} << slots) - 1; }
}  // namespace

void BatchedExecutor::setMask(int npc, int predicate, RuleMask mask) {
    const std::size_t i = (static_cast<std::size_t>(npc / kBlock) * static_cast<std::size_t>(rows_) +
                           static_cast<std::size_t>(predicate)) * kBlock + static_cast<std::size_t>(npc % kBlock);
    mask &= lowBits(slots_);
    unsigned char* bytes = storage_.data();
    switch (laneBytes_) {
        case 1: bytes[i] = static_cast<std::uint8_t>(mask); break;
        case 2: reinterpret_cast<std::uint16_t*>(bytes)[i] = static_cast<std::uint16_t>(mask); break;
        case 4: reinterpret_cast<std::uint32_t*>(bytes)[i] = static_cast<std::uint32_t>(mask); break;
        default: reinterpret_cast<std::uint64_t*>(bytes)[i] = mask; break;
    }
}

namespace {
// dst[k] = src[k] & keep over n lanes, narrowed to the lane type: one loop GCC vectorizes.
template <typename Lane, typename Source>
void narrowInto(Lane* dst, const Source* src, std::size_t n, RuleMask keep) {
    const Lane k = static_cast<Lane>(keep);
    for (std::size_t i = 0; i < n; ++i) dst[i] = static_cast<Lane>(static_cast<Lane>(src[i]) & k);
}
}  // namespace

template <class Source>
void BatchedExecutor::setColumn(int predicate, int first, std::span<const Source> masks) {
    if (predicate < 0 || predicate >= rows_) return;
    int begin = std::max(first, 0);
    const int end = static_cast<int>(std::min<long long>(static_cast<long long>(first) + static_cast<long long>(masks.size()), npcs_));
    const RuleMask keep = lowBits(slots_);
    while (begin < end) {
        const int block = begin / kBlock;
        const int stop = std::min(end, (block + 1) * kBlock);
        unsigned char* lanes = laneAddress(block, predicate) + static_cast<std::size_t>(begin % kBlock) * static_cast<std::size_t>(laneBytes_);
        const Source* src = masks.data() + (begin - first);
        const std::size_t n = static_cast<std::size_t>(stop - begin);
        switch (laneBytes_) {
            case 1: narrowInto(lanes, src, n, keep); break;
            case 2: narrowInto(reinterpret_cast<std::uint16_t*>(lanes), src, n, keep); break;
            case 4: narrowInto(reinterpret_cast<std::uint32_t*>(lanes), src, n, keep); break;
            default: narrowInto(reinterpret_cast<std::uint64_t*>(lanes), src, n, keep); break;
        }
        begin = stop;
    }
}

void BatchedExecutor::setMasks(int predicate, int first, std::span<const RuleMask> masks) {
    setColumn(predicate, first, masks);
}

void BatchedExecutor::setMasks(int predicate, int first, std::span<const std::uint8_t> masks) {
    setColumn(predicate, first, masks);
}

BatchedExecutor::MaskWriter BatchedExecutor::writer() {
    MaskWriter w;
    w.base_ = storage_.data();
    w.registers_ = static_cast<std::size_t>(rows_);
    w.keep_ = lowBits(slots_);
    w.laneBytes_ = laneBytes_;
    return w;
}

RuleMask BatchedExecutor::mask(int npc, int predicate) const {
    const std::size_t i = (static_cast<std::size_t>(npc / kBlock) * static_cast<std::size_t>(rows_) +
                           static_cast<std::size_t>(predicate)) * kBlock + static_cast<std::size_t>(npc % kBlock);
    const unsigned char* bytes = storage_.data();
    RuleMask m = 0;
    switch (laneBytes_) {
        case 1: m = bytes[i]; break;
        case 2: m = reinterpret_cast<const std::uint16_t*>(bytes)[i]; break;
        case 4: m = reinterpret_cast<const std::uint32_t*>(bytes)[i]; break;
        default: m = reinterpret_cast<const std::uint64_t*>(bytes)[i]; break;
    }
    return m & lowBits(slots_);
}

namespace {
template <typename Lane>
void copyLanes(const Lane* lanes, int numRegisters, int predicate, RuleMask keep, RuleMask* rows, std::size_t rowStride,
               int first, int last) {
    for (int n = first; n < last;) {
        const int block = n / kBlock;
        const int end = std::min(last, (block + 1) * kBlock);
        const Lane* src = lanes + (static_cast<std::size_t>(block) * static_cast<std::size_t>(numRegisters) +
                                   static_cast<std::size_t>(predicate)) * kBlock;
        for (; n < end; ++n)
            rows[static_cast<std::size_t>(n) * rowStride + static_cast<std::size_t>(predicate)] =
                static_cast<RuleMask>(src[n % kBlock]) & keep;
    }
}
}  // namespace

void BatchedExecutor::copyMasks(std::span<const int> predicates, RuleMask* rows, std::size_t rowStride, int first,
                                int last) const {
    first = std::max(first, 0);
    last = std::min(last, npcs_);
    const RuleMask keep = lowBits(slots_);
    const int nr = rows_;
    const unsigned char* bytes = storage_.data();
    for (int p : predicates) {
        switch (laneBytes_) {
            case 1: copyLanes(bytes, nr, p, keep, rows, rowStride, first, last); break;
            case 2: copyLanes(reinterpret_cast<const std::uint16_t*>(bytes), nr, p, keep, rows, rowStride, first, last); break;
            case 4: copyLanes(reinterpret_cast<const std::uint32_t*>(bytes), nr, p, keep, rows, rowStride, first, last); break;
            default: copyLanes(reinterpret_cast<const std::uint64_t*>(bytes), nr, p, keep, rows, rowStride, first, last); break;
        }
    }
}

void BatchedExecutor::run() { run(0, npcs_); }

void BatchedExecutor::run(int first, int last) {
    first = std::max(first, 0);
    last = std::min(last, npcs_);
    if (first >= last) return;
    const int b0 = first / kBlock, b1 = (last - 1) / kBlock + 1;
    unsigned char* st = storage_.data();
    if (columns_ && columnCodeChosen()) {
        runColumns(*columns_, st, static_cast<std::size_t>(rows_), static_cast<std::size_t>(laneBytes_), npcs_, b0, b1);
        return;
    }
    switch (laneBytes_) {
        case 1: runAll<std::uint8_t>(*plan_, offsets_.data(), st, static_cast<std::size_t>(rows_), npcs_, b0, b1); break;
        case 2: runAll<std::uint16_t>(*plan_, offsets_.data(), st, static_cast<std::size_t>(rows_), npcs_, b0, b1); break;
        case 4: runAll<std::uint32_t>(*plan_, offsets_.data(), st, static_cast<std::size_t>(rows_), npcs_, b0, b1); break;
        default: runAll<std::uint64_t>(*plan_, offsets_.data(), st, static_cast<std::size_t>(rows_), npcs_, b0, b1); break;
    }
}

std::size_t BatchedExecutor::bytesPerNpc() const {
    return static_cast<std::size_t>(rows_) * static_cast<std::size_t>(laneBytes_);
}

}  // namespace deixis::ai
