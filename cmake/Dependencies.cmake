# Every external dependency as an imported target; all come from Debian 12 packages (see ./deixis).
find_package(PkgConfig REQUIRED)
find_package(box2d 2.4 CONFIG REQUIRED)          # box2d::box2d
find_package(SDL2 CONFIG REQUIRED)               # SDL2::SDL2
find_package(nlohmann_json 3 CONFIG REQUIRED)    # nlohmann_json::nlohmann_json
find_package(CLI11 CONFIG REQUIRED)              # CLI11::CLI11
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)   # PkgConfig::OSMESA
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)         # PkgConfig::STB (stb_image_write)
find_package(pugixml CONFIG REQUIRED)            # pugixml::pugixml (Tiled .tmx/.tsx maps)
find_package(ZLIB REQUIRED)                      # ZLIB::ZLIB (zlib/gzip-compressed Tiled tile data)
# Debian 12's libzstd-dev ships a CMake config on some builds and not others; pkg-config always works.
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)    # PkgConfig::ZSTD (zstd-compressed tile data)
find_package(Threads REQUIRED)
if(DEIXIS_TESTS)
  find_package(Catch2 2 CONFIG REQUIRED)          # Catch2::Catch2, Catch.cmake
  include(Catch)
endif()
