file(GLOB_RECURSE ILLUM_TEST_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

# OpenImageIO (found in the root CMakeLists.txt): an independent reader of what illum's
# own writers store.
if(NOT TARGET OpenImageIO::OpenImageIO)
    message(FATAL_ERROR "the tests need OpenImageIO (apt-get install libopenimageio-dev)")
endif()

add_executable(illum_tests ${ILLUM_TEST_SOURCES} test_main.cpp)
target_link_libraries(illum_tests PRIVATE illum::engine illum::tools GTest::gtest
    OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json illum_warnings)
target_compile_definitions(illum_tests PRIVATE
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ILLUM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
# tests/texture/ loads the texture plugin from the build tree.
if(TARGET illum_textures)
    add_dependencies(illum_tests illum_textures)
endif()
include(GoogleTest)
gtest_discover_tests(illum_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    DISCOVERY_TIMEOUT 60)

if(TARGET illum_cli)
    # tests/scene/cycles_reference_test.cpp renders Blender's exports through the CLI.
    # The definition is that file's alone, so that the others keep their compiler cache.
    set_source_files_properties(scene/cycles_reference_test.cpp PROPERTIES
        COMPILE_DEFINITIONS "ILLUM_CLI=\"$<TARGET_FILE:illum_cli>\"")
    add_dependencies(illum_tests illum_cli)
    add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh
             $<TARGET_FILE:illum_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli-output)
    # The quick look of every model in ../shared/models, skipped (77) without the folder.
    add_test(NAME quick_look_models COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/models_test.sh
             $<TARGET_FILE:illum_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/models-output)
    set_tests_properties(quick_look_models PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
    # A render without textures loads neither the texture plugin nor OpenImageIO.
    add_test(NAME untextured_libraries COMMAND bash
             ${CMAKE_CURRENT_SOURCE_DIR}/cli/untextured_libraries_test.sh
             $<TARGET_FILE:illum_cli> ${PROJECT_SOURCE_DIR}
             ${CMAKE_CURRENT_BINARY_DIR}/untextured-libraries)
    add_test(NAME installed_copy COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/installed_test.sh
             ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
endif()

# Distributed runs under mpirun (engine/cluster/, docs/scaling.md): byte identity, sweeps,
# frames and faults, when the MPI plugin is built and mpirun is installed.
find_program(ILLUM_MPIRUN mpirun)
# The README's "Using it" lines, as written, small (ILLUM_MAX_WIDTH); its mpirun line
# when the MPI plugin is built and mpirun is installed.
if(TARGET illum_cli)
    if(TARGET illum_mpi AND ILLUM_MPIRUN)
        set(ILLUM_README_MPI on)
    else()
        set(ILLUM_README_MPI off)
    endif()
    add_test(NAME readme_lines COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/readme_lines.sh
             $<TARGET_FILE:illum_cli> ${PROJECT_SOURCE_DIR}
             ${CMAKE_CURRENT_BINARY_DIR}/readme-lines ${ILLUM_README_MPI})
    set_tests_properties(readme_lines PROPERTIES TIMEOUT 120)
    # scenes/model.glb is illum export of its source scene, byte for byte.
    add_test(NAME model_glb_reproducible COMMAND bash -c
             "\"$1\" export \"$2/tests/tools/model-source.json\" -o \"$3\" && cmp \"$3\" \"$2/scenes/model.glb\""
             model_glb_reproducible $<TARGET_FILE:illum_cli> ${PROJECT_SOURCE_DIR}
             ${CMAKE_CURRENT_BINARY_DIR}/model.glb)
endif()
if(TARGET illum_cli AND TARGET illum_mpi AND ILLUM_MPIRUN)
    add_test(NAME mpi COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_test.sh
             $<TARGET_FILE:illum_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi-output)
    set_tests_properties(mpi PROPERTIES TIMEOUT 900)
endif()

# bench/povray_compare.py: one scene converted to POV-Ray SDL, rendered by both at 32x18
# and matched (exit 77, skipped, without povray or idiff); a scene it cannot map is
# refused with the field's name.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    # tests/tools/check_report_test.cpp reads its JUnit XML back with junit_check.py.
    target_compile_definitions(illum_tests PRIVATE ILLUM_PYTHON3="${Python3_EXECUTABLE}")
endif()
# The glTF importer's test files (tests/data/gltf) and the gltf fuzzer's seeds
# (tests/fuzz/corpus/gltf) are what tests/tools/make_gltf.py writes, byte for byte.
if(Python3_Interpreter_FOUND)
    add_test(NAME gltf_data_reproducible
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_gltf.py --check
                     ${CMAKE_CURRENT_SOURCE_DIR}/data/gltf ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/gltf)
    # tests/data/textures: the checker of known texels and its quad are the script's.
    add_test(NAME texture_data_reproducible
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_textures.py
                     --check ${CMAKE_CURRENT_SOURCE_DIR}/data/textures)
endif()
# bench/mpi_model.py's closed forms: equal tiles scale by P, one expensive tile caps the
# speed-up, an empty broadcast costs its tree levels' latency (docs/scaling.md).
if(Python3_Interpreter_FOUND)
    add_test(NAME mpi_model
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/mpi_model_test.py)
endif()
if(TARGET illum_cli AND Python3_Interpreter_FOUND)
    add_test(NAME povray_compare
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/povray_compare.py
                     --illum $<TARGET_FILE:illum_cli> --size 32x18 --runs 0
                     ${PROJECT_SOURCE_DIR}/bench/povray/glass-spheres-fog.json)
    set_tests_properties(povray_compare PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60)
    add_test(NAME povray_convert_refuses
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/povray_compare.py
                     --convert-only ${PROJECT_SOURCE_DIR}/scenes/glass-sphere-fog.json)
    set_tests_properties(povray_convert_refuses PROPERTIES
        PASS_REGULAR_EXPRESSION "render\\.spp: only 1 is mapped")
endif()

# The vectorized loops' AVX-512 and AVX2 variants stay vectorized (core/vectorize.h, an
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
