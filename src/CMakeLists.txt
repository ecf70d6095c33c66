# The library: core (GLSL compat, images, materials, meshes, scene), cpu (renderer), truth
# (Embree ground truth), bake (precomputed technique data: the VDM table), eval (metrics,
# sweeps, report), gpu, embree (the Embree device of truth and bake), and the shared technique code from shaders/ compiled as C++. Sources are
# globbed per folder so that adding a file to a module needs no edit here; CONFIGURE_DEPENDS
# re-globs on build.
file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
file(GLOB cpu_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpu/*.cpp)
file(GLOB truth_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/truth/*.cpp)
file(GLOB eval_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/eval/*.cpp)
file(GLOB bake_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bake/*.cpp)
file(GLOB gpu_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
file(GLOB embree_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/embree/*.cpp)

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

add_library(parallax_core STATIC ${core_sources} ${cpu_sources} ${truth_sources} ${eval_sources}
            ${bake_sources} ${gpu_sources} ${embree_sources}
            ${generated_dir}/embedded_shaders.cpp)
target_include_directories(parallax_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${generated_dir})
target_compile_definitions(parallax_core PUBLIC GLM_FORCE_SWIZZLE GLM_FORCE_INTRINSICS GLM_FORCE_CTOR_INIT
                           PARALLAX_VERSION="${PROJECT_VERSION}")
target_compile_options(parallax_core PUBLIC -march=x86-64-v2)
target_link_libraries(parallax_core PUBLIC glm::glm PNG::PNG OpenEXR::OpenEXR nlohmann_json::nlohmann_json
                      fmt::fmt TBB::tbb embree Eigen3::Eigen PkgConfig::WEBP PkgConfig::EPOXY)
parallax_warnings(parallax_core)
