// The batched executor's closure as x86-64 machine code: straight-line AVX-512 over one 64-byte column.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "batched_plan.hpp"

namespace deixis::ai::detail {

/// Pages of machine code, written once and then only executable (never writable and executable at once).
class CodePages {
public:
    CodePages(const std::vector<std::uint8_t>& code);
    ~CodePages();
    CodePages(const CodePages&) = delete;
    CodePages& operator=(const CodePages&) = delete;
    const std::uint8_t* data() const { return pages_; }
    bool ok() const { return pages_ != nullptr; }

private:
    std::uint8_t* pages_ = nullptr;
    std::size_t bytes_ = 0;
};

/// One compiled run of the plan: fn(scratch, column) with scratch rows 64 bytes apart and the block's
/// storage rows `rowBytes` apart from `column`. A recursive block is a segment of its own, which the caller
/// repeats until its heads stop changing and then copies its kept predicates out.
struct ColumnSegment {
    using Fn = void (*)(unsigned char* scratch, unsigned char* column);
    Fn fn = nullptr;
    Fn firstPass = nullptr;            // recursive: the first pass, with the block's clears (fn has none)
    bool recursive = false;
    std::vector<std::uint32_t> heads;  // scratch rows (recursive)
    std::vector<RowCopy> outputs;      // copied out after the fixpoint (recursive)
};

/// The whole closure of a plan for one 64-byte column of a block: on the 1000-rule bench brain 400 rows
/// of 64 bytes (25 KB) stay in the L1 cache, and no instruction pays a kernel call: the paper's
/// straight-line code, compiled from the brain when the executor is made.
struct ColumnProgram {
    std::unique_ptr<CodePages> code;
    std::vector<ColumnSegment> segments;
    std::size_t maxHeads = 0;
    std::uint32_t rows = 0;
    std::size_t rowBytes = 0;  // between two storage rows of a block
};

/// Bytes of one column: one AVX-512 vector of lanes (64 NPCs up to 8 slots).
inline constexpr std::size_t kJitColumnBytes = 64;

/// Whether this process can run the compiled closure: x86-64 Linux and a CPU (and OS) with AVX-512F.
bool columnCodeAvailable();
/// The plan compiled for columns of a block whose storage rows are rowBytes apart; null when
/// columnCodeAvailable() is false or the code pages cannot be had.
std::shared_ptr<const ColumnProgram> compileColumns(const ClosurePlan& plan, std::size_t rowBytes);
/// Calls one entry of compiled code (the only way in: see its definition).
void callColumnCode(ColumnSegment::Fn fn, unsigned char* scratch, unsigned char* column);
/// The closure of one column: `scratch` (64-byte aligned) holds rows * 64 + maxHeads * 64 bytes.
void runColumn(const ColumnProgram& program, unsigned char* scratch, unsigned char* column);

/// The floor's shape of the compiled code: `program`'s instructions in order, every register folded
/// into a 4 KB window (operands in its first three quarters, destinations in the last), recursive
/// blocks once; fn(window, nullptr) runs one column. Null when columnCodeAvailable() is false.
std::unique_ptr<ColumnProgram> compileFloorColumns(const Program& program);

}  // namespace deixis::ai::detail
