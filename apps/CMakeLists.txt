add_executable(illum_cli illum/main.cpp illum/scene_command.cpp illum/render_command.cpp illum/check_command.cpp
    illum/info_command.cpp illum/compare_command.cpp illum/sweep_command.cpp
    illum/large_allocations.cpp illum/cluster_session.cpp illum/distributed_command.cpp
    illum/frames_command.cpp illum/export_command.cpp illum/halftone_command.cpp)
set_target_properties(illum_cli PROPERTIES OUTPUT_NAME illum
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(illum_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(illum_cli PRIVATE illum::engine illum::tools CLI11::CLI11 TBB::tbb illum_warnings
    ${CMAKE_DL_LIBS})
# Where cluster_session.cpp looks for the MPI plugin, relative to the command (the root
# CMakeLists.txt's ILLUM_PLUGIN_DIR).
target_compile_definitions(illum_cli PRIVATE ILLUM_PLUGIN_DIR="${ILLUM_PLUGIN_DIR}")
if(TARGET illum_mpi)
    add_dependencies(illum_cli illum_mpi)
endif()
if(TARGET illum_textures)
    add_dependencies(illum_cli illum_textures)
endif()
# `cmake --install build --prefix DIR` puts the command in DIR/bin; it needs nothing from
# the build tree (tests/cli/installed_test.sh checks).
install(TARGETS illum_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
