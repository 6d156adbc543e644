// Fuzz builds only: tinygltf compiled from its header (see third_party_impl.cpp).
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>
