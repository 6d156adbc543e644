// libFuzzer harness: Wavefront OBJ through glance's parser, triangulation and mesh building, with
// its mtllib files and map_Kd textures read through the file-access policy over a simulated
// folder (glance::MemoryFileSystem): the model's folder /m holds a.mtl, a valid PNG t.png, a
// corrupt one, links that stay inside and links that leave, a FIFO, a device and a folder;
// /secret lies outside. The input is the OBJ text, optionally followed by "\n#mtl\n" and the
// bytes of /m/f.mtl, so .mtl parsing is fuzzed too.
//
// Traps (crashes the fuzzer reports): any read of a file outside /m, a secret byte in an error
// message, a mesh with an index past its vertices, normals, uvs or colours of the wrong size, a
// material or texture index out of range, or a parse in small pieces (the path of large files on
// all cores) that differs from the one pass: other meshes, bits or error.
#include <glance/core/error.h>
#include <glance/io/file_access.h>
#include <glance/scene/scene.h>

#include "scene/obj.h" // detail::parse_obj_in_pieces (glance_internal)

#include "tiny_png.h"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace {

template <class T> bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool same_meshes(const glance::Scene& a, const glance::Scene& b) {
    if (a.meshes.size() != b.meshes.size() || a.materials.size() != b.materials.size() ||
        a.report.degenerate_triangles != b.report.degenerate_triangles || a.report.repaired_normals != b.report.repaired_normals)
        return false;
    for (std::size_t m = 0; m < a.meshes.size(); ++m) {
        const glance::Mesh &x = a.meshes[m], &y = b.meshes[m];
        if (x.name != y.name || x.material != y.material || x.indices != y.indices || !same_bits(x.positions, y.positions) ||
            !same_bits(x.normals, y.normals) || !same_bits(x.uvs, y.uvs))
            return false;
    }
    return true;
}

/// The scene, or the error's message.
struct Outcome {
    glance::Scene scene;
    std::string error;
};
template <class F> Outcome outcome(F&& parse) {
    try {
        return {parse(), ""};
    } catch (const glance::Error& e) {
        return {{}, e.what()};
    }
}

std::vector<unsigned char> bytes_of(std::string_view s) { return {s.begin(), s.end()}; }


const glance::MemoryFileSystem& folder() {
    static const glance::MemoryFileSystem fs = [] {
        glance::MemoryFileSystem f;
        f.add_folder("/m");
        f.add_folder("/m/sub");
        f.add_file("/m/a.mtl", bytes_of("newmtl red\nKd 1 0 0\nKs 0.5 0.5 0.5\nNs 100\nNi 1.5\nd 0.5\n"
                                        "newmtl tex\nmap_Kd -s 1 1 -clamp on t.png\nnewmtl sub\nmap_Kd sub/t.png\n"
                                        "newmtl bad\nmap_Kd bad.png\nnewmtl out\nmap_Kd out.png\n"));
        f.add_file("/m/t.png", {std::begin(kPng), std::end(kPng)});
        f.add_file("/m/sub/t.png", {std::begin(kPng), std::end(kPng)});
        f.add_file("/m/bad.png", {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0});
        f.add_file("/secret", bytes_of("SECRET"));
        f.add_link("/m/in.mtl", "a.mtl");
        f.add_link("/m/out.png", "/secret");
        f.add_link("/m/out.mtl", "/secret");
        f.add_link("/m/up", "..");
        f.add_link("/m/loop", "loop");
        f.add_special("/m/fifo", glance::FileKind::Fifo);
        f.add_special("/m/dev", glance::FileKind::CharDevice);
        f.add_folder("/m/dir");
        return f;
    }();
    return fs;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view in(reinterpret_cast<const char*>(data), size);
    const std::size_t cut = in.find("\n#mtl\n");
    const std::string_view model = in.substr(0, cut);
    glance::MemoryFileSystem fs = folder();
    if (cut != std::string_view::npos) fs.add_file("/m/f.mtl", bytes_of(in.substr(cut + 6)));
    const glance::ReferencedFiles refs(&fs, "/m", "fuzz.obj");
    // In pieces of 1 to 64 bytes, as a large file is read: the one pass's result, exactly.
    const Outcome whole = outcome([&] { return glance::parse_obj(model, "fuzz.obj", &refs); });
    const std::size_t piece = 1 + (size > 0 ? data[size - 1] % 64 : 0);
    const Outcome pieces = outcome([&] { return glance::detail::parse_obj_in_pieces(model, "fuzz.obj", &refs, {}, piece); });
    if (whole.error != pieces.error || !same_meshes(whole.scene, pieces.scene)) __builtin_trap();
    if (whole.error.empty()) {
        const glance::Scene& s = whole.scene;
        for (const glance::Mesh& m : s.meshes) {
            for (std::uint32_t i : m.indices)
                if (i >= m.positions.size()) __builtin_trap();
            if (m.normals.size() != m.positions.size()) __builtin_trap();
            if (!m.uvs.empty() && m.uvs.size() != m.positions.size()) __builtin_trap();
            if (!m.colours.empty()) __builtin_trap(); // OBJ has no vertex colours
            if (m.material < -1 || m.material >= int(s.materials.size())) __builtin_trap();
        }
        for (const glance::SurfaceMaterial& mat : s.materials)
            if (mat.base_colour_texture < -1 || mat.base_colour_texture >= int(s.textures.size())) __builtin_trap();
        for (const glance::SurfaceTexture& t : s.textures)
            if (t.texels.size() != std::size_t(t.width) * std::size_t(t.height) || t.texels.empty()) __builtin_trap();
    } else if (whole.error.find("SECRET") != std::string::npos && in.find("SECRET") == std::string_view::npos) {
        __builtin_trap();
    }
    if (fs.reads("/secret") != 0) __builtin_trap();
    return 0;
}
