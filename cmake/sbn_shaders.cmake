# sbn_add_shader(): the one glslang command of the build. Compiles a compute shader to
# SPIR-V and wraps it in a C header (const uint32_t VAR[]), so binaries carry their shaders
# and read no file at run time. The depfile makes an edit to an #included file rebuild the
# shaders that use it.
#
#   sbn_add_shader(SOURCE file.comp OUTPUT header.h VAR symbol
#                  [INCLUDES dir...] [DEFINES -DNAME=VALUE...] [DEPENDS file...] [COMMENT text])
#
# Paths are absolute. The caller adds OUTPUT to a custom target (or a target's sources).
function(sbn_add_shader)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "SOURCE;OUTPUT;VAR;COMMENT" "INCLUDES;DEFINES;DEPENDS")
  if(arg_UNPARSED_ARGUMENTS OR NOT arg_SOURCE OR NOT arg_OUTPUT OR NOT arg_VAR)
    message(FATAL_ERROR "sbn_add_shader: needs SOURCE, OUTPUT and VAR (got ${ARGV})")
  endif()
  if(NOT arg_COMMENT)
    set(arg_COMMENT "glslang ${arg_SOURCE}")
  endif()
  set(includes)
  foreach(dir IN LISTS arg_INCLUDES)
    list(APPEND includes -I${dir})
  endforeach()
  add_custom_command(
    OUTPUT ${arg_OUTPUT}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.2 --quiet ${includes} ${arg_DEFINES}
            --vn ${arg_VAR} --depfile ${arg_OUTPUT}.d -o ${arg_OUTPUT} ${arg_SOURCE}
    DEPENDS ${arg_SOURCE} ${arg_DEPENDS}
    DEPFILE ${arg_OUTPUT}.d
    COMMENT "${arg_COMMENT}"
    VERBATIM)
endfunction()
