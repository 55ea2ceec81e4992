# libFuzzer targets (ILLUM_BUILD_FUZZERS=ON, clang only). The root CMakeLists.txt adds
# -fsanitize=fuzzer-no-link,address,undefined to every target, so the engine they link
# is instrumented too; these executables add libFuzzer's main (-fsanitize=fuzzer).
# Run one: build-fuzz/tests/fuzz/scene_fuzzer -max_total_time=60 CORPUS_DIR
# (.ci/run does this over a copy of tests/fuzz/corpus/*).
# scene_fuzzer: scene text (parseSceneText); obj_fuzzer: OBJ and MTL (loadObjMesh);
# gltf_fuzzer: a .gltf or .glb (parseGltfScene) with a fixed model.bin beside it, its
# seeds written by tests/tools/make_gltf.py; image_fuzzer: a PNG, EXR, TIFF or JPEG file
# (readImage, readImageMetadata), its seeds tiny files of each format.
foreach(fuzzer scene_fuzzer obj_fuzzer gltf_fuzzer image_fuzzer)
    add_executable(${fuzzer} ${fuzzer}.cpp)
    target_link_libraries(${fuzzer} PRIVATE illum::engine nlohmann_json::nlohmann_json
                          ZLIB::ZLIB illum_warnings)
    target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
    target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer)
endforeach()
