cmake_minimum_required(VERSION 3.25)
project(illum VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Debian's tinyobjloader exports only a "NONE" configuration.
set(CMAKE_MAP_IMPORTED_CONFIG_RELEASE Release RelWithDebInfo NONE "")
set(CMAKE_MAP_IMPORTED_CONFIG_DEBUG Debug RelWithDebInfo NONE "")
set(CMAKE_MAP_IMPORTED_CONFIG_RELWITHDEBINFO RelWithDebInfo Release NONE "")

option(ILLUM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ILLUM_BUILD_APPS "Build the illum command" ON)
option(ILLUM_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(ILLUM_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(ILLUM_SANITIZE "Build every target with AddressSanitizer + UBSan" OFF)
option(ILLUM_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
# A bench-only build: the render path compiled without these model features (names as
# in bench/feature_cost.py: spot-cones, radial-attenuation, fog, transmission,
# vertex-shading, shadows, mirror-reflection, strip-lights, or all), for the feature
# benchmark only (engine/core/compiled_features.h). Empty for every other build.
set(ILLUM_BENCH_LEAVE_OUT "" CACHE STRING
    "Bench-only build: model features left out of the render path")
if(ILLUM_BENCH_LEAVE_OUT AND (ILLUM_BUILD_TESTS OR ILLUM_BUILD_APPS))
    message(FATAL_ERROR "ILLUM_BENCH_LEAVE_OUT makes a bench-only build, whose renders of "
            "scenes that use a left-out feature are wrong: configure it with "
            "-DILLUM_BUILD_TESTS=OFF -DILLUM_BUILD_APPS=OFF (bench/feature_cost.py does)")
endif()

# Sanitizers apply to every target of the project (engine, apps, tests, benchmarks);
# system libraries (Embree, TBB, OpenImageIO) stay uninstrumented.
# tests/sanitizers/ holds the runtime options CI uses.
set(ILLUM_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
if(ILLUM_SANITIZE OR ILLUM_BUILD_FUZZERS)
    add_compile_options(${ILLUM_SANITIZER_FLAGS})
    add_link_options(${ILLUM_SANITIZER_FLAGS})
endif()
if(ILLUM_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "ILLUM_BUILD_FUZZERS needs clang (libFuzzer), e.g. "
                "-DCMAKE_CXX_COMPILER=clang++-14; got ${CMAKE_CXX_COMPILER_ID}")
    endif()
    # Coverage instrumentation everywhere; only the fuzzer executables link libFuzzer.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_library(illum_warnings INTERFACE)
# Under the sanitizers GCC 12 reports maybe-uninitialized falsely inside libstdc++ (its
# <regex> NFA states, seen in the tests), so that one warning is off there. Every member
# of the plain scene structs has a default, so an aggregate initializer that leaves the
# last ones out means those defaults: missing-field-initializers is off.
target_compile_options(illum_warnings INTERFACE -Wall -Wextra -Wpedantic
    -Wno-missing-field-initializers
    $<$<BOOL:${ILLUM_WARNINGS_AS_ERRORS}>:-Werror>
    $<$<AND:$<BOOL:${ILLUM_SANITIZE}>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)

find_package(embree 3 REQUIRED)
# Images through each format's own library (engine/image): a process that links
# OpenImageIO loads some 250 shared libraries at start, which took longer than many
# renders (docs/performance.md, "Start-up").
find_package(PNG REQUIRED)
find_package(OpenEXR 3 CONFIG REQUIRED)
find_package(TIFF REQUIRED)
find_package(JPEG REQUIRED)
find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(ZLIB REQUIRED)
# glTF 2.0 (engine/scene/gltf_file.cpp): Debian's libtinygltf-dev, its header only; the
# one implementation file is compiled with the engine.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
# Distributed renders under mpirun (engine/cluster/, docs/scaling.md): on when Open MPI is
# installed (libopenmpi-dev); without it everything else builds and runs alike.
find_package(MPI COMPONENTS CXX QUIET)
option(ILLUM_MPI "Build the MPI plugin for distributed renders" ${MPI_CXX_FOUND})
if(ILLUM_MPI AND NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "ILLUM_MPI is on but no MPI was found (apt-get install "
            "libopenmpi-dev openmpi-bin)")
endif()

# Textures (engine/texture/): OpenImageIO's TextureSystem in a plugin of its own,
# libillum_textures.so, loaded only for a scene with textures. Also the tests' independent
# reader of illum's own images.
find_package(OpenImageIO QUIET)
if(TARGET OpenImageIO::OpenImageIO)
    # Debian bookworm's OpenImageIO config names /usr/include/opencv4 even when OpenCV's
    # headers are not installed; drop include paths that do not exist.
    get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
    set(_oiio_existing_includes "")
    foreach(_dir IN LISTS _oiio_includes)
        if(EXISTS "${_dir}")
            list(APPEND _oiio_existing_includes "${_dir}")
        endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing_includes}")
endif()
option(ILLUM_TEXTURES "Build the texture plugin (OpenImageIO)" ${OpenImageIO_FOUND})
if(ILLUM_TEXTURES AND NOT OpenImageIO_FOUND)
    message(FATAL_ERROR "ILLUM_TEXTURES is on but OpenImageIO was not found (apt-get "
            "install libopenimageio-dev)")
endif()
# The plugins (MPI, textures) go to lib/illum/ beside the command's bin/, in the build
# tree as installed: ILLUM_PLUGIN_DIR is that folder relative to bin/.
include(GNUInstallDirs)
file(RELATIVE_PATH ILLUM_PLUGIN_DIR /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR}/illum)

add_subdirectory(engine)
if(ILLUM_BUILD_APPS OR ILLUM_BUILD_TESTS OR ILLUM_BUILD_BENCHMARKS)
    add_subdirectory(tools)
endif()
if(ILLUM_BUILD_APPS)
    find_package(CLI11 REQUIRED)
    add_subdirectory(apps)
endif()
if(ILLUM_BUILD_TESTS)
    find_package(GTest REQUIRED)
    enable_testing()
    add_subdirectory(tests)
endif()
if(ILLUM_BUILD_BENCHMARKS)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
if(ILLUM_BUILD_FUZZERS)
    add_subdirectory(tests/fuzz)
endif()
