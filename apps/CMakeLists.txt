add_executable(illum_cli illum/main.cpp illum/scene_command.cpp illum/render_command.cpp illum/check_command.cpp
    illum/info_command.cpp illum/compare_command.cpp illum/sweep_command.cpp
    illum/large_allocations.cpp)
set_target_properties(illum_cli PROPERTIES OUTPUT_NAME illum
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_include_directories(illum_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(illum_cli PRIVATE illum::engine illum::tools CLI11::CLI11 TBB::tbb illum_warnings)
# `cmake --install build --prefix DIR` puts the command in DIR/bin; it needs nothing from
# the build tree (tests/cli/installed_test.sh checks).
include(GNUInstallDirs)
install(TARGETS illum_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
