# ASan + UBSan for the Debug build (DEIXIS_BUILD_TYPE=Debug ./deixis ...).
add_library(deixis_sanitizers INTERFACE)
if(DEIXIS_SANITIZE)
  set(_san -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_options(deixis_sanitizers INTERFACE ${_san})
  target_link_options(deixis_sanitizers INTERFACE ${_san})
endif()
