"""The Python module against the program and against physics (run by ctest as python.pytest).

GLANCE is the glance program of the same build; PYTHONPATH holds build/python.
"""
import csv
import io
import os
import pathlib
import subprocess
import tempfile

import numpy as np
import pytest

import glance
from glance import fresnel as f

GLANCE = os.environ.get("GLANCE", "glance")
ANGLES = list(range(0, 90, 7)) + [89]


def cli_csv(*args):
    out = subprocess.run([GLANCE, "fresnel", "--format", "csv", "--angles", ",".join(map(str, ANGLES)), *args],
                         check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    cos = np.array([float(r["cos_theta"]) for r in rows])
    return cos, {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k not in ("angle_deg", "cos_theta")}


# ---- Fresnel: every form equals the program's table to 1e-6 -----------------------------------

@pytest.mark.parametrize("eta", [1.33, 1.5, 2.42, 0.67])
def test_dielectric_forms_equal_the_cli(eta):
    cos, exact = cli_csv("--model", "exact", "--ior", str(eta))
    s, p = f.dielectric_sp(cos, eta)
    assert np.allclose(f.dielectric(cos, eta), exact["F"], atol=1e-6, rtol=0)
    assert np.allclose(s, exact["F_s"], atol=1e-6, rtol=0)
    assert np.allclose(p, exact["F_p"], atol=1e-6, rtol=0)
    _, ct = cli_csv("--model", "cook-torrance", "--ior", str(eta))
    if eta > 1:
        assert np.allclose(f.cook_torrance(cos, eta), ct["F"], atol=1e-6, rtol=0)
    _, sch = cli_csv("--model", "schlick", "--ior", str(eta))
    assert np.allclose(f.schlick_dielectric(cos, eta), sch["F"], atol=1e-6, rtol=0)
    _, sch90 = cli_csv("--model", "schlick:0.8", "--ior", str(eta))
    if eta > 1:
        assert np.allclose(f.schlick(f.f0_from_ior(eta), 0.8, cos), sch90["F"], atol=1e-6, rtol=0)


@pytest.mark.parametrize("name", ["gold", "silver", "copper", "aluminium"])
def test_conductors_equal_the_cli_per_channel(name):
    m = f.materials[name]
    for c in range(3):
        cos, exact = cli_csv("--model", "conductor", "--ior", repr(float(m["eta"][c])), "--k", repr(float(m["k"][c])))
        assert np.allclose(f.conductor(cos, m["eta"][c], m["k"][c]), exact["F"], atol=1e-6, rtol=0)
        s, p = f.conductor_sp(cos, complex(m["eta"][c], m["k"][c]))
        assert np.allclose(s, exact["F_s"], atol=1e-6, rtol=0) and np.allclose(p, exact["F_p"], atol=1e-6, rtol=0)
    rgb = f.conductor(np.array([[1.0], [0.5]]), m["eta"], m["k"])  # RGB at once, broadcast
    assert rgb.shape == (2, 3)


@pytest.mark.parametrize("model", ["exact", "cook-torrance", "schlick", "schlick:0.8", "constant:0.3", "conductor", "f82-tint"])
@pytest.mark.parametrize("surface", [["--ior", "1.5"], ["--ior", "0.7"], ["--f0", "0.05"], ["--material", "diamond"]])
def test_every_registry_model_equals_the_cli_on_dielectrics(model, surface):
    args = ["--model", model, *surface]
    r = subprocess.run([GLANCE, "fresnel", "--format", "csv", "--angles", ",".join(map(str, ANGLES)), *args],
                       capture_output=True, text=True)
    kw = {surface[0][2:]: (surface[1] if surface[0] == "--material" else float(surface[1]))}
    name = model
    if r.returncode != 0:  # a model that does not apply: the same refusal
        with pytest.raises(ValueError):
            f.reflectance(name, 0.5, **kw)
        return
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    cos = np.array([float(row["cos_theta"]) for row in rows])
    want = np.array([float(row["F"]) for row in rows])
    assert np.allclose(f.reflectance(name, cos, **kw), want, atol=1e-6, rtol=0)


@pytest.mark.parametrize("model", ["exact", "conductor", "schlick", "f82-tint", "f82-tint:0.6", "constant:0.7"])
def test_every_registry_model_equals_the_cli_on_metals(model):
    for name in ("gold", "copper"):
        cos, cli = cli_csv("--model", model, "--material", name)
        got = f.reflectance(model, cos, material=name)
        assert got.shape == (len(cos), 3)
        for i, ch in enumerate("rgb"):
            assert np.allclose(got[:, i], cli["F_" + ch], atol=1e-6, rtol=0), (name, ch)
    cos, cli = cli_csv("--model", model, "--ior", "0.2", "--k", "3.6")
    assert np.allclose(f.reflectance(model, cos, ior=0.2, k=3.6), cli["F"], atol=1e-6, rtol=0)


def test_physics_brewster_identities_and_bounds():
    brewster = np.cos(np.arctan(1.5))
    s, p = f.dielectric_sp(brewster, 1.5)
    assert abs(p) < 1e-12 and abs(s - 0.1479) < 1e-4
    cos = np.linspace(-1, 1, 2001)
    for eta in (0.5, 1.0, 1.5, 3.0):
        F = f.dielectric(cos, eta)
        assert np.all((F >= 0) & (F <= 1))
        s, p = f.dielectric_sp(cos, eta)
        assert np.allclose(F, (s + p) / 2, atol=1e-15)
    assert np.allclose(f.dielectric(1.0, 1.5), f.f0_from_ior(1.5)) and abs(f.f0_from_ior(1.5) - 0.04) < 1e-15
    assert np.allclose(f.ior_from_f0(f.f0_from_ior(np.array([1.2, 1.5, 2.4]))), [1.2, 1.5, 2.4])
    assert np.all(f.dielectric(np.cos(np.radians([45, 60, 80])), 1 / 1.5) == 1.0)  # total internal reflection
    assert f.schlick(0.04, 1.0) == pytest.approx(0.04) and f.schlick(0.04, 0.0) == pytest.approx(1.0)


def test_broadcasting_and_dtypes():
    cos = np.linspace(0, 1, 7)
    eta = np.array([1.33, 1.5, 2.4])
    assert f.dielectric(cos[:, None], eta).shape == (7, 3)
    assert f.dielectric(cos.astype(np.float32), np.float32(1.5)).dtype == np.float32
    assert f.dielectric(cos.astype(np.float32), 1.5).dtype == np.float32
    assert f.dielectric(cos, 1.5).dtype == np.float64
    assert f.dielectric([0.1, 0.2], 1.5).dtype == np.float64
    assert np.allclose(f.dielectric(cos.astype(np.float32), 1.5), f.dielectric(cos, 1.5), atol=1e-6)
    assert isinstance(f.dielectric(0.5, 1.5), float)


def test_materials_are_read_only_and_sourced():
    assert "gold" in f.materials and f.materials["gold"]["conductor"]
    assert f.materials["glass"]["ior"] == pytest.approx(1.5, abs=0.05)
    assert all(m["source"] for m in f.materials.values())
    with pytest.raises(TypeError):
        f.materials["gold"] = {}
    with pytest.raises(ValueError):
        f.materials["gold"]["eta"][0] = 1.0


# ---- Environment, Scene, render: the program's results, bit for bit ---------------------------

def test_environment_matches_info_json():
    import json
    env = glance.Environment.load("default")
    want = json.loads(subprocess.run([GLANCE, "info", "default", "--json"], check=True, capture_output=True, text=True).stdout)
    got = env.info()
    for k in ("width", "height", "replaced_texels"):
        assert got[k] == want[k]
    for k in ("min_luminance", "max_luminance", "sky_level"):
        assert got[k] == pytest.approx(want[k], rel=1e-5)
    assert got["dynamic_range_stops"] == pytest.approx(want["dynamic_range_stops"], abs=0.005)  # printed to 0.01
    assert np.allclose(got["light"]["direction"], want["light"]["direction"], atol=1e-5)
    assert np.allclose(got["light"]["irradiance"], want["light"]["irradiance"], rtol=1e-5)
    assert env.image.shape == (512, 1024, 3) and env.image.dtype == np.float32
    assert env.sh.shape == (9, 3)
    up = env.lookup(np.array([[0.0, 1.0, 0.0], [0.0, 2.0, 0.0]]))
    assert up.shape == (2, 3) and np.array_equal(up[0], up[1])  # directions are normalised


def test_scene_materials_textures_and_cameras_match_info_json():
    import json
    model = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "models", "blender-style.gltf")
    want = json.loads(subprocess.run([GLANCE, "info", model, "--json"], check=True, capture_output=True, text=True).stdout)
    scene = glance.Scene.load(model)
    assert [m["name"] for m in scene.materials] == [m["name"] for m in want["materials"]] == ["Blue", "Checker"]
    for got, exp in zip(scene.materials, want["materials"]):
        for k in ("format", "alpha_cutoff", "specular", "shininess", "texture"):
            assert got[k] == exp[k], k
        for k in ("opacity", "metallic", "roughness", "ior"):
            assert got[k] == pytest.approx(exp[k], rel=1e-5), k
        assert np.allclose(got["base_colour"], exp["base_colour"], rtol=1e-5)
    assert scene.textures == want["textures"]  # name, size, wrap and filter: all exact
    assert len(scene.cameras) == len(want["cameras"]) == 1
    cam, exp = scene.cameras[0], want["cameras"][0]
    assert cam["name"] == exp["name"] and cam["aspect"] == pytest.approx(exp["aspect"], rel=1e-5)
    for k in ("position", "look_at", "up"):
        assert np.allclose(cam[k], exp[k], rtol=1e-5, atol=1e-6), k
    assert glance.Scene.load("teapot").materials == [] and glance.Scene.load("teapot").cameras == []


def read_pfm(path):
    with open(path, "rb") as fh:
        kind = fh.readline().strip()
        w, h = map(int, fh.readline().split())
        scale = float(fh.readline())
        data = np.frombuffer(fh.read(), dtype="<f4" if scale < 0 else ">f4")
    channels = 3 if kind == b"PF" else 1
    return np.flipud(data.reshape(h, w, channels))  # PFM rows run bottom to top


@pytest.mark.parametrize("model,options,flags", [
    ("teapot", dict(size=(64, 48), spp=2), ["--size", "64x48", "--spp", "2"]),
    ("sphere", dict(size=(40, 40), spp=1, blend="exact", material="gold", shadows=True),
     ["--size", "40x40", "--spp", "1", "--blend", "exact", "--material", "gold", "--shadows"]),
    ("torus", dict(size=(50, 30), spp=1, ior=1.33, fov=30, camera_pos=(0, 1.5, 4), look_at=(0, 0, 0), background="0.2,0.3,0.4"),
     ["--size", "50x30", "--spp", "1", "--ior", "1.33", "--fov", "30", "--camera-pos", "0,1.5,4", "--look-at", "0,0,0",
      "--background", "0.2,0.3,0.4"]),
])
def test_render_equals_the_cli_pfm_bit_for_bit(model, options, flags):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cli.pfm")
        subprocess.run([GLANCE, "render", model, *flags, "-q", "-o", out], check=True)
        cli = read_pfm(out)
    img = glance.render(glance.Scene.load(model), glance.Environment.load("default"), **options)
    assert img.dtype == np.float32 and img.shape == cli.shape
    assert np.array_equal(img, cli)


def test_polarizer_equals_the_cli_bit_for_bit():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cli.pfm")
        subprocess.run([GLANCE, "render", "sphere", "--size", "40x40", "--spp", "2", "--blend", "exact", "--polarizer", "30",
                        "-q", "-o", out], check=True)
        cli = read_pfm(out)
    img = glance.render(glance.Scene.load("sphere"), glance.Environment.load("default"), size=(40, 40), spp=2, blend="exact",
                        polarizer=30)
    assert np.array_equal(img, cli)
    with pytest.raises(ValueError, match="polarizer"):
        glance.render(glance.Scene.load("sphere"), glance.Environment.load("default"), size=(8, 8), polarizer=30)


def test_gl_backend_equals_the_cli_gl_backend():
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "gl.pfm")
        subprocess.run([GLANCE, "render", "sphere", "--backend", "gl", "--size", "48x32", "--spp", "2", "-q", "-o", out], check=True)
        cli = read_pfm(out)
    img = glance.render(glance.Scene.load("sphere"), glance.Environment.load("default"), size=(48, 32), spp=2, backend="gl")
    assert np.array_equal(img, cli)
    cpu = glance.render(glance.Scene.load("sphere"), glance.Environment.load("default"), size=(48, 32), spp=2)
    assert np.mean(np.abs(img - cpu)) < 0.02 * np.mean(cpu)  # the two backends agree (tests/gl proves it closely)


def test_render_layers_are_the_beauty_and_their_closed_forms():
    scene, env = glance.Scene.load("sphere"), glance.Environment.load("default")
    opts = dict(size=(33, 33), spp=1, blend="exact", ior=1.5)
    out = glance.render_layers(scene, env, ["fresnel", "mirror", "blinn_phong", "normal", "depth", "alpha"], **opts)
    assert list(out) == ["beauty", "fresnel", "mirror", "blinn_phong", "normal", "depth", "alpha"]
    assert np.array_equal(out["beauty"], glance.render(scene, env, **opts))  # the same render
    assert out["fresnel"].shape == (33, 33, 3) and out["depth"].shape == (33, 33, 1) and out["alpha"].shape == (33, 33, 1)
    hit = out["alpha"][..., 0] > 0.5
    assert 200 < hit.sum() < 33 * 33  # the sphere fills some of the frame, not all of it
    # beauty = (1 - F) Blinn-Phong + F Env(r) on the model (the background is the map's): the two layers sum to it
    assert np.allclose((out["mirror"] + out["blinn_phong"])[hit], out["beauty"][hit], rtol=1e-5, atol=1e-6)
    # unit normals on the sphere, and F at the centre (normal incidence) is F0 = ((eta - 1)/(eta + 1))^2
    assert np.allclose(np.linalg.norm(out["normal"][hit], axis=1), 1.0, atol=1e-4)
    assert abs(out["fresnel"][16, 16, 0] - f.f0_from_ior(1.5)) < 1e-3
    assert np.all((out["fresnel"] >= 0) & (out["fresnel"] <= 1))
    assert np.all(out["fresnel"][~hit] == 0)  # nothing where the rays miss
    assert set(glance.render_layers(scene, env, "depth", size=(8, 8), spp=1)) == {"beauty", "depth"}
    with pytest.raises(ValueError, match="nonsense"):
        glance.render_layers(scene, env, ["fresnel", "nonsense"], size=(8, 8))
    with pytest.raises(ValueError, match="gl"):
        glance.render_layers(scene, env, ["fresnel"], size=(8, 8), backend="gl")
    with pytest.raises(ValueError, match="layers"):
        glance.render_layers(scene, env, [1], size=(8, 8))


def test_transparent_background_has_alpha_and_write_image_round_trips():
    img = glance.render(glance.Scene.load("sphere"), glance.Environment.load("default"), size=(32, 24), spp=1,
                        background="transparent")
    assert img.shape == (24, 32, 4) and img[0, 0, 3] == 0 and img[12, 16, 3] == 1
    with tempfile.TemporaryDirectory() as d:
        glance.write_image(os.path.join(d, "x.png"), img)
        glance.write_image(os.path.join(d, "x.pfm"), img[..., :3])
        assert np.array_equal(read_pfm(os.path.join(d, "x.pfm")), img[..., :3])
        with open(os.path.join(d, "x.png"), "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"


# ---- bad inputs raise and never crash ----------------------------------------------------------

SCENE = glance.Scene.load("teapot")
ENV = glance.Environment.load("default")


@pytest.mark.parametrize("call,error,mention", [
    (lambda: glance.render(SCENE, ENV, size=(0, 4)), ValueError, "size"),
    (lambda: glance.render(SCENE, ENV, size=(100000, 100000)), ValueError, "size"),
    (lambda: glance.render(SCENE, ENV, spp=0), ValueError, "spp"),
    (lambda: glance.render(SCENE, ENV, fov=float("nan")), ValueError, "fov"),
    (lambda: glance.render(SCENE, ENV, blend="nonsense"), ValueError, "nonsense"),
    (lambda: glance.render(SCENE, ENV, ior=1.5, material="gold"), ValueError, "only one"),
    (lambda: glance.render(SCENE, ENV, camera_pos=(0, 0, 0), look_at=(0, 0, 0)), ValueError, "camera"),
    (lambda: glance.render(SCENE, ENV, camera_pos=(0, "a", 0)), ValueError, "camera_pos"),
    (lambda: glance.render(SCENE, ENV, colour=1), TypeError, "colour"),
    (lambda: glance.render(SCENE, ENV, backend="vulkan"), ValueError, "backend"),
    (lambda: glance.Scene.load("/nonexistent/model.obj"), OSError, "cannot open"),
    (lambda: glance.Environment.load("/nonexistent/map.hdr"), OSError, "cannot open"),
    (lambda: glance.Environment.load("default", range="medium"), ValueError, "range"),
    (lambda: ENV.lookup(np.zeros((3, 2))), ValueError, "N x 3"),
    (lambda: ENV.lookup(np.array([[np.nan, 0, 1]])), ValueError, "finite"),
    (lambda: glance.write_image("/tmp/x.tiff", np.zeros((2, 2, 3), np.float32)), OSError, "x.tiff"),
    (lambda: glance.write_image("/tmp/x.png", np.zeros((2, 2), np.float32)), ValueError, "H x W"),
    (lambda: glance.write_image("/tmp/x.png", np.zeros((2, 2, 3), np.float32), tonemap="filmic"), ValueError, "filmic"),
    (lambda: f.schlick(0.04), TypeError, "schlick"),
    (lambda: f.conductor(0.5, 0.2), TypeError, "complex"),
    (lambda: f.reflectance("cook-torrance", 0.5, material="gold"), ValueError, "cook-torrance"),
    (lambda: f.reflectance("nonsense", 0.5), ValueError, "nonsense"),
    (lambda: f.reflectance("exact", 0.5, ior=-1), ValueError, "ior"),
    (lambda: f.reflectance("exact", 0.5, ior=0.2, k=-1), ValueError, "k"),
])
def test_bad_inputs_raise(call, error, mention):
    with pytest.raises(error) as e:
        call()
    assert mention in str(e.value)


def test_random_options_raise_or_render_never_crash():
    # The binding's own part (keyword to option text) under random keys, types and values: every
    # call renders or raises ValueError / TypeError; a crash would take the test process with it.
    rng = np.random.default_rng(11)
    keys = ["size", "spp", "fov", "camera_pos", "look_at", "up", "blend", "ior", "f0", "material", "diffuse",
            "specular", "shininess", "shadows", "background", "threads", "backend", "max_side", "max_pixels", "nope"]
    values = [0, 1, -1, 2, 1e308, -1e-308, float("nan"), float("inf"), True, "", "x", "1,2", "1x1", "schlick:2",
              (1,), (8, 8), (0, 0, 1), (1, 2, 3, 4), [0.5, 0.5, 0.5], ("a", 1), None, b"bytes", {"a": 1}, 2**70]
    outcomes = {"rendered": 0, "ValueError": 0, "TypeError": 0}
    for _ in range(300):
        opts = {str(rng.choice(keys)): values[rng.integers(len(values))] for _ in range(rng.integers(1, 4))}
        opts.setdefault("size", (8, 6))
        opts.setdefault("spp", 1)
        try:
            img = glance.render(SCENE, ENV, **opts)
            assert img.ndim == 3 and img.shape[2] in (3, 4)
            outcomes["rendered"] += 1
        except (ValueError, TypeError) as e:
            assert str(e) and "\n" not in str(e)
            outcomes[type(e).__name__] += 1
    assert all(outcomes.values()), outcomes


def test_ctrl_c_interrupts_a_render():
    # A long render in a child Python, SIGINT after 0.5 s: KeyboardInterrupt, promptly, no crash.
    code = ("import glance, os, signal, threading, time\n"
            "s, e = glance.Scene.load('teapot'), glance.Environment.load('default')\n"
            "threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()\n"
            "t = time.monotonic()\n"
            "try:\n"
            "    glance.render(s, e, size=(2000, 2000), spp=256)\n"
            "    print('finished')\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted after %.1f s' % (time.monotonic() - t))\n")
    r = subprocess.run([os.environ.get("PYTHON", "python3"), "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("interrupted"), r.stdout + r.stderr
    assert float(r.stdout.split()[2]) < 10


def test_help_lists_every_option():
    doc = glance.render.__doc__
    for option in ("size", "spp", "fov", "camera_pos", "look_at", "up", "blend", "ior", "f0", "material", "diffuse",
                   "specular", "shininess", "shadows", "background", "threads", "backend"):
        assert option in doc, option


def test_render_keywords_docstring_and_stub_are_the_options_table():
    # The keywords, their defaults and their types come from one table (glance/options/options.h): the
    # docstring is made from it, and the stub that type checkers read must say the same.
    import ast
    rows = {r["key"]: r for r in glance._glance._render_options()}
    assert {"size", "spp", "fov", "ior", "f0", "material", "shadows", "backend", "camera_pos"} <= set(rows)
    doc = glance.render.__doc__
    for key, r in rows.items():
        assert "%s=%s" % (key, r["default"]) in doc, key
    stub = ast.parse(pathlib.Path(os.path.dirname(glance.__file__), "__init__.pyi").read_text())
    render = next(n for n in stub.body if isinstance(n, ast.FunctionDef) and n.name == "render")
    annotations = {a.arg: ast.unparse(a.annotation) for a in render.args.kwonlyargs}
    assert set(annotations) == set(rows)
    expected = {"flag": "bool", "int": "int", "number": "float", "vec3": "Sequence[float]", "size": "Sequence[int]"}
    for key, r in rows.items():
        if r["type"] in expected:
            assert annotations[key] == expected[r["type"]], key
        elif r["choices"]:
            assert annotations[key] == "Literal[%s]" % ", ".join(repr(c) for c in r["choices"]), key
        else:
            assert annotations[key].startswith("str"), key
    # The ranges the table states are the ones render() holds to: each end of spp and ior renders,
    # one step past it raises, naming the keyword.
    scene, env = glance.Scene.load("sphere"), glance.Environment.load("default")
    lo, hi = int(rows["spp"]["min"]), int(rows["spp"]["max"])
    for spp in (lo, hi):
        assert glance.render(scene, env, size=(1, 1), spp=spp).shape == (1, 1, 3)
    for spp in (lo - 1, hi + 1):
        with pytest.raises(ValueError, match="^spp: "):
            glance.render(scene, env, size=(1, 1), spp=spp)
    lo, hi = rows["ior"]["min"], rows["ior"]["max"]
    for ior in (lo, hi):
        assert glance.render(scene, env, size=(2, 2), spp=1, ior=ior).shape == (2, 2, 3)
    for ior in (lo * 0.999, hi * 1.001):
        with pytest.raises(ValueError, match="^ior: "):
            glance.render(scene, env, size=(2, 2), spp=1, ior=ior)


def test_write_image_tone_maps_are_the_tone_map_table():
    # write_image's tonemap takes the names of glance/image/image.h's tone_maps(); the stub's Literal,
    # which type checkers read, must list the same ones, and the module's default be one of them.
    import ast
    names = glance._glance._tone_maps()
    assert {"none", "reinhard", "aces"} <= set(names)
    stub = ast.parse(pathlib.Path(os.path.dirname(glance.__file__), "__init__.pyi").read_text())
    write = next(n for n in stub.body if isinstance(n, ast.FunctionDef) and n.name == "write_image")
    i = [a.arg for a in write.args.args].index("tonemap")
    literal = write.args.args[i].annotation
    assert ast.unparse(literal.value) == "Literal"
    assert sorted(ast.literal_eval(e) for e in literal.slice.elts) == sorted(names)
    default = ast.literal_eval(write.args.defaults[i - (len(write.args.args) - len(write.args.defaults))])
    assert default in names
    assert "tonemap: str = '%s'" % default in glance.write_image.__doc__
    # Each name writes a PNG; another is refused, listing the table's names.
    image = np.full((2, 2, 3), 0.5, np.float32)
    with tempfile.TemporaryDirectory() as d:
        for name in names:
            glance.write_image(os.path.join(d, name + ".png"), image, tonemap=name)
            assert os.path.getsize(os.path.join(d, name + ".png")) > 0
        with pytest.raises(ValueError, match="valid: " + ", ".join(names)):
            glance.write_image(os.path.join(d, "filmic.png"), image, tonemap="filmic")
