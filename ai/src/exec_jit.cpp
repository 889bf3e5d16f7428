// Compiles a closure plan to AVX-512 machine code for one 64-byte column, and runs it.
#include "exec_jit.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__)
#include <sys/mman.h>
#include <unistd.h>
#define DEIXIS_COLUMN_CODE 1
#endif

namespace deixis::ai::detail {

#ifdef DEIXIS_COLUMN_CODE

CodePages::CodePages(const std::vector<std::uint8_t>& code) {
    const auto page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    bytes_ = std::max<std::size_t>(page, (code.size() + page - 1) / page * page);
    void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return;
    std::memcpy(p, code.data(), code.size());
    // Writable while written, then executable and no longer writable.
    if (mprotect(p, bytes_, PROT_READ | PROT_EXEC) != 0) {
        munmap(p, bytes_);
        return;
    }
    pages_ = static_cast<std::uint8_t*>(p);
}

CodePages::~CodePages() {
    if (pages_) munmap(pages_, bytes_);
}

namespace {

// The few AVX-512F instructions the closure needs, each on zmm0..zmm7 and a [base + disp32] operand.
// EVEX: 62, then R X B R' 0 0 m m (inverted register extensions, all 1 for registers below 8; mm the
// opcode map), W v v v v 1 p p (vvvv: the inverted second source; pp: 01 = 66, 10 = F3), z L'L b V' a a a
// (L'L = 10: 512 bits; V' = 1 inverted), opcode, ModRM, disp32 (mod 10, never the compressed disp8).
constexpr std::uint8_t kRdi = 7;  // first argument: the scratch
constexpr std::uint8_t kRsi = 6;  // second argument: the block's column in storage

class Emitter {
public:
    std::vector<std::uint8_t> code;

    void loadRow(int zmm, std::uint8_t base, std::int64_t disp) { evex(0xF1, 0x02, 0xF, zmm, 0x6F, base, disp); }  // vmovdqu64 zmm, m
    void storeRow(int zmm, std::uint8_t base, std::int64_t disp) { evex(0xF1, 0x02, 0xF, zmm, 0x7F, base, disp); }  // vmovdqu64 m, zmm
    void andRow(int zmm, std::uint8_t base, std::int64_t disp) { evex(0xF1, 0x01, ~zmm & 0xF, zmm, 0xDB, base, disp); }  // vpandq zmm, zmm, m
    void orRow(int zmm, std::uint8_t base, std::int64_t disp) { evex(0xF1, 0x01, ~zmm & 0xF, zmm, 0xEB, base, disp); }   // vporq zmm, zmm, m
    // vpternlogq zmm, zmm, m, 0x50: zmm & ~m (the truth table of A & ~C, A = B = zmm).
    void andNotRow(int zmm, std::uint8_t base, std::int64_t disp) {
        evex(0xF3, 0x01, ~zmm & 0xF, zmm, 0x25, base, disp);
        code.push_back(0x50);
    }
    void zero(int zmm) { evexReg(0xF1, zmm, 0xEF); }  // vpxorq zmm, zmm, zmm
    void ones(int zmm) {                                  // vpternlogq zmm, zmm, zmm, 0xff
        evexReg(0xF3, zmm, 0x25);
        code.push_back(0xFF);
    }
    void ret() {
        code.insert(code.end(), {0xC5, 0xF8, 0x77});  // vzeroupper: no SSE code after it pays for dirty uppers
        code.push_back(0xC3);
    }
    bool empty() const { return code.empty(); }

private:
    void evex(std::uint8_t p0, std::uint8_t pp, int vvvv, int zmm, std::uint8_t opcode, std::uint8_t base, std::int64_t disp) {
        code.insert(code.end(), {0x62, p0, static_cast<std::uint8_t>(0x80 | (vvvv & 0xF) << 3 | 0x04 | pp), 0x48, opcode,
                                 static_cast<std::uint8_t>(0x80 | (zmm & 7) << 3 | base)});
        const auto d = static_cast<std::uint32_t>(static_cast<std::int32_t>(disp));
        for (int i = 0; i < 4; ++i) code.push_back(static_cast<std::uint8_t>(d >> (8 * i)));
    }
    // Register form, every operand zmm: 66 prefix, W1, both sources `zmm`.
    void evexReg(std::uint8_t p0, int zmm, std::uint8_t opcode) {
        code.insert(code.end(), {0x62, p0, static_cast<std::uint8_t>(0x80 | (~zmm & 0xF) << 3 | 0x04 | 0x01), 0x48, opcode,
                                 static_cast<std::uint8_t>(0xC0 | (zmm & 7) << 3 | (zmm & 7))});
    }
};

// One instruction over a column: zmm0 = p0 & .. & ~(n0 | ..), or-ed into dst or stored.
void emitInstr(Emitter& e, const Instr& in, const std::uint32_t* operands, std::int64_t dst, auto&& operandAt) {
    if (in.clear) {
        e.zero(0);
        e.storeRow(0, kRdi, dst);
        return;
    }
    const std::uint32_t* op = operands + in.firstOperand;
    if (in.numPositive == 0) e.ones(0);
    for (int i = 0; i < in.numPositive; ++i) {
        if (i == 0) e.loadRow(0, kRdi, operandAt(op[i]));
        else e.andRow(0, kRdi, operandAt(op[i]));
    }
    for (int i = 0; i < in.numNegative; ++i) e.andNotRow(0, kRdi, operandAt(op[in.numPositive + i]));
    if (in.accumulate) e.orRow(0, kRdi, dst);
    e.storeRow(0, kRdi, dst);
}

template <class Fn>
Fn entry(const std::uint8_t* at) {
    Fn fn;
    std::memcpy(&fn, &at, sizeof fn);
    return fn;
}

}  // namespace

bool columnCodeAvailable() {
    static const bool available = __builtin_cpu_supports("avx512f");
    return available;
}

std::shared_ptr<const ColumnProgram> compileColumns(const ClosurePlan& plan, std::size_t rowBytes) {
    if (!columnCodeAvailable()) return nullptr;
    // Every operand is [base + disp32]: a brain whose rows lie farther apart keeps the kernels.
    std::uint64_t farthest = static_cast<std::uint64_t>(plan.rows) * kJitColumnBytes;
    for (const RowCopy& c : plan.inputs)
        if (c.predicate != kZeroRow) farthest = std::max<std::uint64_t>(farthest, (c.predicate + std::uint64_t{1}) * rowBytes);
    for (const RowCopy& c : plan.outputs) farthest = std::max<std::uint64_t>(farthest, (c.predicate + std::uint64_t{1}) * rowBytes);
    if (farthest > static_cast<std::uint64_t>(INT32_MAX)) return nullptr;
    auto out = std::make_shared<ColumnProgram>();
    out->rows = plan.rows;
    out->maxHeads = plan.maxHeads;
    out->rowBytes = rowBytes;
    // Every segment's code goes into one buffer; entry points are fixed once the pages exist.
    Emitter e;
    std::vector<std::size_t> starts;
    auto row = [](std::uint32_t r) { return static_cast<std::int64_t>(r) * static_cast<std::int64_t>(kJitColumnBytes); };
    auto storage = [&](std::uint32_t p) { return static_cast<std::int64_t>(p) * static_cast<std::int64_t>(rowBytes); };
    std::size_t open = 0;  // start of the segment being written
    auto close = [&] {
        e.ret();
        starts.push_back(open);
        open = e.code.size();
    };
    for (const RowCopy& c : plan.inputs) {
        if (c.predicate == kZeroRow) e.zero(0);
        else e.loadRow(0, kRsi, storage(c.predicate));
        e.storeRow(0, kRdi, row(c.row));
    }
    bool pending = true;  // the inputs, or non-recursive blocks, not yet closed into a segment
    auto instrs = [&](const ProgramBlock& blk, bool clears) {
        for (std::uint32_t i = blk.firstInstr; i < blk.firstInstr + blk.numInstrs; ++i)
            if (clears || !plan.instrs[i].clear) emitInstr(e, plan.instrs[i], plan.operands.data(), row(plan.instrs[i].dst), row);
    };
    for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
        const ProgramBlock& blk = plan.blocks[b];
        if (!blk.recursive) {
            instrs(blk, true);
            for (std::uint32_t k = plan.outputStart[b]; k < plan.outputStart[b + 1]; ++k) {
                e.loadRow(0, kRdi, row(plan.outputs[k].row));
                e.storeRow(0, kRsi, storage(plan.outputs[k].predicate));
            }
            pending = true;
            continue;
        }
        if (pending) {
            close();
            out->segments.push_back({});
        }
        // A recursive block: its first pass (with its clears) and the later ones, each a segment's entry.
        instrs(blk, true);
        close();
        instrs(blk, false);
        close();
        ColumnSegment s;
        s.recursive = true;
        s.heads = blk.heads;
        s.outputs.assign(plan.outputs.begin() + plan.outputStart[b], plan.outputs.begin() + plan.outputStart[b + 1]);
        out->segments.push_back(std::move(s));
        pending = false;
    }
    if (pending) {
        close();
        out->segments.push_back({});
    }
    out->code = std::make_unique<CodePages>(e.code);
    if (!out->code->ok()) return nullptr;
    std::size_t next = 0;  // entries in segment order: one per plain segment, two per recursive one
    for (ColumnSegment& s : out->segments) {
        if (s.recursive) s.firstPass = entry<ColumnSegment::Fn>(out->code->data() + starts[next++]);
        s.fn = entry<ColumnSegment::Fn>(out->code->data() + starts[next++]);
    }
    return out;
}

std::unique_ptr<ColumnProgram> compileFloorColumns(const Program& program) {
    if (!columnCodeAvailable()) return nullptr;
    constexpr std::uint32_t rows = 4096 / kJitColumnBytes, reads = rows - rows / 4, writes = rows / 4;
    auto out = std::make_unique<ColumnProgram>();
    out->rows = rows;
    Emitter e;
    auto operand = [&](std::uint32_t r) { return static_cast<std::int64_t>(r % reads * kJitColumnBytes); };
    for (const Instr& in : program.instrs)
        emitInstr(e, in, program.operands.data(), static_cast<std::int64_t>((reads + in.dst % writes) * kJitColumnBytes), operand);
    e.ret();
    out->code = std::make_unique<CodePages>(e.code);
    if (!out->code->ok()) return nullptr;
    ColumnSegment all;
    all.fn = entry<ColumnSegment::Fn>(out->code->data());
    out->segments.push_back(std::move(all));
    return out;
}

#else

CodePages::CodePages(const std::vector<std::uint8_t>&) {}
CodePages::~CodePages() = default;
bool columnCodeAvailable() { return false; }
std::shared_ptr<const ColumnProgram> compileColumns(const ClosurePlan&, std::size_t) { return nullptr; }
std::unique_ptr<ColumnProgram> compileFloorColumns(const Program&) { return nullptr; }

#endif

// Every call into the compiled code goes through here. Clang's -fsanitize=function (in the fuzz build's
// undefined-behaviour set) checks a signature it places before each function it compiles: this code has
// none, and the page before it may not be mapped.
#ifdef __clang__
__attribute__((noinline, no_sanitize("function")))
#endif
void callColumnCode(ColumnSegment::Fn fn, unsigned char* scratch, unsigned char* column) {
    fn(scratch, column);
}

void runColumn(const ColumnProgram& program, unsigned char* scratch, unsigned char* column) {
    unsigned char* before = scratch + static_cast<std::size_t>(program.rows) * kJitColumnBytes;
    for (const ColumnSegment& s : program.segments) {
        if (!s.recursive) {
            callColumnCode(s.fn, scratch, column);
            continue;
        }
        runToFixpoint(s.heads, kJitColumnBytes, before, [&](std::uint32_t head) { return scratch + head * kJitColumnBytes; },
                      [&](bool firstPass) { callColumnCode(firstPass ? s.firstPass : s.fn, scratch, column); });
        for (const RowCopy& c : s.outputs)
            std::memcpy(column + c.predicate * program.rowBytes, scratch + c.row * kJitColumnBytes, kJitColumnBytes);
    }
}

}  // namespace deixis::ai::detail
