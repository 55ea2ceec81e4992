file(GLOB_RECURSE ILLUM_TEST_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

# OpenImageIO only here: an independent reader of what illum's own writers store.
find_package(OpenImageIO REQUIRED)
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

add_executable(illum_tests ${ILLUM_TEST_SOURCES} test_main.cpp)
target_link_libraries(illum_tests PRIVATE illum::engine illum::tools GTest::gtest
    OpenImageIO::OpenImageIO illum_warnings)
target_compile_definitions(illum_tests PRIVATE
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ILLUM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
include(GoogleTest)
gtest_discover_tests(illum_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60)

if(TARGET illum_cli)
    add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh
             $<TARGET_FILE:illum_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli-output)
endif()

# The light loops' AVX-512 and AVX2 clones stay vectorized (GCC's target_clones, an
# optimized build without sanitizers: what the benchmarks measure).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64"
   AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT ILLUM_SANITIZE AND NOT ILLUM_BUILD_FUZZERS)
    find_program(ILLUM_OBJDUMP objdump)
    if(ILLUM_OBJDUMP)
        add_test(NAME vectorized
                 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/vectorization/check_vectorized.sh
                         "$<TARGET_OBJECTS:illum>")
    endif()
endif()
