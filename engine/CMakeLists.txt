file(GLOB_RECURSE ILLUM_ENGINE_SOURCES CONFIGURE_DEPENDS
    ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# cluster/mpi/ is the MPI plugin, a library of its own (below).
list(FILTER ILLUM_ENGINE_SOURCES EXCLUDE REGEX "/cluster/mpi/")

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
target_compile_definitions(illum PUBLIC ILLUM_FEATURE_PATHS=$<BOOL:${ILLUM_FEATURE_PATHS}>)
target_link_libraries(illum
    PUBLIC glm::glm
    PRIVATE embree PNG::PNG OpenEXR::OpenEXR TIFF::TIFF JPEG::JPEG TBB::tbb nlohmann_json::nlohmann_json
            tinyobjloader::tinyobjloader ZLIB::ZLIB illum_warnings)

# The MPI transport (cluster/mpi/), a plugin the illum command loads only under mpirun, so
# that no other run links or loads MPI. It goes where the command finds it: the build
# tree mirrors the install's bin/ and lib/illum/.
if(ILLUM_MPI)
    include(GNUInstallDirs)
    add_library(illum_mpi MODULE cluster/mpi/mpi_transport.cpp)
    target_include_directories(illum_mpi PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_libraries(illum_mpi PRIVATE MPI::MPI_CXX illum_warnings)
    set_target_properties(illum_mpi PROPERTIES
        LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/illum)
    install(TARGETS illum_mpi LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/illum)
endif()
