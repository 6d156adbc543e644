// Fuzz builds only: compile the header-only parsers into the library from Debian's headers, so
// that libFuzzer's coverage and ASan see inside them (Debian's shared builds are uninstrumented).
// tinygltf is in third_party_gltf.cpp: it includes stb_image.h again, which must not see
// STB_IMAGE_IMPLEMENTATION twice in one translation unit.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_write.h>
