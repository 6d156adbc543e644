// libFuzzer harness: glTF 2.0, as JSON (.gltf) or binary (.glb) by the first bytes, loaded with
// the file-access policy over a simulated folder (glance::MemoryFileSystem): the model's folder
// /m holds good and bad buffers, links that stay inside and links that leave, a FIFO, a device
// and a folder, a valid PNG (t.png, sub/t.png) and a corrupt one (a.png) for images; /secret lies
// outside. The input may end with "\n#file\n" and the bytes of /m/f.bin, so buffer (or image)
// contents are fuzzed too. Materials, textures, samplers, vertex attributes and cameras are read.
//
// Traps (crashes the fuzzer reports): any read of a file outside /m, a secret byte in an error
// message, a loaded mesh with an index past its vertices, normals missing, uvs or colours of the
// wrong size, a material or texture index out of range, or a kept camera Camera::validate refuses.
#include <glance/core/error.h>
#include <glance/io/file_access.h>
#include <glance/scene/scene.h>

#include "tiny_png.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

namespace {

const glance::MemoryFileSystem& folder() {
    static const glance::MemoryFileSystem fs = [] {
        glance::MemoryFileSystem f;
        const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        const std::uint16_t idx[4] = {0, 1, 2, 0};
        std::vector<unsigned char> bin(44);
        std::memcpy(bin.data(), tri, 36);
        std::memcpy(bin.data() + 36, idx, 8);
        f.add_folder("/m");
        f.add_folder("/m/sub");
        f.add_file("/m/tri.bin", bin);
        f.add_file("/m/sub/tri.bin", bin);
        f.add_file("/m/a.png", {0x89, 'P', 'N', 'G'});
        f.add_file("/m/t.png", {std::begin(kPng), std::end(kPng)});
        f.add_file("/m/sub/t.png", {std::begin(kPng), std::end(kPng)});
        f.add_link("/m/out.png", "/secret");
        f.add_file("/secret", {'S', 'E', 'C', 'R', 'E', 'T'});
        f.add_link("/m/in.bin", "sub/tri.bin");
        f.add_link("/m/out.bin", "/secret");
        f.add_link("/m/up", "..");
        f.add_link("/m/loop", "loop");
        f.add_special("/m/fifo.bin", glance::FileKind::Fifo);
        f.add_special("/m/dev.bin", glance::FileKind::CharDevice);
        f.add_folder("/m/dir.bin");
        return f;
    }();
    return fs;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    const std::size_t cut = in.find("\n#file\n");
    const std::string_view model = in.substr(0, cut);
    glance::MemoryFileSystem fs = folder();
    if (cut != std::string_view::npos) {
        const std::string_view file = in.substr(cut + 7);
        fs.add_file("/m/f.bin", {file.begin(), file.end()});
    }
    const std::vector<unsigned char> bytes(model.begin(), model.end());
    const bool binary = model.size() >= 4 && model.substr(0, 4) == "glTF";
    const glance::ReferencedFiles refs(&fs, "/m", "fuzz.gltf");
    try {
        const glance::Scene s = glance::parse_gltf(bytes, "fuzz.gltf", binary, &refs, glance::GltfLimits{1 << 16});
        for (const glance::Mesh& m : s.meshes) {
            for (std::uint32_t i : m.indices)
                if (i >= m.positions.size() || m.normals.size() != m.positions.size()) __builtin_trap();
            if (!m.uvs.empty() && m.uvs.size() != m.positions.size()) __builtin_trap();
            if (!m.colours.empty() && m.colours.size() != m.positions.size()) __builtin_trap();
            if (m.material < -1 || m.material >= int(s.materials.size())) __builtin_trap();
        }
        for (const glance::SurfaceMaterial& mat : s.materials)
            if (mat.base_colour_texture < -1 || mat.base_colour_texture >= int(s.textures.size())) __builtin_trap();
        for (const glance::SurfaceTexture& t : s.textures)
            if (t.texels.size() != std::size_t(t.width) * std::size_t(t.height) || t.texels.empty()) __builtin_trap();
        for (const glance::SceneCamera& c : s.cameras) {
            try {
                c.camera.validate();
            } catch (const glance::Error&) {
                __builtin_trap();
            }
        }
    } catch (const glance::Error& e) {
        // The secret may reach a message only if the input itself holds it (a data: URI echoed).
        if (std::strstr(e.what(), "SECRET") && in.find("SECRET") == std::string_view::npos) __builtin_trap();
    }
    if (fs.reads("/secret") != 0) __builtin_trap();
    return 0;
}
