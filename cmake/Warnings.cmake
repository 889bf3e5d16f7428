# Compiler flags every project target gets: warnings, and the floating-point rules of DESIGN.md.
add_library(deixis_warnings INTERFACE)
target_compile_options(deixis_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Wunused -Woverloaded-virtual
  # Determinism: no fused multiply-add contraction, no fast-math, no -march=native.
  -ffp-contract=off -fno-fast-math)
if(DEIXIS_WERROR)
  target_compile_options(deixis_warnings INTERFACE -Werror)
endif()
