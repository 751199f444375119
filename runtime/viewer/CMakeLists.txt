# vmsim-viewer (docs/viewer.md): live 3D view, plots and status of a running simulation over DDS.
# The data model, geometry and config are plain C++ (always built, unit-tested); the program needs
# SDL2, Dear ImGui with its SDL2 and OpenGL 3 backends (Debian's libimgui-dev ships them in
# libimgui.a), OpenGL and the DDS library. Without them it is not built, and tests/viewer/ has a
# test that fails saying what is missing.
add_library(vmsim_viewer_core STATIC viewer_model.cpp geometry.cpp config.cpp frame.cpp stats.cpp series.cpp)
target_include_directories(vmsim_viewer_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vmsim_viewer_core PUBLIC vmsim_runtime PRIVATE vmsim_generated vmsim_warnings)

find_package(CLI11 REQUIRED)
find_package(SDL2 CONFIG QUIET)
find_package(OpenGL QUIET COMPONENTS OpenGL)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(VMSIM_IMGUI QUIET IMPORTED_TARGET imgui)
endif()
set(missing "")
if(NOT TARGET SDL2::SDL2)
  list(APPEND missing "SDL2 (libsdl2-dev)")
endif()
if(NOT VMSIM_IMGUI_FOUND OR NOT EXISTS /usr/include/imgui/backends/imgui_impl_sdl.h)
  list(APPEND missing "Dear ImGui with backends (libimgui-dev)")
endif()
if(NOT TARGET OpenGL::OpenGL)
  list(APPEND missing "OpenGL (libgl-dev)")
endif()
if(NOT TARGET vmsim_dds)
  list(APPEND missing "the DDS library vmsim_dds (cyclonedds-dev)")
endif()
set(VMSIM_VIEWER_MISSING "${missing}" CACHE INTERNAL "What vmsim-viewer lacks; empty when it is built")
if(missing)
  message(STATUS "vmsim-viewer not built, missing: ${missing} (run ci/setup)")
  return()
endif()

add_executable(vmsim-viewer main.cpp scene.cpp plots.cpp feed.cpp)
target_link_libraries(vmsim-viewer PRIVATE vmsim_viewer_core vmsim_dds SDL2::SDL2 PkgConfig::VMSIM_IMGUI
                                           OpenGL::OpenGL CLI11::CLI11 ${CMAKE_DL_LIBS} vmsim_warnings)
install(TARGETS vmsim-viewer RUNTIME DESTINATION bin)
