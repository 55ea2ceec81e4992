# libFuzzer targets (ILLUM_BUILD_FUZZERS=ON, clang only). The root CMakeLists.txt adds
# -fsanitize=fuzzer-no-link,address,undefined to every target, so the engine they link
# is instrumented too; these executables add libFuzzer's main (-fsanitize=fuzzer).
# Run one: build-fuzz/tests/fuzz/scene_fuzzer -max_total_time=60 CORPUS_DIR
# (.ci/run does this over a copy of tests/fuzz/corpus/*).
foreach(fuzzer scene_fuzzer obj_fuzzer)
    add_executable(${fuzzer} ${fuzzer}.cpp)
    target_link_libraries(${fuzzer} PRIVATE illum::engine nlohmann_json::nlohmann_json
                          ZLIB::ZLIB illum_warnings)
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
