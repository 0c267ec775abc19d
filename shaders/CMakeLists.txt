# The simulation's compute shaders, each embedded as include/shaders/<name>.spv.h
# (sbn_add_shader, cmake/sbn_shaders.cmake).
set(SBN_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${SBN_SHADER_OUT}/shaders)

function(sbn_embed_shader source var)
  get_filename_component(name ${source} NAME_WE)
  set(out ${SBN_SHADER_OUT}/shaders/${name}.spv.h)
  sbn_add_shader(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/${source} OUTPUT ${out} VAR ${var}
                 INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} COMMENT "glslang ${source}")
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
