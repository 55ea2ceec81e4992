# trace_only.cpp: Embree's trace alone, for the shaded-against-trace figures; it reads
# the engine's private Embree headers (engine/raycast/detail/).
add_executable(illum_bench bench_render.cpp trace_only.cpp)
target_link_libraries(illum_bench PRIVATE illum::engine illum::tools benchmark::benchmark
    TBB::tbb embree illum_warnings)
target_compile_definitions(illum_bench PRIVATE
    ILLUM_DEFAULT_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models")
set_target_properties(illum_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# As the engine (engine/CMakeLists.txt): the trace-only shadow rays are made in a loop
# that vectorizes only without errno from sqrt and without assumed FP traps.
set_source_files_properties(trace_only.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")

add_executable(illum_bench_raster bench_raster.cpp)
target_link_libraries(illum_bench_raster PRIVATE illum::engine illum::tools benchmark::benchmark
    illum_warnings)
target_compile_definitions(illum_bench_raster PRIVATE
    ILLUM_DEFAULT_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models"
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(illum_bench_raster PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Run by bench/feature_cost.py in its builds, the full one and the bench-only ones.
add_executable(illum_bench_features bench_features.cpp)
target_link_libraries(illum_bench_features PRIVATE illum::engine illum::tools
    benchmark::benchmark illum_warnings)
target_compile_definitions(illum_bench_features PRIVATE
    ILLUM_DEFAULT_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models")
set_target_properties(illum_bench_features PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Without the models (a user's clone has no ../shared), each benchmark says so in one line.
if(ILLUM_BUILD_TESTS)
    add_test(NAME bench_missing_models
             COMMAND bash ${PROJECT_SOURCE_DIR}/tests/bench/missing_models_test.sh
                     ${CMAKE_CURRENT_BINARY_DIR}/missing-models
                     $<TARGET_FILE:illum_bench> $<TARGET_FILE:illum_bench_features>
                     $<TARGET_FILE:illum_bench_raster>)
endif()

# Strip lights' error against the closed form and time (docs/strip-lights.md); no models.
add_executable(illum_bench_strips bench_strips.cpp)
target_link_libraries(illum_bench_strips PRIVATE illum::engine illum::tools benchmark::benchmark
    illum_warnings)
set_target_properties(illum_bench_strips PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Each light with a shape's error against its closed form as the samples grow
# (docs/area-lights.md's convergence plot); no models.
add_executable(illum_light_convergence light_convergence.cpp)
target_link_libraries(illum_light_convergence PRIVATE illum::engine illum::tools illum_warnings)
set_target_properties(illum_light_convergence PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Each tile's cost, the BVH build and the gather size, for the distributed render's
# scaling model (bench/mpi_model.py, docs/scaling.md).
add_executable(illum_tile_costs tile_costs.cpp)
target_link_libraries(illum_tile_costs PRIVATE illum::engine benchmark::benchmark TBB::tbb
    illum_warnings)
target_compile_definitions(illum_tile_costs PRIVATE
    ILLUM_DEFAULT_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models")
set_target_properties(illum_tile_costs PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Birefringence's contact sheet, walk-off plot and cost (docs/scene-format.md,
# docs/performance.md); no models.
add_executable(illum_birefringence_figures birefringence_figures.cpp)
target_link_libraries(illum_birefringence_figures PRIVATE illum::engine illum::tools
    illum_warnings)
target_compile_definitions(illum_birefringence_figures PRIVATE
    ILLUM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(illum_birefringence_figures PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Halftoning's cost per megapixel and PSNR after a blur, and docs/halftone's contact sheet
# (docs/performance.md, "Halftone and dithering"); no models.
add_executable(illum_bench_halftone bench_halftone.cpp)
target_link_libraries(illum_bench_halftone PRIVATE illum::engine illum::tools illum_warnings)
set_target_properties(illum_bench_halftone PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# docs/quick-look/contact-sheet.png: every model's quick look in a folder, labelled with
# the probe's decision, and the probe's cost (docs/scene-format.md, "Quick look").
add_executable(illum_quick_look_sheet quick_look_sheet.cpp)
target_link_libraries(illum_quick_look_sheet PRIVATE illum::engine illum::tools
    illum_warnings)
set_target_properties(illum_quick_look_sheet PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Procedural images for the maps a model's MTL names (the shared models ship without
# theirs): the textured benchmarks' data.
add_executable(illum_make_textures make_textures.cpp)
target_link_libraries(illum_make_textures PRIVATE illum::engine illum_warnings)
set_target_properties(illum_make_textures PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# render.textureFilter's speed-accuracy trade on a checker floor to the horizon, and
# docs/texture-filters.png (docs/performance.md, "Texture filters"); no models.
add_executable(illum_texture_filters texture_filters.cpp)
target_link_libraries(illum_texture_filters PRIVATE illum::engine illum::tools
    illum_warnings)
set_target_properties(illum_texture_filters PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
if(TARGET illum_textures)
    add_dependencies(illum_texture_filters illum_textures)
endif()

# What cut-outs cost: Embree's filter functions against the same picture made of
# triangles and against opaque leaves (docs/performance.md, "Cut-outs"); no models.
add_executable(illum_bench_cutouts bench_cutouts.cpp)
target_link_libraries(illum_bench_cutouts PRIVATE illum::engine benchmark::benchmark embree
    illum_warnings)
set_target_properties(illum_bench_cutouts PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
