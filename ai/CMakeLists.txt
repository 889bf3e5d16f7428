# deixis_ai: the role-passing library. Standard library only: no Box2D, SDL, GL or file I/O.
file(GLOB DEIXIS_AI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB DEIXIS_AI_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/deixis/ai/*.hpp)
add_library(deixis_ai STATIC ${DEIXIS_AI_SOURCES})
add_library(deixis::ai ALIAS deixis_ai)
# The public headers as a file set: in the tree they are included from ai/include, installed from the
# prefix's include/; ai/src stays private and is never installed.
target_sources(deixis_ai PUBLIC FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include
                                FILES ${DEIXIS_AI_HEADERS})
target_include_directories(deixis_ai PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(deixis_ai PUBLIC cxx_std_20)  # the headers use std::span
# Warnings and sanitizers are flags of this build, not requirements of the library: an installed
# package must not push -Werror or ASan onto a consumer, so both stay out of the exported interface.
target_link_libraries(deixis_ai PRIVATE $<BUILD_INTERFACE:deixis_warnings>
                                PUBLIC $<BUILD_INTERFACE:deixis_sanitizers>)
set_target_properties(deixis_ai PROPERTIES EXPORT_NAME ai)

# --- Installed package: find_package(deixis_ai) -> deixis::ai --------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(DEIXIS_AI_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/deixis_ai)
install(TARGETS deixis_ai EXPORT deixis_aiTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT deixis_ai
        FILE_SET HEADERS DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT deixis_ai
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})  # consumers on CMake < 3.23 ignore file sets
install(EXPORT deixis_aiTargets NAMESPACE deixis:: DESTINATION ${DEIXIS_AI_CMAKE_DIR} COMPONENT deixis_ai)
# A sanitized archive (the Debug build) cannot link without the sanitizer runtimes: the config says
# so in deixis_ai_SANITIZE_FLAGS (empty otherwise) and leaves the choice to the consumer.
if(DEIXIS_SANITIZE)
  get_target_property(DEIXIS_AI_SANITIZE_FLAGS deixis_sanitizers INTERFACE_LINK_OPTIONS)
else()
  set(DEIXIS_AI_SANITIZE_FLAGS "")
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/deixis_aiConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/deixis_aiConfig.cmake
                              INSTALL_DESTINATION ${DEIXIS_AI_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/deixis_aiConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/deixis_aiConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/deixis_aiConfigVersion.cmake
        DESTINATION ${DEIXIS_AI_CMAKE_DIR} COMPONENT deixis_ai)
