// tinygltf (and stb_image, which it links but load_gltf no longer calls: textures go to
// libpng and libjpeg-turbo) compiled into the glTF fuzz target itself, so the sanitizers and
// the coverage feedback see inside them (the project links Debian's prebuilt libtinygltf,
// which is this same header, version 2.7.0). stb_image_write is static, as in render/image.cpp.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <tiny_gltf.h>
