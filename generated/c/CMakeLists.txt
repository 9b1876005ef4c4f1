# Generated from schema/ob3d.yaml, schema version 1.32, by ob3d generate v0.1.0; do not edit.
# Copied from generator/ob3dgen/runtime/c/CMakeLists.txt.
cmake_minimum_required(VERSION 3.16)
project(ob3d VERSION 0.1.0 LANGUAGES C)

# Strict by default: the generated code must compile cleanly under these.
option(OB3D_WERROR "Treat warnings as errors" ON)
option(OB3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

set(OB3D_WARNINGS -Wall -Wextra -Wpedantic -Wconversion -Wshadow)
if(OB3D_WERROR)
  list(APPEND OB3D_WARNINGS -Werror)
endif()

add_library(ob3d src/ob3d_rt.c src/ob3d_codec.c src/ob3d_json.c)
# The generated decoders call the runtime's small readers across translation
# units; link-time optimization lets the compiler inline them.
include(CheckIPOSupported)
check_ipo_supported(RESULT OB3D_IPO OUTPUT OB3D_IPO_WHY)
if(OB3D_IPO AND CMAKE_BUILD_TYPE STREQUAL "Release")
  set_property(TARGET ob3d PROPERTY INTERPROCEDURAL_OPTIMIZATION TRUE)
endif()
target_include_directories(ob3d PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include/ob3d>)
target_compile_options(ob3d PRIVATE ${OB3D_WARNINGS})
find_library(OB3D_LIBM m)
if(OB3D_LIBM)
  target_link_libraries(ob3d PUBLIC ${OB3D_LIBM})
endif()

add_executable(ob3d-c cli/ob3d_c.c)
target_link_libraries(ob3d-c PRIVATE ob3d)
target_compile_options(ob3d-c PRIVATE ${OB3D_WARNINGS})

add_executable(test_ob3d tests/test_ob3d.c)
target_link_libraries(test_ob3d PRIVATE ob3d)
target_compile_options(test_ob3d PRIVATE ${OB3D_WARNINGS})

add_executable(fuzz_replay fuzz/fuzz_decode.c)
target_compile_definitions(fuzz_replay PRIVATE OB3D_FUZZ_MAIN)
target_link_libraries(fuzz_replay PRIVATE ob3d)

if(OB3D_SANITIZE)
  foreach(t ob3d ob3d-c test_ob3d fuzz_replay)
    target_compile_options(${t} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${t} PRIVATE -fsanitize=address,undefined)
  endforeach()
endif()

enable_testing()
add_test(NAME test_ob3d COMMAND test_ob3d)

include(GNUInstallDirs)
install(TARGETS ob3d ob3d-c EXPORT ob3dTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES include/ob3d.h include/ob3d_rt.h include/ob3d_errors.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ob3d)
install(EXPORT ob3dTargets NAMESPACE ob3d:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ob3d)

include(CMakePackageConfigHelpers)
configure_package_config_file(ob3dConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ob3dConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ob3d)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ob3dConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ob3dConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/ob3dConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ob3d)
configure_file(ob3d.pc.in ${CMAKE_CURRENT_BINARY_DIR}/ob3d.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ob3d.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
