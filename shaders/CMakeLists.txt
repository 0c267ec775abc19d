# Compiles each compute shader to SPIR-V at build time and wraps it in a C header
# (const uint32_t NAME[]), so binaries carry their shaders and look up no file at run time.
# The depfile makes an edit to an #included .glsl rebuild the shaders that use it.
set(SBN_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${SBN_SHADER_OUT}/shaders)

function(sbn_embed_shader source var)
  get_filename_component(name ${source} NAME_WE)
  set(in ${CMAKE_CURRENT_SOURCE_DIR}/${source})
  set(out ${SBN_SHADER_OUT}/shaders/${name}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 --quiet
            -I${CMAKE_CURRENT_SOURCE_DIR} --vn ${var} --depfile ${out}.d -o ${out} ${in}
    DEPENDS ${in}
    DEPFILE ${out}.d
    COMMENT "glslang ${source}"
    VERBATIM)
  set(SBN_SHADER_HEADERS ${SBN_SHADER_HEADERS} ${out} PARENT_SCOPE)
endfunction()

sbn_embed_shader(move.comp sbn_move_spv)
sbn_embed_shader(accel.comp sbn_accel_spv)

add_custom_target(sbn_shader_headers DEPENDS ${SBN_SHADER_HEADERS})

# The host-shader contracts (sim_interface.h, render/render_interface.h), which GLSL and C++
# both include; C++ names them "shaders/...".
add_library(sbn_shader_interface INTERFACE)
target_include_directories(sbn_shader_interface INTERFACE ${PROJECT_SOURCE_DIR})
add_library(sbn_shaders INTERFACE)
add_dependencies(sbn_shaders sbn_shader_headers)
target_include_directories(sbn_shaders INTERFACE ${SBN_SHADER_OUT})
