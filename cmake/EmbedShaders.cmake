# Embeds every file under shaders/ into the library as a string, keyed by its path relative to
# shaders/ (e.g. "techniques/pom.glsl"), so the GPU path and the GLSL validation test use the
# very bytes the C++ build included. Re-runs whenever a shader changes.
function(parallax_embed_shaders out_cpp shader_dir)
  file(GLOB_RECURSE shader_files CONFIGURE_DEPENDS
       ${shader_dir}/*.glsl ${shader_dir}/*.vert ${shader_dir}/*.frag ${shader_dir}/*.list)
  list(SORT shader_files)
  # The set of files, as a file that changes only when a shader is added or removed, so that
  # a removal (which leaves every remaining input older than the output) re-embeds too.
  string(REPLACE ";" "\n" shader_list "${shader_files}")
  file(CONFIGURE OUTPUT ${out_cpp}.files CONTENT "${shader_list}\n")
  add_custom_command(
    OUTPUT ${out_cpp}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} -DSHADER_DIR=${shader_dir}
            -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    DEPENDS ${shader_files} ${out_cpp}.files ${PROJECT_SOURCE_DIR}/cmake/EmbedShadersScript.cmake
    COMMENT "Embedding shaders")
endfunction()
