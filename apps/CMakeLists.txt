file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallax/*.cpp)
add_executable(parallax ${cli_sources})
# The viewer (parallax view): GLFW for the window, Dear ImGui for the panel. Debian ships both
# with pkg-config files; libimgui-dev's static library already holds the GLFW and OpenGL 3
# backends (its headers are under backends/), so nothing of ImGui is compiled here.
pkg_check_modules(VIEWER REQUIRED IMPORTED_TARGET glfw3 imgui)
# The viewer calls GL itself (epoxy), beside the gpu module.
target_link_libraries(parallax PRIVATE parallax_library CLI11::CLI11 PkgConfig::VIEWER PkgConfig::EPOXY
                      fmt::fmt)
parallax_warnings(parallax)
