file(GLOB_RECURSE ILLUM_ENGINE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

add_library(illum STATIC ${ILLUM_ENGINE_SOURCES})
add_library(illum::engine ALIAS illum)
add_library(illum::illum ALIAS illum)
target_include_directories(illum PUBLIC ${PROJECT_SOURCE_DIR})
# Neither changes a result: no errno from sqrt, and no FP traps assumed, so that the
# shading loops (shading/phong_lanes.cpp) can be if-converted and vectorized.
target_compile_options(illum PRIVATE -fno-math-errno -fno-trapping-math)
target_link_libraries(illum
    PUBLIC glm::glm
    PRIVATE embree OpenImageIO::OpenImageIO TBB::tbb nlohmann_json::nlohmann_json
            tinyobjloader::tinyobjloader ZLIB::ZLIB illum_warnings)
