# The library, one static library per module (docs/architecture.md has the graph and why each
# edge exists). Each module links only the modules and packages it may use, and
# parallax_module() adds a link check per module, so a back-edge (core calling into cpu or bake,
# say) fails the build instead of hiding in one big archive. Sources are globbed per folder so
# that adding a file to a module needs no edit here; CONFIGURE_DEPENDS re-globs on build.

# parallax_module(<folder> [extra sources...]): the library parallax_<folder> from
# src/<folder>/*.cpp, and parallax_<folder>_links, a program made of every object of it
# (WHOLE_ARCHIVE) and nothing but what the module links: building it fails on any symbol the
# module uses without linking its owner. The program is never run.
function(parallax_module folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(parallax_${folder} STATIC ${sources} ${ARGN})
  parallax_warnings(parallax_${folder})
  add_executable(parallax_${folder}_links ${CMAKE_CURRENT_SOURCE_DIR}/link_check_main.cpp)
  target_link_libraries(parallax_${folder}_links PRIVATE
                        "$<LINK_LIBRARY:WHOLE_ARCHIVE,parallax_${folder}>")
endfunction()

set(generated_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
parallax_embed_shaders(${generated_dir}/embedded_shaders.cpp ${PROJECT_SOURCE_DIR}/shaders)

# shaders/shared.list is the one owner of the order in which shared files are concatenated for
# GLSL and #included for C++; this turns it into two C++ include lists: the constants and types
# (above its "## functions" line) and the functions (below it).
set(shared_list ${PROJECT_SOURCE_DIR}/shaders/shared.list)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${shared_list})
file(STRINGS ${shared_list} shared_lines)
set(shared_types_inc "// Generated from shaders/shared.list; do not edit.\n")
set(shared_functions_inc "${shared_types_inc}")
set(section types)
foreach(line IN LISTS shared_lines)
  if(line STREQUAL "## functions")
    set(section functions)
  elseif(NOT line MATCHES "^#" AND NOT line STREQUAL "")
    string(APPEND shared_${section}_inc "#include \"${PROJECT_SOURCE_DIR}/shaders/${line}\"\n")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${generated_dir}/shared_types.inc CONTENT "${shared_types_inc}")
file(CONFIGURE OUTPUT ${generated_dir}/shared_functions.inc CONTENT "${shared_functions_inc}")

# core: GLSL compat and the shared technique code, images, materials, meshes, camera, scene,
# frames and their files. Everything else builds on it; it uses no other module.
parallax_module(core ${generated_dir}/embedded_shaders.cpp)
target_include_directories(parallax_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${generated_dir})
target_compile_definitions(parallax_core PUBLIC GLM_FORCE_SWIZZLE GLM_FORCE_INTRINSICS GLM_FORCE_CTOR_INIT
                           PARALLAX_VERSION="${PROJECT_VERSION}")
target_compile_options(parallax_core PUBLIC -march=x86-64-v2)
target_link_libraries(parallax_core PUBLIC glm::glm nlohmann_json::nlohmann_json
                      PRIVATE PNG::PNG OpenEXR::OpenEXR fmt::fmt PkgConfig::WEBP
                      tinyobjloader::tinyobjloader)
target_include_directories(parallax_core SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})

# embree: one Embree device with error handling, for truth and the bakers.
parallax_module(embree)
target_link_libraries(parallax_embree PUBLIC parallax_core embree)

# bake: precomputed technique data (the VDM table: bake, compression, file, cache).
parallax_module(bake)
target_link_libraries(parallax_bake PUBLIC parallax_core parallax_embree Eigen3::Eigen
                      PRIVATE TBB::tbb fmt::fmt)

# cpu: the rasterizer and the CPU reference renderer.
parallax_module(cpu)
target_link_libraries(parallax_cpu PUBLIC parallax_core PRIVATE TBB::tbb)

# truth: the Embree ground truth; it rasterizes the coarse surface with cpu's rasterizer.
parallax_module(truth)
target_link_libraries(parallax_truth PUBLIC parallax_core parallax_cpu parallax_embree
                      PRIVATE TBB::tbb fmt::fmt)

# gpu: EGL context, GL programs, texture uploads, the GPU renderer.
parallax_module(gpu)
target_link_libraries(parallax_gpu PUBLIC parallax_core PRIVATE PkgConfig::EPOXY)

# eval: metrics, sweeps and the report, over every renderer; its FrameRenderer is the one place
# that picks a renderer and attaches baked data, so its header names them all.
parallax_module(eval)
target_link_libraries(parallax_eval PUBLIC parallax_core parallax_bake parallax_cpu parallax_gpu
                      parallax_truth PRIVATE TBB::tbb fmt::fmt)

# export: a technique's shader in another engine's language (glslang to SPIR-V, SPIRV-Tools'
# legalization for HLSL and Metal, SPIRV-Cross back out).
parallax_module(export)
target_link_libraries(parallax_export PUBLIC parallax_core
                      PRIVATE glslang::glslang glslang::SPIRV
                      glslang::glslang-default-resource-limits SPIRV-Tools-opt
                      PkgConfig::SPIRV_CROSS fmt::fmt)

# Every module, for the programs that use them all: the CLI and the tests.
add_library(parallax_library INTERFACE)
target_link_libraries(parallax_library INTERFACE parallax_core parallax_embree parallax_bake
                      parallax_cpu parallax_truth parallax_gpu parallax_eval parallax_export)
