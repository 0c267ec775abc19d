# sbn-render: QMC environment lighting that embeds the baked tables (docs/rendering.md).
#
# How the tables reach the shader: for every point set and size, shaders/render/render.comp
# is compiled at build time (sbn_add_shader, cmake/sbn_shaders.cmake) with a tiny
# generated wrapper "render_table.h" on its include path that #includes the table's
# generated header (sbn_0064.h, fibonacci_0064.h, ...) and names its macros. SBN headers
# come from the committed tables/ directory; sizes missing there are baked into the build
# directory with sbn-bake. Peer sets are written by sbn-render-tables through the
# project's table writer. Each SPIR-V module is embedded in the binary; a generated
# registry (variants.cpp) lists them and includes the same headers on the C++ side.
find_package(TinyGLTF CONFIG REQUIRED)
find_package(OpenEXR CONFIG REQUIRED)
find_package(PNG REQUIRED)   # texture decoding: libpng and libjpeg-turbo, not stb_image
find_package(JPEG REQUIRED)
find_path(SBN_STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb)
if(NOT SBN_STB_INCLUDE_DIR)
  message(FATAL_ERROR "render: stb_image_write.h not found (install libstb-dev)")
endif()

set(SBN_RENDER_SIZES "32;64" CACHE STRING "Sample counts sbn-render is built for (one shader per set and size)")
# The peer sets: the rows of src/sets/named_sets.def whose RENDERED column is 1. Their names
# become tables here (sbn-render-tables, through generate_named_set in
# src/sets/named_sets.cpp) and variants below; sbn-render --set resolves a name to its
# variant in render/variant_lookup.cpp (find_variant).
set(_named_sets_def ${PROJECT_SOURCE_DIR}/src/sets/named_sets.def)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_named_sets_def})
file(STRINGS ${_named_sets_def} _set_rows REGEX "^SBN_NAMED_SET\\(")
set(SBN_RENDER_PEERS)
foreach(row IN LISTS _set_rows)
  if(row MATCHES "^SBN_NAMED_SET\\(([a-z0-9_]+), *1,")
    list(APPEND SBN_RENDER_PEERS ${CMAKE_MATCH_1})
  endif()
endforeach()
set(SBN_RENDER_REFERENCE fibonacci:8192)  # the --reference directions
set(SBN_RENDER_GEN ${CMAKE_CURRENT_BINARY_DIR}/render)
set(SBN_RENDER_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders/render)
file(MAKE_DIRECTORY ${SBN_RENDER_GEN}/spv ${SBN_RENDER_GEN}/tables ${SBN_RENDER_GEN}/sbn_tables)

# ---- the part without Vulkan: scenes, glTF, BVH, images, SSIM, sky ----
add_library(sbn_render_core STATIC
  render/scene.cpp render/gltf_reader.cpp render/gltf_files.cpp render/gltf_writer.cpp render/image_decode.cpp render/bvh.cpp render/features.cpp
  render/image.cpp render/ssim.cpp render/sky.cpp render/reference.cpp
  render/output_pair.cpp)
target_include_directories(sbn_render_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${SBN_STB_INCLUDE_DIR})
target_link_libraries(sbn_render_core PUBLIC sbn_util glm::glm
                      PRIVATE TinyGLTF::TinyGLTF OpenEXR::OpenEXR PNG::PNG JPEG::JPEG nlohmann_json::nlohmann_json)

# ---- the tables ----
# The file stem of a table: sbn::table_name (src/tables/table.h) is the rule, "<set>_<N>" with
# N zero-padded to 4 digits. CMake needs the names before any tool runs (custom command
# outputs), so it spells the rule once more here; render tests check both agree.
function(sbn_table_name out set n)
  string(LENGTH "${n}" digits)
  set(pad "")
  if(digits LESS 4)
    math(EXPR missing "4 - ${digits}")
    string(REPEAT "0" ${missing} pad)
  endif()
  set(${out} "${set}_${pad}${n}" PARENT_SCOPE)
endfunction()

add_executable(sbn-render-tables cli/sbn_render_tables.cpp)
target_link_libraries(sbn-render-tables PRIVATE sbn_table_manifest sbn_peers sbn_metrics sbn_args)

set(_peer_headers)
set(_variants)  # entries "name|set|n|include_dir|table|force_buffer"
foreach(set IN LISTS SBN_RENDER_PEERS)
  foreach(n IN LISTS SBN_RENDER_SIZES)
    sbn_table_name(t ${set} ${n})
    list(APPEND _peer_headers ${SBN_RENDER_GEN}/tables/${t}.h)
    list(APPEND _variants "${t}|${set}|${n}|${SBN_RENDER_GEN}/tables|${t}|0")
  endforeach()
endforeach()
string(REPLACE ":" ";" _ref "${SBN_RENDER_REFERENCE}")
list(GET _ref 0 _ref_set)
list(GET _ref 1 _ref_n)
sbn_table_name(_ref_table ${_ref_set} ${_ref_n})
list(APPEND _peer_headers ${SBN_RENDER_GEN}/tables/${_ref_table}.h)
list(APPEND _variants "${_ref_table}|${_ref_set}|${_ref_n}|${SBN_RENDER_GEN}/tables|${_ref_table}|0")
# The same small table forced onto the storage-buffer path, for the test that both paths agree.
list(GET SBN_RENDER_SIZES 0 _first_n)
sbn_table_name(_buf_table fibonacci ${_first_n})
list(APPEND _variants "${_buf_table}_buffer|fibonacci|${_first_n}|${SBN_RENDER_GEN}/tables|${_buf_table}|1")

string(REPLACE ";" "," _sizes_csv "${SBN_RENDER_SIZES}")
string(REPLACE ";" "," _peers_csv "${SBN_RENDER_PEERS}")
add_custom_command(
  OUTPUT ${_peer_headers}
  COMMAND sbn-render-tables --out ${SBN_RENDER_GEN}/tables --sets ${_peers_csv} --sizes ${_sizes_csv}
          --extra ${SBN_RENDER_REFERENCE}
  DEPENDS sbn-render-tables
  COMMENT "sbn-render: peer tables"
  VERBATIM)

# SBN: the committed tables/ headers; sizes not there yet are baked into the build dir.
set(_bake_sizes)
set(_bake_headers)
foreach(n IN LISTS SBN_RENDER_SIZES)
  sbn_table_name(t sbn ${n})
  if(EXISTS ${PROJECT_SOURCE_DIR}/tables/${t}.h)
    list(APPEND _variants "${t}|sbn|${n}|${PROJECT_SOURCE_DIR}/tables|${t}|0")
  else()
    list(APPEND _bake_sizes ${n})
    list(APPEND _bake_headers ${SBN_RENDER_GEN}/sbn_tables/${t}.h)
    list(APPEND _variants "${t}|sbn|${n}|${SBN_RENDER_GEN}/sbn_tables|${t}|0")
  endif()
endforeach()
if(_bake_sizes)
  string(REPLACE ";" "," _bake_csv "${_bake_sizes}")
  message(STATUS "render: tables/ lacks SBN sizes ${_bake_csv}; the build bakes them into ${SBN_RENDER_GEN}/sbn_tables")
  add_custom_command(
    OUTPUT ${_bake_headers}
    COMMAND sbn-bake --sizes ${_bake_csv} --out ${SBN_RENDER_GEN}/sbn_tables
    DEPENDS sbn-bake
    COMMENT "sbn-render: baking SBN tables ${_bake_csv} (tables/ has none)"
    VERBATIM)
endif()

# The progressive tables tables/ holds (sbn-bake --progressive): one variant each, any
# sample count up to its N (RenderOptions::sample_count).
file(GLOB _progressive_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tables/sbn_progressive_[0-9][0-9][0-9][0-9].h)
foreach(h IN LISTS _progressive_headers)
  get_filename_component(t ${h} NAME_WE)
  string(REGEX REPLACE "^sbn_progressive_0*" "" n ${t})
  list(APPEND _variants "${t}|sbn-progressive|${n}|${PROJECT_SOURCE_DIR}/tables|${t}|0|progressive")
endforeach()

# ---- one shader per variant ----
set(_spv_headers)
set(_registry_includes "")
set(_registry_entries "")
foreach(v IN LISTS _variants)
  string(REPLACE "|" ";" f "${v}")
  list(GET f 0 name)
  list(GET f 1 set)
  list(GET f 2 n)
  list(GET f 3 dir)
  list(GET f 4 table)
  list(GET f 5 force_buffer)
  list(LENGTH f _fields)
  set(progressive false)
  if(_fields GREATER 6)
    set(progressive true)
  endif()
  string(TOUPPER ${table} M)
  set(vdir ${SBN_RENDER_GEN}/variants/${name})
  set(wrapper "// Generated by src/render/render.cmake: the table render.comp is compiled with.\n")
  if(force_buffer)
    string(APPEND wrapper "#define SBN_CONST_ARRAY_MAX_N 0\n")
  endif()
  string(APPEND wrapper "#include \"${table}.h\"\n#define RT_N ${M}_N\n#define RT_POINT(i) ${M}_POINT(i)\n"
         "#define RT_IN_BUFFER ${M}_IN_BUFFER\n#if RT_IN_BUFFER\n#define RT_BUFFER_DECL ${M}_BUFFER\n#endif\n")
  file(CONFIGURE OUTPUT ${vdir}/render_table.h CONTENT "${wrapper}" @ONLY)
  set(out ${SBN_RENDER_GEN}/spv/render_${name}.spv.h)
  sbn_add_shader(SOURCE ${SBN_RENDER_SHADER_DIR}/render.comp OUTPUT ${out} VAR sbn_render_spv_${name}
                 INCLUDES ${SBN_RENDER_SHADER_DIR} ${vdir} ${dir}
                 DEPENDS ${SBN_RENDER_SHADER_DIR}/render_common.glsl ${vdir}/render_table.h ${dir}/${table}.h
                 COMMENT "glslang render.comp (${name})")
  list(APPEND _spv_headers ${out})
  # The const-array cut-off is the header writer's (sbn::kConstArrayMaxN), not repeated here.
  if(force_buffer)
    set(in_buffer true)
  else()
    set(in_buffer "${M}_N > sbn::kConstArrayMaxN")
  endif()
  string(APPEND _registry_includes "#include \"${out}\"\n#include \"${dir}/${table}.h\"\n")
  string(APPEND _registry_entries
         "      {\"${name}\", \"${set}\", ${n}, ${in_buffer}, ${table}, sbn_render_spv_${name}, sizeof(sbn_render_spv_${name}), \"${dir}/${table}.h\", ${progressive}},\n")
endforeach()
file(CONFIGURE OUTPUT ${SBN_RENDER_GEN}/variants.cpp CONTENT
"// Generated by src/render/render.cmake: every table variant sbn-render is built with.
#include <cstdint>
#include \"render/variants.h\"
#include \"tables/table_header.h\"
@_registry_includes@
namespace sbn::render {
const std::vector<TableVariant>& table_variants() {
  static const std::vector<TableVariant> variants = {
@_registry_entries@  };
  return variants;
}
}  // namespace sbn::render
" @ONLY)
add_custom_target(sbn_render_shaders DEPENDS ${_spv_headers})

# ---- the Vulkan part and the tools ----
add_library(sbn_render STATIC render/renderer.cpp render/variant_lookup.cpp ${SBN_RENDER_GEN}/variants.cpp)
add_dependencies(sbn_render sbn_render_shaders)
target_link_libraries(sbn_render PUBLIC sbn_render_core sbn_device PRIVATE sbn_shader_interface)

add_executable(sbn-render cli/sbn_render.cpp)
target_link_libraries(sbn-render PRIVATE sbn_render sbn_cli sbn_peers)
add_executable(sbn-compare cli/sbn_compare.cpp)
target_link_libraries(sbn-compare PRIVATE sbn_render_core sbn_args)
add_executable(sbn-sky cli/sbn_sky.cpp)
target_link_libraries(sbn-sky PRIVATE sbn_render_core sbn_args)
add_executable(sbn-make-scene cli/sbn_make_scene.cpp)
target_link_libraries(sbn-make-scene PRIVATE sbn_render_core sbn_args)

# The shipped environment map, made by the project at build time (nothing downloaded).
set(SBN_SKY_EXR ${PROJECT_BINARY_DIR}/scenes/sky.exr)
add_custom_command(
  OUTPUT ${SBN_SKY_EXR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/scenes
  COMMAND sbn-sky --out ${SBN_SKY_EXR}
  DEPENDS sbn-sky
  COMMENT "sbn-sky: scenes/sky.exr"
  VERBATIM)
add_custom_target(sbn_sky ALL DEPENDS ${SBN_SKY_EXR})
