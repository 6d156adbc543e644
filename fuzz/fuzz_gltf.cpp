// libFuzzer harness: glTF 2.0, as JSON (.gltf) or binary (.glb) by the first byte, with no file
// access (embedded buffers only).
#include <glance/error.h>
#include <glance/scene.h>

#include <cstddef>
#include <cstdint>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::vector<unsigned char> bytes(data, data + size);
    const bool binary = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
    try {
        const glance::Scene s = glance::parse_gltf(bytes, "fuzz.gltf", binary, nullptr);
        for (const glance::Mesh& m : s.meshes)
            for (std::uint32_t i : m.indices)
                if (i >= m.positions.size() || m.normals.size() != m.positions.size()) __builtin_trap();
    } catch (const glance::Error&) {
    }
    return 0;
}
