file(GLOB_RECURSE ILLUM_ENGINE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

add_library(illum STATIC ${ILLUM_ENGINE_SOURCES})
add_library(illum::engine ALIAS illum)
add_library(illum::illum ALIAS illum)
target_include_directories(illum PUBLIC ${PROJECT_SOURCE_DIR})
# Neither of the first two changes a result: no errno from sqrt, and no FP traps
# assumed, so that the shading loops (shading/phong_lanes.cpp) can be if-converted and
# vectorized. No contraction of a * b + c into an FMA: GCC does it by default in C++ where
# the target has FMA (the AVX2 and AVX-512 variants, core/vectorize.h) but not on baseline
# x86-64, so the scalar and lane cores, and the variants among themselves (--isa), would
# round differently.
target_compile_options(illum PRIVATE -fno-math-errno -fno-trapping-math)
# PUBLIC: the inline shading functions of the headers round alike wherever they are used.
target_compile_options(illum PUBLIC -ffp-contract=off)
target_compile_definitions(illum PUBLIC ILLUM_FEATURE_PATHS=$<BOOL:${ILLUM_FEATURE_PATHS}>)
target_link_libraries(illum
    PUBLIC glm::glm
    PRIVATE embree PNG::PNG OpenEXR::OpenEXR TIFF::TIFF JPEG::JPEG TBB::tbb nlohmann_json::nlohmann_json
            tinyobjloader::tinyobjloader ZLIB::ZLIB illum_warnings)
