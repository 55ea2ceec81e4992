# What no render needs, for the command, the benchmarks and the tests: SVG plots, contact
# sheets, the report of what a scene uses (illum info) and illum check's reports.
find_package(Freetype REQUIRED)
find_package(Fontconfig REQUIRED)
add_library(illum_tools STATIC plot.cpp compose.cpp scene_features.cpp
    check/regression_check.cpp check/check_report.cpp check/junit_report.cpp
    check/report_text.cpp progress.cpp)
add_library(illum::tools ALIAS illum_tools)
target_link_libraries(illum_tools PUBLIC illum::engine PRIVATE Freetype::Freetype
    Fontconfig::Fontconfig nlohmann_json::nlohmann_json illum_warnings)
