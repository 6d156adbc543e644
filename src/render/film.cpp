// The film: the layers it can hold beside the beauty (their names and channels), and the last
// step of a render, each pixel's samples averaged into the images (tile.h).
#include "tile.h"

#include "glance/core/error.h"

#include <fmt/core.h>

#include <array>
#include <limits>

namespace glance {

namespace {

constexpr std::array<LayerInfo, 12> kLayers = {{
    {Layer::Fresnel, "fresnel", "RGB", "F per channel"},
    {Layer::FresnelS, "fresnel_s", "RGB", "R_s per channel"},
    {Layer::FresnelP, "fresnel_p", "RGB", "R_p per channel"},
    {Layer::Mirror, "mirror", "RGB", "the mirror layer F*Env(R) alone"},
    {Layer::BlinnPhong, "blinn_phong", "RGB", "the Blinn-Phong layer (1-F)*BlinnPhong alone"},
    {Layer::Normal, "normal", "XYZ", "world-space normal toward the viewer"},
    {Layer::Position, "position", "XYZ", "world-space hit point"},
    {Layer::Depth, "depth", "Z", "distance from the camera"},
    {Layer::LightVisibility, "light_visibility", "Y", "the light's visibility (1 lit, 0 shadowed)"},
    {Layer::Uv, "uv", "UV", "texture coordinates"},
    {Layer::MaterialId, "material_id", "X", "the file's material index + 1 (0: none), -1 for the background"},
    {Layer::Alpha, "alpha", "A", "coverage"},
}};

} // namespace

std::span<const LayerInfo> layer_table() { return kLayers; }

const LayerInfo& layer_info(Layer layer) { return kLayers[std::size_t(layer)]; }

Layer parse_layer(std::string_view name) {
    std::string names;
    for (const LayerInfo& l : kLayers) {
        if (l.name == name) return l.layer;
        names += names.empty() ? "" : ", ";
        names += l.name;
    }
    throw Error("aov", fmt::format("unknown layer '{}' (one of: {})", printable(cut(name)), names));
}

namespace render_detail {

void resolve(const Tile& t, int spp, bool transparent, const TileBuffers& b, Image& img) {
    std::size_t i = 0;
    for (int py = t.y0; py < t.y1; ++py)
        for (int px = t.x0; px < t.x1; ++px) {
            glm::vec3 sum(0.0f);
            float coverage = 0.0f;
            for (int k = 0; k < spp; ++k, ++i) {
                sum += b.colour[i];
                coverage += b.coverage[i];
            }
            float* out = img.at(px, py);
            const float inv = 1.0f / (transparent && coverage > 0.0f ? coverage : float(spp));
            out[0] = sum.x * inv;
            out[1] = sum.y * inv;
            out[2] = sum.z * inv;
            if (transparent) out[3] = coverage / float(spp);
        }
}

void resolve_layers(const Tile& t, int spp, std::span<const Layer> layers, const TileBuffers& b, std::vector<Image>& out) {
    std::size_t first = 0;
    for (int py = t.y0; py < t.y1; ++py)
        for (int px = t.x0; px < t.x1; ++px, first += std::size_t(spp)) {
            SampleLayers sum;
            glm::vec3 normal(0.0f), position(0.0f);
            float visibility = 0.0f, hits = 0.0f, coverage = 0.0f, depth = std::numeric_limits<float>::infinity();
            for (std::size_t i = first; i < first + std::size_t(spp); ++i) {
                const SampleLayers& s = b.layers[i];
                sum.mirror += s.mirror;
                sum.blinn_phong += s.blinn_phong;
                coverage += b.coverage[i];
                if (!is_hit(b.primary[i])) continue;
                hits += 1.0f;
                sum.fresnel += s.fresnel;
                sum.fresnel_s += s.fresnel_s;
                sum.fresnel_p += s.fresnel_p;
                sum.uv += s.uv;
                normal += b.normal[i];
                position += b.position[i];
                visibility += b.visibility[i];
                if (b.primary[i].ray.tfar < depth) { // the nearest hit's depth and material
                    depth = b.primary[i].ray.tfar;
                    sum.material = s.material;
                }
            }
            const float all = 1.0f / float(spp), hit = hits > 0.0f ? 1.0f / hits : 0.0f;
            for (std::size_t k = 0; k < layers.size(); ++k) {
                float* o = out[k].at(px, py);
                const auto put = [o](glm::vec3 v) { o[0] = v.x, o[1] = v.y, o[2] = v.z; };
                switch (layers[k]) {
                case Layer::Fresnel: put(sum.fresnel * hit); break;
                case Layer::FresnelS: put(sum.fresnel_s * hit); break;
                case Layer::FresnelP: put(sum.fresnel_p * hit); break;
                case Layer::Mirror: put(sum.mirror * all); break;
                case Layer::BlinnPhong: put(sum.blinn_phong * all); break;
                case Layer::Normal: put(normal * hit); break;
                case Layer::Position: put(position * hit); break;
                case Layer::Depth: o[0] = depth; break;
                case Layer::LightVisibility: o[0] = visibility * hit; break;
                case Layer::Uv: o[0] = sum.uv.x * hit, o[1] = sum.uv.y * hit; break;
                case Layer::MaterialId: o[0] = sum.material; break;
                case Layer::Alpha: o[0] = coverage * all; break;
                }
            }
        }
}

} // namespace render_detail

} // namespace glance
