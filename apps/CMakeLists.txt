file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/parallax/*.cpp)
add_executable(parallax ${cli_sources})
target_link_libraries(parallax PRIVATE parallax_core CLI11::CLI11)
parallax_warnings(parallax)
