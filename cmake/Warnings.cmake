# Compiler flags every project target gets: warnings, and the floating-point rules of docs/architecture.md (Determinism).
add_library(deixis_warnings INTERFACE)
target_compile_options(deixis_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused -Woverloaded-virtual
  # Determinism: no fused multiply-add contraction, no fast-math, no -march=native.
  -ffp-contract=off -fno-fast-math
  # GCC 12 warns -Wrestrict on `"'" + std::string(x)` once inlined deep enough (GCC bug 105329, fixed in
  # 13): a false positive that only shows in some optimised builds, so it is off for GCC before 13.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(DEIXIS_WERROR)
  target_compile_options(deixis_warnings INTERFACE -Werror)
endif()
