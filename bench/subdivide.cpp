// Makes the large meshes of the scaling benchmark: every triangle of an OBJ split into four at
// its edge midpoints (midpoints shared between neighbours), written as OBJ.
//   bench_subdivide IN.obj OUT.obj [TIMES]
#include <glance/core/error.h>
#include <glance/scene/scene.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: bench_subdivide IN.obj OUT.obj [TIMES]\n");
        return 2;
    }
    try {
        glance::Scene scene = glance::load_scene(argv[1]);
        const int times = argc > 3 ? std::stoi(argv[3]) : 1;
        std::ofstream out(argv[2]);
        std::size_t base = 1;
        for (glance::Mesh& m : scene.meshes) {
            for (int t = 0; t < times; ++t) {
                std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
                const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
                    const auto key = std::minmax(a, b);
                    auto [it, fresh] = mid.try_emplace({key.first, key.second}, std::uint32_t(m.positions.size()));
                    if (fresh) m.positions.push_back(0.5f * (m.positions[a] + m.positions[b]));
                    return it->second;
                };
                std::vector<std::uint32_t> next;
                next.reserve(m.indices.size() * 4);
                for (std::size_t i = 0; i < m.indices.size(); i += 3) {
                    const std::uint32_t a = m.indices[i], b = m.indices[i + 1], c = m.indices[i + 2];
                    const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
                    next.insert(next.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
                }
                m.indices = std::move(next);
            }
            for (const glm::vec3& p : m.positions) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
            for (std::size_t i = 0; i < m.indices.size(); i += 3)
                out << "f " << m.indices[i] + base << ' ' << m.indices[i + 1] + base << ' ' << m.indices[i + 2] + base << '\n';
            base += m.positions.size();
            std::fprintf(stderr, "%s: %zu triangles\n", argv[2], m.indices.size() / 3);
        }
        return out ? 0 : 1;
    } catch (const glance::Error& e) {
        std::fprintf(stderr, "bench_subdivide: %s\n", e.what());
        return 1;
    }
}
