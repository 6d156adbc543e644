// libFuzzer harness: Wavefront OBJ through glance's parser, triangulation and mesh building.
#include <glance/error.h>
#include <glance/scene.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const glance::Scene s = glance::parse_obj(std::string(reinterpret_cast<const char*>(data), size), "fuzz.obj");
        for (const glance::Mesh& m : s.meshes)
            for (std::uint32_t i : m.indices)
                if (i >= m.positions.size() || m.normals.size() != m.positions.size()) __builtin_trap();
    } catch (const glance::Error&) {
    }
    return 0;
}
