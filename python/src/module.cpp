// glance._glance: the Python binding of libglance (docs/PYTHON.md). The package glance
// (python/glance/__init__.py) re-exports it and adds the few functions written in Python.
//
// Every Fresnel form is vectorised over numpy arrays with broadcasting, once for float64 and once
// for float32 (a float32 input gives float32 out, anything else float64). Environment, Scene and
// render wrap the library's objects; render's options are the command line's, read by the same
// parser (glance_cli's parse_render_args), so their defaults, ranges and messages are the
// program's. glance::Error becomes ValueError (a bad value) or OSError (a file); the GIL is
// released while loading and rendering, and a render polls for Ctrl-C (KeyboardInterrupt).
#include "cli/commands.h"
#include "glance/env.h"
#include "glance/error.h"
#include "glance/fresnel.h"
#include "glance/fresnel_model.h"
#include "glance/gl.h"
#include "glance/image.h"
#include "glance/materials.h"
#include "glance/render.h"
#include "glance/scene.h"
#include "glance/version.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <thread>

namespace py = pybind11;
namespace fr = glance::fresnel;
using namespace pybind11::literals;

namespace {

// ---- errors -------------------------------------------------------------------------------

/// A message as Python's user reads it: an option named by its keyword ("--camera-pos: ..."
/// reads "camera_pos: ..."), one line.
std::string python_message(const std::string& message) {
    std::string m = glance::first_line(message);
    if (m.rfind("--", 0) == 0) {
        m.erase(0, 2);
        for (std::size_t i = 0; i < m.size() && m[i] != ':' && m[i] != ' ' && m[i] != ','; ++i)
            if (m[i] == '-') m[i] = '_';
    }
    return m;
}

/// OSError: a file could not be read or written.
struct FileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Runs f; a glance::Error from a step that reads files is an OSError unless it names a field.
template <class F> auto reading(F&& f) {
    try {
        return f();
    } catch (const glance::Error& e) {
        if (!e.field().empty()) throw py::value_error(glance::first_line(e.what()));
        throw FileError(glance::first_line(e.what()));
    }
}

// ---- Fresnel, vectorised ------------------------------------------------------------------

template <class T> void def_forms(py::module_& m, const std::string& suffix) {
    m.def(("dielectric" + suffix).c_str(), py::vectorize([](T c, T eta) { return fr::dielectric(c, eta); }), "cos_i"_a,
          "eta"_a,
          "dielectric(cos_i, eta): unpolarised reflectance (s + p) / 2 of a dielectric, exact (Snell's law, total "
          "internal reflection).");
    m.def(("_dielectric_s" + suffix).c_str(), py::vectorize([](T c, T eta) { return fr::dielectric_sp(c, eta).s; }),
          "cos_i"_a, "eta"_a);
    m.def(("_dielectric_p" + suffix).c_str(), py::vectorize([](T c, T eta) { return fr::dielectric_sp(c, eta).p; }),
          "cos_i"_a, "eta"_a);
    m.def(("refracted_cos" + suffix).c_str(), py::vectorize([](T c, T eta) { return fr::refracted_cos(c, eta); }),
          "cos_i"_a, "eta"_a,
          "refracted_cos(cos_i, eta): cosine of the refracted angle by Snell's law (0 past the critical angle).");
    m.def(("cook_torrance" + suffix).c_str(), py::vectorize([](T c, T eta) { return fr::cook_torrance(c, eta); }),
          "cos_i"_a, "eta"_a,
          "cook_torrance(cos_i, eta): Cook and Torrance's closed form (1982), g = sqrt(eta^2 + c^2 - 1).");
    m.def(("_schlick2" + suffix).c_str(), py::vectorize([](T f0, T c) { return fr::schlick(f0, c); }), "f0"_a,
          "cos_i"_a);
    m.def(("_schlick3" + suffix).c_str(), py::vectorize([](T f0, T f90, T c) { return fr::schlick(f0, f90, c); }),
          "f0"_a, "f90"_a, "cos_i"_a);
    m.def(("schlick_dielectric" + suffix).c_str(),
          py::vectorize([](T c, T eta) { return fr::schlick_dielectric(c, eta); }), "cos_i"_a, "eta"_a,
          "schlick_dielectric(cos_i, eta): Schlick's approximation with F0 = f0_from_ior(eta), and total internal "
          "reflection.");
    m.def(("_conductor" + suffix).c_str(), py::vectorize([](T c, T eta, T k) { return fr::conductor(c, eta, k); }),
          "cos_i"_a, "eta"_a, "k"_a);
    m.def(("_conductor_s" + suffix).c_str(),
          py::vectorize([](T c, T eta, T k) { return fr::conductor_sp(c, eta, k).s; }), "cos_i"_a, "eta"_a, "k"_a);
    m.def(("_conductor_p" + suffix).c_str(),
          py::vectorize([](T c, T eta, T k) { return fr::conductor_sp(c, eta, k).p; }), "cos_i"_a, "eta"_a, "k"_a);
    m.def(("f0_from_ior" + suffix).c_str(), py::vectorize([](T eta) { return fr::f0_from_ior(eta); }), "eta"_a,
          "f0_from_ior(eta): reflectance at normal incidence, ((eta - 1) / (eta + 1))^2.");
    m.def(("ior_from_f0" + suffix).c_str(), py::vectorize([](T f0) { return fr::ior_from_f0(f0); }), "f0"_a,
          "ior_from_f0(f0): the eta > 1 whose F0 is f0.");
    m.def(("f82_tint" + suffix).c_str(), py::vectorize([](T f0, T tint, T c) { return fr::f82_tint(f0, tint, c); }),
          "f0"_a, "tint"_a, "cos_i"_a,
          "f82_tint(f0, tint, cos_i): the F82-tint form for conductors (Hoffman 2019; Kutz et al. 2021).");
}

std::string option_text(const std::string& key, const py::handle& v);

// ---- the registry's dispatch ------------------------------------------------------------------

/// F for a model of the registry ("exact", "schlick:0.8", "f82-tint", "constant:0.3", ...) on a
/// surface given by ior, f0, ior and k, or a named material: glance fresnel's table as an array
/// (cos_i's shape; a named conductor adds a last axis of 3, R G B).
py::array_t<double> registry_reflectance(const std::string& model,
                                         const py::array_t<double, py::array::forcecast>& cos_i, const py::object& ior,
                                         const py::object& f0, const py::object& k,
                                         std::optional<std::string> material) {
    glance::cli::FresnelArgs args; // glance fresnel's own options and rules (fresnel_surface)
    args.model = model;
    const auto number = [](const char* key, const py::object& v) -> std::optional<std::string> {
        if (v.is_none()) return std::nullopt;
        return option_text(key, v);
    };
    args.ior = number("ior", ior);
    args.f0 = number("f0", f0);
    args.k = number("k", k);
    args.material = material;
    glance::cli::FresnelSurface s;
    try {
        s = glance::cli::fresnel_surface(args);
    } catch (const glance::Error& e) {
        throw py::value_error(python_message(glance::cli::message_for(glance::cli::Command::Fresnel, e)));
    }
    std::vector<py::ssize_t> shape(cos_i.shape(), cos_i.shape() + cos_i.ndim());
    if (s.channels == 3) shape.push_back(3);
    py::array_t<double> out(shape);
    const double* c = cos_i.data();
    double* o = out.mutable_data();
    const std::size_t n = std::size_t(cos_i.size()), m = std::size_t(s.channels);
    for (std::size_t j = 0; j < n; ++j)
        for (std::size_t i = 0; i < m; ++i)
            o[j * m + i] = glance::reflectance(s.choice.model, s.param[i], s.channel[i], c[j]);
    return out;
}

// ---- Environment ----------------------------------------------------------------------------

glance::EnvRange parse_range(const std::string& range) {
    if (range == "hdr") return glance::EnvRange::Hdr;
    if (range == "ldr") return glance::EnvRange::Ldr;
    throw py::value_error("range: '" + range + "' is not hdr or ldr");
}

py::array_t<float> vec3(glm::vec3 v) {
    py::array_t<float> a(3);
    auto r = a.mutable_unchecked<1>();
    for (int c = 0; c < 3; ++c) r(c) = v[c];
    return a;
}

py::dict light_of(const glance::Environment& env) {
    const glance::EnvLight& l = env.light();
    return py::dict("direction"_a = vec3(l.direction), "irradiance"_a = vec3(l.irradiance),
                    "colour"_a = vec3(l.colour()), "intensity"_a = l.intensity(), "solid_angle_sr"_a = l.solid_angle);
}

/// The fields of `glance info MAP --json`.
py::dict info_of(const glance::Environment& env) {
    const glance::EnvStats& s = env.stats();
    return py::dict("file"_a = env.name(), "width"_a = env.image().width, "height"_a = env.image().height,
                    "min_luminance"_a = s.min_luminance, "max_luminance"_a = s.max_luminance,
                    "dynamic_range_stops"_a = s.dynamic_range_stops, "sky_level"_a = s.sky_level,
                    "brightest_direction"_a = vec3(env.light().direction), "light"_a = light_of(env),
                    "replaced_texels"_a = s.replaced_texels);
}

py::array_t<float> image_array(const glance::Image& img) {
    py::array_t<float> a({img.height, img.width, img.channels});
    std::copy(img.pixels.begin(), img.pixels.end(), a.mutable_data());
    return a;
}

py::array_t<float> lookup(const glance::Environment& env,
                          const py::array_t<float, py::array::c_style | py::array::forcecast>& dirs) {
    if (dirs.ndim() != 2 || dirs.shape(1) != 3)
        throw py::value_error("directions: an N x 3 array is needed, not one of shape " +
                              std::string(py::str(py::tuple(
                                  py::cast(std::vector<py::ssize_t>(dirs.shape(), dirs.shape() + dirs.ndim()))))));
    const py::ssize_t n = dirs.shape(0);
    py::array_t<float> out({n, py::ssize_t(3)});
    const float* in = dirs.data();
    float* o = out.mutable_data();
    for (py::ssize_t i = 0; i < n; ++i) {
        const glm::vec3 d(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
        const float len = glm::length(d);
        if (!(len > 0.0f) || !std::isfinite(len))
            throw py::value_error("directions: row " + std::to_string(i) + " is not a finite, non-zero vector");
        const glm::vec3 r = env.radiance(d / len);
        for (int c = 0; c < 3; ++c) o[3 * i + c] = r[c];
    }
    return out;
}

// ---- a model's materials, textures and cameras: the fields of `glance info MODEL --json` ------

py::object optional_float(const std::optional<float>& v) { return v ? py::object(py::float_(*v)) : py::object(py::none()); }

py::list materials_of(const glance::Scene& scene) {
    py::list out;
    for (const glance::SurfaceMaterial& m : scene.materials)
        out.append(py::dict("name"_a = m.name, "format"_a = m.gltf ? "gltf" : "obj", "base_colour"_a = vec3(m.base_colour),
                            "opacity"_a = m.opacity, "alpha_cutoff"_a = optional_float(m.alpha_cutoff),
                            "specular"_a = m.specular ? py::object(vec3(*m.specular)) : py::object(py::none()),
                            "shininess"_a = optional_float(m.shininess), "metallic"_a = m.metallic,
                            "roughness"_a = m.roughness, "ior"_a = optional_float(m.ior),
                            "texture"_a = m.base_colour_texture >= 0 ? py::object(py::int_(m.base_colour_texture))
                                                                     : py::object(py::none())));
    return out;
}

py::list textures_of(const glance::Scene& scene) {
    py::list out;
    for (const glance::SurfaceTexture& t : scene.textures)
        out.append(py::dict("name"_a = t.name, "width"_a = t.width, "height"_a = t.height, "wrap_s"_a = glance::wrap_name(t.wrap_s),
                            "wrap_t"_a = glance::wrap_name(t.wrap_t), "filter"_a = t.nearest ? "nearest" : "linear"));
    return out;
}

py::list cameras_of(const glance::Scene& scene) {
    py::list out;
    for (const glance::SceneCamera& c : scene.cameras)
        out.append(py::dict("name"_a = c.name, "position"_a = vec3(c.camera.position), "look_at"_a = vec3(c.camera.look_at),
                            "up"_a = vec3(c.camera.up), "yfov_deg"_a = c.camera.fov_deg, "aspect"_a = optional_float(c.aspect)));
    return out;
}

// ---- render ---------------------------------------------------------------------------------

/// One keyword argument as the command line would give it.
std::string option_text(const std::string& key, const py::handle& v) {
    if (py::isinstance<py::bool_>(v)) throw py::value_error(key + ": a flag is given as True or False only to shadows");
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) return py::str(py::repr(v)).cast<std::string>();
    if (py::isinstance<py::sequence>(v)) {
        const auto seq = v.cast<py::sequence>();
        std::string text;
        const std::string sep = key == "size" ? "x" : ",";
        for (std::size_t i = 0; i < seq.size(); ++i) {
            if (!py::isinstance<py::int_>(seq[i]) && !py::isinstance<py::float_>(seq[i]))
                throw py::value_error(key + ": every item must be a number");
            text += (i ? sep : "") + py::str(py::repr(seq[i])).cast<std::string>();
        }
        return text;
    }
    throw py::value_error(key + ": " + std::string(py::str(py::type::of(v).attr("__name__"))) +
                          " is not a value for it");
}

glance::cli::RenderArgs render_args(const py::kwargs& options) {
    glance::cli::RenderArgs a;
    for (const auto& [k, v] : options) {
        const std::string key = k.cast<std::string>();
        if (key == "shadows") {
            if (!py::isinstance<py::bool_>(v)) throw py::value_error("shadows: True or False");
            a.shadows = v.cast<bool>();
            continue;
        }
        const std::string text = option_text(key, v);
        if (key == "size")
            a.size = text, a.size_given = true;
        else if (key == "spp")
            a.spp = text;
        else if (key == "fov")
            a.fov = text, a.fov_given = true;
        else if (key == "camera_pos")
            a.camera_pos = text;
        else if (key == "look_at")
            a.look_at = text;
        else if (key == "up")
            a.up = text, a.up_given = true;
        else if (key == "camera")
            a.camera = text;
        else if (key == "polarizer")
            a.polarizer = text;
        else if (key == "blend")
            a.blend = text;
        else if (key == "ior")
            a.ior = text;
        else if (key == "f0")
            a.f0 = text;
        else if (key == "diffuse")
            a.diffuse = text;
        else if (key == "specular")
            a.specular = text;
        else if (key == "shininess")
            a.shininess = text;
        else if (key == "material")
            a.material = text;
        else if (key == "background")
            a.background = text;
        else if (key == "threads")
            a.threads = text;
        else if (key == "max_side")
            a.max_side = text;
        else if (key == "max_pixels")
            a.max_pixels = text;
        else if (key == "backend")
            a.backend = text;
        else
            throw py::type_error(
                "render() got an unexpected keyword argument '" + key +
                "' (options: size, spp, fov, camera_pos, look_at, up, camera, blend, ior, f0, diffuse, specular, "
                "shininess, material, shadows, polarizer, background, threads, backend, max_side, max_pixels)");
    }
    return a;
}

/// render() and render_layers(): the options as the command line parses them, the render on its
/// own thread (Ctrl-C cancels), a glance::Error as ValueError.
glance::RenderedLayers run_render(const glance::Scene& scene, const glance::Environment& env,
                                  const glance::cli::RenderArgs& args, std::vector<glance::Layer>* layers = nullptr) {
    if (args.backend != "cpu" && args.backend != "gl")
        throw py::value_error("backend: '" + args.backend + "' is not cpu or gl");
    std::unique_ptr<glance::ValidSettings> settings;
    glance::cli::RenderJob job;
    try {
        job = glance::cli::parse_render_args(args);
        if (layers) *layers = job.settings.film.layers;
        settings = std::make_unique<glance::ValidSettings>(job.settings);
        glance::cli::place_camera(*settings, job, scene);
    } catch (const glance::Error& e) {
        throw py::value_error(python_message(glance::cli::message_for(glance::cli::Command::Render, e)));
    }
    std::atomic<bool> cancel{false};
    settings->set_cancel(&cancel);
    glance::RenderedLayers out;
    std::exception_ptr failure;
    {
        // The render on its own thread, this one waiting without the GIL and taking it back every
        // 50 ms to let Python see a signal: Ctrl-C (in a terminal, or Jupyter's interrupt) cancels.
        py::gil_scoped_release release;
        std::atomic<bool> done{false};
        std::thread worker([&] {
            try {
                if (args.backend == "gl") {
                    out.beauty = glance::render_gl(scene, env, *settings); // headless EGL (glance/gl.h)
                } else {
                    const glance::SceneAccel accel(scene, job.settings.runtime.threads);
                    out = glance::render_layers(accel, env, *settings);
                }
            } catch (...) {
                failure = std::current_exception();
            }
            done = true;
        });
        while (!done) {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0) {
                cancel = true;
                worker.join();
                throw py::error_already_set();
            }
        }
        worker.join();
    }
    if (failure) {
        try {
            std::rethrow_exception(failure);
        } catch (const glance::Error& e) {
            throw py::value_error(python_message(e.what()));
        }
    }
    return out;
}

py::array_t<float> render(const glance::Scene& scene, const glance::Environment& env, const py::kwargs& options) {
    return image_array(run_render(scene, env, render_args(options)).beauty);
}

/// The beauty and the named layers of `glance render --aov` (docs/AOV.md), as arrays by name.
py::dict render_layers(const glance::Scene& scene, const glance::Environment& env, const py::object& layers,
                       const py::kwargs& options) {
    glance::cli::RenderArgs args = render_args(options);
    std::string names;
    if (py::isinstance<py::str>(layers)) {
        names = layers.cast<std::string>();
    } else if (py::isinstance<py::sequence>(layers)) {
        for (const py::handle item : layers.cast<py::sequence>()) {
            if (!py::isinstance<py::str>(item)) throw py::value_error("layers: every item must be a layer's name");
            names += (names.empty() ? "" : ",") + item.cast<std::string>();
        }
    } else {
        throw py::value_error("layers: a layer's name or a sequence of them");
    }
    args.aov = names;
    if (args.backend == "gl") throw py::value_error("layers: the gl backend renders the beauty only; use backend='cpu'");
    std::vector<glance::Layer> order;
    const glance::RenderedLayers out = run_render(scene, env, args, &order);
    py::dict result;
    result["beauty"] = image_array(out.beauty);
    for (std::size_t i = 0; i < out.layers.size(); ++i)
        result[py::str(std::string(glance::layer_info(order[i]).name))] = image_array(out.layers[i]);
    return result;
}

glance::Image image_of(const py::array_t<float, py::array::c_style | py::array::forcecast>& a) {
    if (a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4) || a.shape(0) < 1 || a.shape(1) < 1)
        throw py::value_error("image: an H x W x 3 or H x W x 4 array is needed");
    if (a.shape(0) > (1 << 20) || a.shape(1) > (1 << 20)) throw py::value_error("image: larger than 2^20 on a side");
    glance::Image img(int(a.shape(1)), int(a.shape(0)), int(a.shape(2)));
    std::copy(a.data(), a.data() + a.size(), img.pixels.begin());
    return img;
}

} // namespace

PYBIND11_MODULE(_glance, m) {
    m.doc() = "glance: Fresnel-modulated environment reflections (after Olano 2010), from Python.";
    m.attr("__version__") = glance::version();
    py::register_exception<FileError>(m, "_FileError", PyExc_OSError);

    py::module_ fresnel =
        m.def_submodule("fresnel", "Every Fresnel form of glance/fresnel.h, vectorised over numpy arrays.");
    def_forms<double>(fresnel, "");
    def_forms<float>(fresnel, "_f32"); // glance.fresnel picks these when every array given is float32

    fresnel.def(
        "reflectance", &registry_reflectance, "model"_a, "cos_i"_a, py::kw_only(), "ior"_a = py::none(),
        "f0"_a = py::none(), "k"_a = py::none(), "material"_a = py::none(),
        "reflectance(model, cos_i, *, ior=None, f0=None, k=None, material=None): F by a model of the registry "
        "(exact, cook-torrance, schlick[:F90], conductor, f82-tint[:TINT], constant:K), as `glance fresnel --model` "
        "computes it, on a dielectric (ior, default 1.5, or f0), a conductor (ior and k) or a named material "
        "(a conductor adds a last axis: R, G, B).");
    py::list materials;
    for (const glance::OpticalMaterial& mat : glance::optical_materials())
        materials.append(py::dict("name"_a = std::string(mat.name), "conductor"_a = mat.conductor, "ior"_a = mat.ior,
                                  "eta"_a = vec3(mat.eta), "k"_a = vec3(mat.k), "source"_a = std::string(mat.source)));
    fresnel.attr("_materials") = materials;

    py::class_<glance::Environment>(m, "Environment",
                                    "An environment map with its light and ambient SH (glance/env.h).")
        .def_static(
            "load",
            [](const std::string& path, const std::string& range, float rotate) {
                const glance::EnvRange r = parse_range(range);
                py::gil_scoped_release release;
                return reading([&] { return glance::load_environment(path, r, rotate); });
            },
            "path"_a, "range"_a = "hdr", "rotate"_a = 0.0f,
            "Loads a map (.hdr .exr .pfm .png .jpg) or 'default' (the built-in sky); range 'ldr' is the note's "
            "8-bit version; rotate turns it about +Y in degrees.")
        .def_property_readonly(
            "light", &light_of,
            "The light at the map's brightest point: direction, irradiance, colour, intensity, solid_angle_sr.")
        .def_property_readonly(
            "sh",
            [](const glance::Environment& e) {
                py::array_t<float> a({9, 3});
                for (int k = 0; k < 9; ++k)
                    for (int c = 0; c < 3; ++c) a.mutable_at(k, c) = e.ambient_sh().coeffs[k][c];
                return a;
            },
            "The ambient irradiance's 9 SH coefficients (9 x 3, RGB), map space, without the light's region.")
        .def_property_readonly(
            "image", [](const glance::Environment& e) { return image_array(e.image()); },
            "The map as a float32 H x W x 3 array of linear radiance.")
        .def("lookup", &lookup, "directions"_a,
             "Radiance (N x 3) toward each of N world directions (N x 3), as a mirror sees it.")
        .def("info", &info_of, "The fields of `glance info MAP --json`.")
        .def("__repr__", [](const glance::Environment& e) {
            return "<glance.Environment '" + glance::printable(e.name()) + "' " + std::to_string(e.image().width) +
                   "x" + std::to_string(e.image().height) + ">";
        });

    py::class_<glance::Scene>(m, "Scene", "Triangle meshes and spheres (glance/scene.h).")
        .def_static(
            "load",
            [](const std::string& path) {
                py::gil_scoped_release release;
                return reading([&] { return glance::load_scene(path); });
            },
            "path"_a, "Loads .obj, .gltf, .glb, or a built-in model: 'sphere', 'torus', 'teapot'.")
        .def_property_readonly("triangles", &glance::Scene::triangle_count, "How many triangles.")
        .def_property_readonly(
            "spheres", [](const glance::Scene& s) { return s.spheres.size(); }, "How many spheres.")
        .def_property_readonly("materials", &materials_of,
                               "The file's materials as it states them (dicts with the fields of `glance info MODEL "
                               "--json`: name, format, base_colour, opacity, alpha_cutoff, specular, shininess, "
                               "metallic, roughness, ior, texture); docs/MATERIALS.md maps them onto the two layers.")
        .def_property_readonly("textures", &textures_of,
                               "The textures the materials use: name, width, height, wrap_s, wrap_t, filter.")
        .def_property_readonly("cameras", &cameras_of,
                               "The file's perspective cameras: name, position, look_at, up, yfov_deg, aspect "
                               "(render(camera=NAME or INDEX) takes one).")
        .def("__repr__", [](const glance::Scene& s) {
            return "<glance.Scene " + std::to_string(s.triangle_count()) + " triangles, " +
                   std::to_string(s.spheres.size()) + " spheres>";
        });

    m.def(
        "render", &render, "scene"_a, "env"_a,
        "render(scene, env, **options) -> float32 H x W x 3 (x 4 with background='transparent') array of linear "
        "radiance.\n\nOptions, as `glance render`'s with snake_case names and the same defaults and checks:\n"
        "  size=(W, H) (800, 800); spp=4; fov=40 (vertical, degrees); camera_pos=(x, y, z) and look_at=(x, y, z) "
        "(default: framing the model); up=(0, 1, 0);\n"
        "  blend='schlick' (a Fresnel model of the registry: exact, cook-torrance, schlick, "
        "schlick:F90, constant:F, ...); ior=1.5 | f0=0.04 | material='gold' (one of them);\n"
        "  diffuse=(r, g, b), specular=(r, g, b), shininess; shadows=False; background='env' | 'transparent' | "
        "'R,G,B'; threads=0 (all cores); backend='cpu' (Embree) | 'gl' (OpenGL 3.3, headless); max_side, max_pixels.\n"
        "The model, the map's range and rotation, and the exposure and tone map belong to Scene.load, "
        "Environment.load and write_image.\n"
        "The GIL is released while rendering; Ctrl-C raises KeyboardInterrupt.");
    m.def("render_layers", &render_layers, "scene"_a, "env"_a, "layers"_a,
          "render_layers(scene, env, layers, **options) -> dict of float32 H x W x C arrays: 'beauty' (as render() "
          "returns it) and each layer named in layers (a name or a sequence of them, as `glance render --aov`: "
          "fresnel, fresnel_s, fresnel_p, mirror, blinn_phong, normal, position, depth, light_visibility, uv, "
          "material_id, alpha; docs/AOV.md), C its channels. Options as render()'s; the cpu backend only.");
    m.def(
        "write_image",
        [](const std::string& path, const py::array_t<float, py::array::c_style | py::array::forcecast>& a,
           float exposure, const std::string& tonemap) {
            glance::WriteOptions o;
            o.exposure = exposure;
            try {
                o.tone_map = glance::parse_tone_map(tonemap);
            } catch (const glance::Error& e) {
                throw py::value_error(glance::first_line(e.what()));
            }
            const glance::Image img = image_of(a);
            py::gil_scoped_release release;
            reading([&] {
                glance::write_image(path, img, o);
                return 0;
            });
        },
        "path"_a, "image"_a, "exposure"_a = 0.0f, "tonemap"_a = "aces",
        "Writes an H x W x 3 (or x 4) array of linear radiance as .png (tone mapped, sRGB), .exr, .hdr or .pfm, "
        "atomically, as `glance render` writes its output.");
}
