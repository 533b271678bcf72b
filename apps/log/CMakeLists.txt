# SPDX-License-Identifier: MIT
# The apps' log (spdlog), shared by the CLI and the GUI; core, the engine and plugins only call
# core's log_message() and warn().
find_package(spdlog REQUIRED)
add_library(meshdiff_app_log STATIC app_log.cpp)
target_include_directories(meshdiff_app_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshdiff_app_log PUBLIC meshdiff_core PRIVATE spdlog::spdlog)
set_target_properties(meshdiff_app_log PROPERTIES POSITION_INDEPENDENT_CODE ON)
