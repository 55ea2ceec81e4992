file(GLOB_RECURSE ILLUM_TEST_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)

add_executable(illum_tests ${ILLUM_TEST_SOURCES} test_main.cpp)
target_link_libraries(illum_tests PRIVATE illum::engine GTest::gtest illum_warnings)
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
