file(GLOB_RECURSE ILLUM_ENGINE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# cluster/mpi/ and texture/oiio/ are the MPI and texture plugins, libraries of their own
# (below).
list(FILTER ILLUM_ENGINE_SOURCES EXCLUDE REGEX "/cluster/mpi/|/texture/oiio/")

add_library(illum STATIC ${ILLUM_ENGINE_SOURCES})
# tinygltf's own code: its warnings are not ours.
set_source_files_properties(scene/tinygltf_implementation.cpp PROPERTIES COMPILE_OPTIONS -w)
add_library(illum::engine ALIAS illum)
add_library(illum::illum ALIAS illum)
target_include_directories(illum PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(illum SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
# Neither of the first two changes a result: no errno from sqrt, and no FP traps
# assumed, so that the shading loops (shading/phong_lanes.cpp) can be if-converted and
# vectorized. No contraction of a * b + c into an FMA: GCC does it by default in C++ where
# the target has FMA (the AVX2 and AVX-512 variants, core/vectorize.h) but not on baseline
# x86-64, so the scalar and lane cores, and the variants among themselves (--isa), would
# round differently.
target_compile_options(illum PRIVATE -fno-math-errno -fno-trapping-math)
# PUBLIC: the inline shading functions of the headers round alike wherever they are used.
target_compile_options(illum PUBLIC -ffp-contract=off)
# A bench-only build (ILLUM_BENCH_LEAVE_OUT, the root CMakeLists.txt): the render path's
# files, and only they, see the features left out (core/compiled_features.h).
if(ILLUM_BENCH_LEAVE_OUT)
    set(ILLUM_FEATURE_ENUMERATORS spot-cones kSpotCones radial-attenuation kRadialAttenuation
        fog kFog transmission kTransmission vertex-shading kVertexShading shadows kShadows
        mirror-reflection kMirrorReflection strip-lights kStripLights all kAllModelFeatures)
    set(ILLUM_LEFT_OUT 0u)
    foreach(feature IN LISTS ILLUM_BENCH_LEAVE_OUT)
        list(FIND ILLUM_FEATURE_ENUMERATORS ${feature} index)
        math(EXPR odd "${index} % 2")
        if(index LESS 0 OR odd)
            message(FATAL_ERROR "ILLUM_BENCH_LEAVE_OUT: no model feature '${feature}'")
        endif()
        math(EXPR index "${index} + 1")
        list(GET ILLUM_FEATURE_ENUMERATORS ${index} enumerator)
        string(APPEND ILLUM_LEFT_OUT "|${enumerator}")
    endforeach()
    set_source_files_properties(raycast/render_raycast.cpp raycast/transmission.cpp
        shading/phong_lanes.cpp PROPERTIES COMPILE_DEFINITIONS
        "ILLUM_COMPILED_FEATURES=(kAllModelFeatures&~(${ILLUM_LEFT_OUT}))")
    message(WARNING "A bench-only build without ${ILLUM_BENCH_LEAVE_OUT}: it renders "
            "scenes that use them wrongly")
endif()
target_link_libraries(illum
    PUBLIC glm::glm
    PRIVATE embree PNG::PNG OpenEXR::OpenEXR TIFF::TIFF JPEG::JPEG TBB::tbb nlohmann_json::nlohmann_json
            tinyobjloader::tinyobjloader ZLIB::ZLIB illum_warnings ${CMAKE_DL_LIBS})

# The MPI transport (cluster/mpi/), a plugin the illum command loads only under mpirun, so
# that no other run links or loads MPI. It goes where the command finds it: the build
# tree mirrors the install's bin/ and lib/illum/.
if(ILLUM_MPI)
    add_library(illum_mpi MODULE cluster/mpi/mpi_transport.cpp)
    target_include_directories(illum_mpi PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(illum_mpi PRIVATE MPI::MPI_CXX illum_warnings)
    set_target_properties(illum_mpi PROPERTIES
        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/illum)
    install(TARGETS illum_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/illum)
endif()

# The texture plugin (texture/oiio/), OpenImageIO's TextureSystem behind
# texture_lookup.h, which openTextures loads only for a scene with textures
# (texture_lookup.cpp: ILLUM_TEXTURE_PLUGIN, then lib/illum/ beside the running program,
# then this build tree's copy).
set_property(SOURCE texture/texture_lookup.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    ILLUM_PLUGIN_DIR="${ILLUM_PLUGIN_DIR}")
if(ILLUM_TEXTURES)
    add_library(illum_textures MODULE texture/oiio/oiio_textures.cpp texture/texel_grid.cpp
        texture/texel_grid_wide.cpp texture/oiio/memory_input.cpp texture/oiio/tiled_copy.cpp)
    target_include_directories(illum_textures PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(illum_textures PRIVATE OpenImageIO::OpenImageIO glm::glm
        illum_warnings)
    target_compile_options(illum_textures PRIVATE -ffp-contract=off)
    set_target_properties(illum_textures PROPERTIES
        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/illum)
    install(TARGETS illum_textures LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/illum)
    set_property(SOURCE texture/texture_lookup.cpp APPEND PROPERTY COMPILE_DEFINITIONS
        ILLUM_TEXTURE_PLUGIN_BUILT="$<TARGET_FILE:illum_textures>")
endif()
