# Generated from schema/ob3d.yaml, schema version 1.41, by ob3d generate v0.2.0; do not edit.
cmake_minimum_required(VERSION 3.16)
project(ob3d VERSION 1.41.0 LANGUAGES C
  DESCRIPTION "Lossless reader and writer of the OB3D format, generated from its schema 1.41"
  HOMEPAGE_URL "https://github.com/ob3d-toolkit/ob3d")
include(GNUInstallDirs)

# Built on its own, the project builds its CLI, tests and fuzz replay too;
# pulled in with add_subdirectory or FetchContent, only the library.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(OB3D_TOP_LEVEL ON)
else()
  set(OB3D_TOP_LEVEL OFF)
endif()
option(OB3D_BUILD_CLI "Build the ob3d-c command" ${OB3D_TOP_LEVEL})
option(OB3D_BUILD_TESTS "Build the unit tests and the fuzz replay" ${OB3D_TOP_LEVEL})
option(OB3D_WERROR "Treat warnings as errors (the toolkit's own builds turn it on)" OFF)
option(OB3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OB3D_LTO "Link-time optimization where the installed library stays linkable by any compiler" ON)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

set(OB3D_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(OB3D_WERROR)
  list(APPEND OB3D_WARNINGS -Werror)
endif()

# The sources once, as objects: the library (static or, with
# BUILD_SHARED_LIBS, shared) is made of them, and the unit tests, which
# also test the runtime's internals, link them directly.
add_library(ob3d_objects OBJECT src/ob3d_rt.c src/ob3d_container.c src/ob3d_codec.c src/ob3d_json.c src/ob3d_check.c src/ob3d_validate.c)
target_include_directories(ob3d_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>)
target_compile_options(ob3d_objects PRIVATE ${OB3D_WARNINGS})
# Only what the public headers declare OB3D_API leaves the shared library.
set_target_properties(ob3d_objects PROPERTIES C_VISIBILITY_PRESET hidden POSITION_INDEPENDENT_CODE ON)
# The decoders call the runtime's small readers across translation units, so
# link-time optimization pays. GCC's fat LTO objects keep real code beside
# the LTO data, so the installed archive links with any compiler; clang has
# no such mode, so it builds without.
if(OB3D_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT OB3D_IPO OUTPUT OB3D_IPO_WHY)
  if(OB3D_IPO)
    set_property(TARGET ob3d_objects PROPERTY INTERPROCEDURAL_OPTIMIZATION TRUE)
    target_compile_options(ob3d_objects PRIVATE -ffat-lto-objects)
  endif()
endif()

add_library(ob3d $<TARGET_OBJECTS:ob3d_objects>)
add_library(ob3d::ob3d ALIAS ob3d)
target_include_directories(ob3d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ob3d>)
# libob3d.so.1.41: every schema version may change the layout of the
# document structs, so each one is its own ABI, as OpenSSL names libssl.so.1.1.
set_target_properties(ob3d PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} C_VISIBILITY_PRESET hidden)
# libm by its name, not by the path found here: the exported target and
# ob3dConfig.cmake are read on other machines, where the path may differ.
include(CheckLibraryExists)
check_library_exists(m floor "" OB3D_HAVE_LIBM)
if(OB3D_HAVE_LIBM)
  target_link_libraries(ob3d PUBLIC m)
  target_link_libraries(ob3d_objects PUBLIC m)
endif()

set(OB3D_PROGRAMS)
if(OB3D_BUILD_CLI)
  add_executable(ob3d-c cli/ob3d_c.c)
  target_link_libraries(ob3d-c PRIVATE ob3d)
  target_compile_options(ob3d-c PRIVATE ${OB3D_WARNINGS})
  # installed beside a shared libob3d, the program finds it from where it is (any prefix)
  file(RELATIVE_PATH OB3D_BIN_TO_LIB "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${CMAKE_INSTALL_LIBDIR}")
  set_target_properties(ob3d-c PROPERTIES INSTALL_RPATH "$ORIGIN/${OB3D_BIN_TO_LIB}")
  list(APPEND OB3D_PROGRAMS ob3d-c)
endif()

if(OB3D_BUILD_TESTS)
  add_executable(test_ob3d tests/test_ob3d.c)
  target_link_libraries(test_ob3d PRIVATE ob3d_objects)
  target_compile_options(test_ob3d PRIVATE ${OB3D_WARNINGS})

  add_executable(fuzz_replay fuzz/fuzz_decode.c)
  target_compile_definitions(fuzz_replay PRIVATE OB3D_FUZZ_MAIN)
  target_link_libraries(fuzz_replay PRIVATE ob3d_objects)
  list(APPEND OB3D_PROGRAMS test_ob3d fuzz_replay)

  enable_testing()
  add_test(NAME test_ob3d COMMAND test_ob3d)
endif()

if(OB3D_SANITIZE)
  foreach(t ob3d_objects ${OB3D_PROGRAMS})
    target_compile_options(${t} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${t} PRIVATE -fsanitize=address,undefined)
  endforeach()
  target_link_options(ob3d PUBLIC -fsanitize=address,undefined)
endif()

set(OB3D_INSTALLED ob3d)
if(OB3D_BUILD_CLI)
  list(APPEND OB3D_INSTALLED ob3d-c)
endif()
install(TARGETS ${OB3D_INSTALLED} EXPORT ob3dTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The public headers only: the runtime's internals (src/ob3d_rt.h) stay behind.
install(FILES include/ob3d.h include/ob3d_types.h include/ob3d_errors.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ob3d)
install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/licenses/ob3d)
install(EXPORT ob3dTargets NAMESPACE ob3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ob3d)

include(CMakePackageConfigHelpers)
configure_package_config_file(ob3dConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ob3dConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ob3d)
# Same major and minor: a schema version is an ABI (see SOVERSION above).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ob3dConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ob3dConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ob3dConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ob3d)
file(RELATIVE_PATH OB3D_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(ob3d.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ob3d.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ob3d.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
