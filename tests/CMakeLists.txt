# One GoogleTest executable per *_test.cpp; the folder gives the CTest label, so a developer can
# run a subset: ctest -L unit | technique | glsl | render | cli | truth | bake | eval | report |
# gpu | view (and fuzz in the sanitizer build).
include(GoogleTest)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

function(parallax_test_folder folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  foreach(source IN LISTS sources)
    get_filename_component(name ${source} NAME_WE)
    add_executable(${name} ${source})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    # Every module, and the packages tests call directly (to write odd image files, cross-check
    # with their own rays and decompositions, read GL state).
    target_link_libraries(${name} PRIVATE parallax_library GTest::gtest_main PNG::PNG OpenEXR::OpenEXR
                          fmt::fmt TBB::tbb embree Eigen3::Eigen PkgConfig::EPOXY)
    target_compile_definitions(${name} PRIVATE
      PARALLAX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      PARALLAX_CLI="$<TARGET_FILE:parallax>"
      GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")
    add_dependencies(${name} parallax)
    parallax_warnings(${name})
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endforeach()
endfunction()

parallax_test_folder(unit unit)
parallax_test_folder(techniques technique)
parallax_test_folder(glsl glsl)
# It validates and disassembles the SPIR-V it checks.
target_link_libraries(split_opaque_uniforms_test PRIVATE SPIRV-Tools-opt)
parallax_test_folder(render render)
parallax_test_folder(cli cli)
parallax_test_folder(truth truth)
parallax_test_folder(bake bake)
parallax_test_folder(eval eval)
parallax_test_folder(report report)
parallax_test_folder(gpu gpu)
parallax_test_folder(view view)

# The fuzz targets need clang's libFuzzer, so only the sanitizer build (./run sanitize) has them.
if(PARALLAX_SANITIZE)
  add_subdirectory(fuzz)
endif()
