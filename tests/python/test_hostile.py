"""Hostile input to the Python module (issue 22, round 3): the module's rules of docs/PYTHON.md.

* any array numpy can make gives the values np.ascontiguousarray of it gives (hypothesis);
* an argument outside its range is a ValueError naming it; nothing else is ever returned but a
  value in the function's range (hypothesis);
* messages are one printable line; a path with a NUL is a ValueError;
* RGBA is premultiplied in and out, and write_image writes the bytes `glance render` writes;
* only regular files are loaded, and Ctrl-C interrupts a load at once;
* write_image never replaces a file a Scene or Environment was loaded from.

GLANCE is the glance program of the same build; PYTHONPATH holds build/python.
"""
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import tracemalloc

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings, strategies as st
from hypothesis.extra import numpy as hnp

import glance
from glance import fresnel as f

GLANCE = os.environ.get("GLANCE", "glance")
PYTHON = os.environ.get("PYTHON", sys.executable)
HERE = os.path.dirname(os.path.abspath(__file__))
DOCS = os.path.join(HERE, "..", "..", "docs", "PYTHON.md")
MODELS = os.path.join(HERE, "..", "..", "examples", "models")

# Derandomised (CI runs are reproducible) and without an example database (nothing is written
# into the source tree). GLANCE_HYPOTHESIS_SCALE=N multiplies every example count and draws them
# at random: the long runs docs/RELIABILITY.md reports.
SCALE = int(os.environ.get("GLANCE_HYPOTHESIS_SCALE", "1"))
DERANDOMIZE = SCALE == 1
FAST = settings(max_examples=30 * SCALE, deadline=None, suppress_health_check=[HealthCheck.too_slow],
                derandomize=DERANDOMIZE, database=None)
ENV = glance.Environment.load("default")

# ---- every function, its arguments' ranges ------------------------------------------------------

MAX_F0 = float(f.f0_from_ior(1000.0))
RANGES = {"cos": (-1.0, 1.0), "eta": (0.001, 1000.0), "k": (0.0, 1000.0), "f0": (0.0, MAX_F0), "unit": (0.0, 1.0)}


def reflectances(r):
    return r if isinstance(r, tuple) else (r,)


# name -> (call, the range of each argument, the range of the result)
FORMS = {
    "dielectric": (f.dielectric, ["cos", "eta"], (0, 1)),
    "dielectric_sp": (f.dielectric_sp, ["cos", "eta"], (0, 1)),
    "refracted_cos": (f.refracted_cos, ["cos", "eta"], (0, 1)),
    "cook_torrance": (f.cook_torrance, ["cos", "eta"], (0, 1)),
    "schlick_dielectric": (f.schlick_dielectric, ["cos", "eta"], (0, 1)),
    "schlick(f0, c)": (lambda f0, c: f.schlick(f0, c), ["f0", "cos"], (0, 1)),
    "schlick(f0, f90, c)": (lambda f0, f90, c: f.schlick(f0, f90, c), ["f0", "unit", "cos"], (0, 1)),
    "conductor": (f.conductor, ["cos", "eta", "k"], (0, 1)),
    "conductor_sp": (f.conductor_sp, ["cos", "eta", "k"], (0, 1)),
    "f82_tint": (f.f82_tint, ["f0", "unit", "cos"], (0, 1)),
    "f0_from_ior": (f.f0_from_ior, ["eta"], (0, MAX_F0 * (1 + 1e-15))),  # eta = 0.001 rounds 1 ulp above
    "ior_from_f0": (f.ior_from_f0, ["f0"], (1, 1000 * (1 + 1e-6))),
    "reflectance exact": (lambda c: f.reflectance("exact", c, ior=1.5), ["cos"], (0, 1)),
    "reflectance schlick:0.8": (lambda c: f.reflectance("schlick:0.8", c, f0=0.04), ["cos"], (0, 1)),
    "reflectance gold": (lambda c: f.reflectance("f82-tint", c, material="gold"), ["cos"], (0, 1)),
}
COMPLEX_FORMS = {"conductor(c, n+ik)": f.conductor, "conductor_sp(c, n+ik)": f.conductor_sp}


def in_range(kind, dtype=np.float64):
    lo, hi = RANGES[kind]
    if dtype == np.float32:  # bounds a float32 can hold, inside the range
        lo, hi = float(np.nextafter(np.float32(lo), np.float32(np.inf))), float(np.float32(hi))
        if np.float32(hi) > RANGES[kind][1]:
            hi = float(np.nextafter(np.float32(hi), np.float32(0)))
        return st.floats(lo, hi, width=32)
    return st.floats(lo, hi)


# ---- views: any array numpy can make ----------------------------------------------------------

def unaligned(a):
    """The same values in a buffer one byte off the element alignment."""
    buf = np.empty(a.nbytes + 1, np.uint8)
    out = np.frombuffer(buf.data, dtype=a.dtype, count=a.size, offset=1).reshape(a.shape)
    out[...] = a
    return out


VIEWS = {
    "as is": lambda a: a,
    "reversed": lambda a: a[::-1] if a.ndim else a,
    "every other": lambda a: a[::2] if a.ndim else a,
    "reversed last axis": lambda a: a[..., ::-1] if a.ndim else a,
    "fortran": np.asfortranarray,
    "transposed": lambda a: a.T,
    "broadcast": lambda a: np.broadcast_to(a, (3,) + a.shape),
    "broadcast inner": lambda a: np.broadcast_to(a[..., None], a.shape + (4,)),
    "0-d": lambda a: np.array(a.reshape(-1)[0]) if a.size else a,
    "empty": lambda a: a[:0] if a.ndim else a,
    "big-endian": lambda a: a.astype(a.dtype.newbyteorder(">")),
    "unaligned": unaligned,
    "of a complex array": lambda a: (a + 1j * a).real,
}


@st.composite
def views(draw, kind, dtype=None):
    dtype = dtype or draw(st.sampled_from([np.float64, np.float32]))
    shape = draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=4))
    a = draw(hnp.arrays(dtype, shape, elements=in_range(kind, dtype)))
    for name in draw(st.lists(st.sampled_from(sorted(VIEWS)), min_size=1, max_size=3)):
        a = VIEWS[name](a)
    return a


def contiguous(a):
    return np.ascontiguousarray(a).reshape(a.shape) if isinstance(a, np.ndarray) else a


def outcome(call, *args):
    try:
        return reflectances(call(*args))
    except ValueError as e:
        return e


def assert_same(got, want):
    if isinstance(want, Exception):
        assert type(got) is type(want) and str(got) == str(want)
        return
    assert not isinstance(got, Exception), got
    for g, w in zip(got, want):
        assert type(g) is type(w)
        g, w = np.asarray(g), np.asarray(w)
        assert g.shape == w.shape and g.dtype == w.dtype
        assert np.array_equal(g, w)


@pytest.mark.parametrize("name", sorted(FORMS))
@FAST
@given(data=st.data())
def test_every_form_reads_any_view_as_its_contiguous_copy(name, data):
    call, kinds, _ = FORMS[name]
    which = data.draw(st.integers(0, len(kinds) - 1))  # one argument a view, the others numbers
    args = [data.draw(views(k)) if i == which else data.draw(in_range(k)) for i, k in enumerate(kinds)]
    assert_same(outcome(call, *args), outcome(call, *map(contiguous, args)))


@pytest.mark.parametrize("name", sorted(FORMS))
@FAST
@given(data=st.data())
def test_every_form_broadcasts_views_against_each_other(name, data):
    call, kinds, _ = FORMS[name]
    dtype = data.draw(st.sampled_from([np.float64, np.float32]))
    args = [data.draw(views(k, dtype)) for k in kinds]
    got, want = outcome(call, *args), outcome(call, *map(contiguous, args))
    assert_same(got, want)
    if not isinstance(want, Exception):
        shape = np.broadcast_shapes(*[np.shape(a) for a in args])
        assert np.asarray(want[0]).shape[:len(shape)] == shape  # a named metal adds R, G, B


@pytest.mark.parametrize("name", sorted(COMPLEX_FORMS))
@FAST
@given(data=st.data())
def test_conductor_with_a_complex_index_reads_any_view(name, data):
    n, k = data.draw(views("eta", np.float64)), data.draw(st.floats(0, 1000))
    z = n + 1j * k
    for view in data.draw(st.lists(st.sampled_from(["as is", "reversed", "every other", "transposed", "broadcast"]),
                                   min_size=1, max_size=2)):
        z = VIEWS[view](z)
    c = data.draw(in_range("cos"))
    assert_same(outcome(COMPLEX_FORMS[name], c, z), outcome(COMPLEX_FORMS[name], c, contiguous(z)))


def test_the_issues_views_of_reflectance():
    c = np.linspace(-1, 1, 201)
    for view in (c[::-1], c[::3], np.asfortranarray(np.outer(c, c[:7]))):
        assert np.array_equal(f.reflectance("exact", view, ior=1.5),
                              f.reflectance("exact", np.ascontiguousarray(view), ior=1.5))
        assert np.array_equal(f.reflectance("conductor", view, material="gold"),
                              f.reflectance("conductor", np.ascontiguousarray(view), material="gold"))


def peak_bytes(call):
    """The largest numpy memory in use during call (numpy reports its buffers to tracemalloc)."""
    tracemalloc.start()
    try:
        result = call()
        return result, tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


def test_a_large_broadcast_neither_crashes_nor_is_copied():
    # The issue's np.broadcast_to(0.5, (50_000_000,)): 8 bytes of input. The result is 400 MB, as
    # numpy's own would be; nothing else of that size is made (no contiguous copy of the input).
    out, peak = peak_bytes(lambda: f.reflectance("exact", np.broadcast_to(0.5, (50_000_000,)), ior=1.5))
    assert out.shape == (50_000_000,) and out[0] == out[-1] == f.dielectric(0.5, 1.5)
    assert peak < out.nbytes + (1 << 20)
    del out
    n = 1_000_000
    for name, (call, kinds, _) in FORMS.items():  # an int broadcast is converted from its one value
        args = [np.broadcast_to(np.array(1, np.int64) if k in ("cos", "eta") else np.array(0.5), (n,)) for k in kinds]
        out, peak = peak_bytes(lambda: reflectances(call(*args)))
        assert peak < sum(o.nbytes for o in out) + (1 << 20), name
        assert all(np.all(o == o[0]) for o in out), name
    dirs = np.broadcast_to(np.array([0.0, 2.0, 0.0]), (n, 3))
    env = ENV
    got, peak = peak_bytes(lambda: env.lookup(dirs))
    assert peak < got.nbytes + (1 << 20)
    assert np.array_equal(got[-1], env.lookup(np.array([[0.0, 1.0, 0.0]]))[0])


@FAST
@given(data=st.data())
def test_lookup_reads_any_view(data):
    env = ENV
    n = data.draw(st.integers(1, 6))
    dirs = data.draw(hnp.arrays(np.float64, (n, 3), elements=st.floats(-1, 1)))
    assume(np.all(np.linalg.norm(dirs, axis=1) > 1e-3))
    for view in data.draw(st.lists(st.sampled_from(["reversed", "fortran", "big-endian", "unaligned",
                                                    "reversed last axis"]), min_size=1, max_size=3)):
        dirs = VIEWS[view](dirs)
    assert np.array_equal(env.lookup(dirs), env.lookup(np.ascontiguousarray(dirs)))


@settings(max_examples=15 * SCALE, deadline=None, derandomize=DERANDOMIZE, database=None)
@given(data=st.data())
def test_write_image_reads_any_view(data):
    h, w = data.draw(st.integers(1, 5)), data.draw(st.integers(1, 5))
    img = data.draw(hnp.arrays(np.float32, (h, w, 4), elements=st.floats(0, 4, width=32)))
    img[..., 3] = np.clip(img[..., 3], 0, 1)
    view = img
    for name in data.draw(st.lists(st.sampled_from(["fortran", "big-endian", "unaligned"]), min_size=1, max_size=2)):
        view = VIEWS[name](view)
    view = data.draw(st.sampled_from([view, np.ascontiguousarray(img[::-1])[::-1], np.ascontiguousarray(img[:, ::-1])[:, ::-1]]))
    with tempfile.TemporaryDirectory() as d:
        for ext in ("exr", "png"):
            glance.write_image(os.path.join(d, "view." + ext), view)
            glance.write_image(os.path.join(d, "copy." + ext), np.ascontiguousarray(view))
            assert pathlib.Path(d, "view." + ext).read_bytes() == pathlib.Path(d, "copy." + ext).read_bytes()


def test_a_broadcast_image_is_written_without_copying_it():
    pixel = np.array([0.25, 0.5, 1.0], np.float64)
    with tempfile.TemporaryDirectory() as d:
        _, peak = peak_bytes(lambda: glance.write_image(os.path.join(d, "b.pfm"), np.broadcast_to(pixel, (512, 1024, 3))))
        assert peak < 1 << 20  # the 12 MB image is the library's; no numpy copy of 12 or 24 MB
        glance.write_image(os.path.join(d, "c.pfm"), np.ascontiguousarray(np.broadcast_to(pixel, (512, 1024, 3))))
        assert pathlib.Path(d, "b.pfm").read_bytes() == pathlib.Path(d, "c.pfm").read_bytes()


def test_render_options_may_be_numpy_values():
    scene, env = glance.Scene.load("sphere"), ENV
    want = glance.render(scene, env, size=(24, 16), spp=1, camera_pos=(0, 1, 4), look_at=(0, 0, 0), ior=1.25)
    pos = np.array([4.0, 1.0, 0.0])[::-1]  # a reversed view
    got = glance.render(scene, env, size=np.array([24, 16]), spp=np.int64(1), camera_pos=pos, look_at=np.zeros(3, np.float32),
                        ior=np.float32(1.25), shadows=np.bool_(False))
    assert np.array_equal(got, want)
    layers = glance.render_layers(scene, env, np.array(["fresnel", "alpha"]), size=(8, 8), spp=1)
    assert set(layers) == {"beauty", "fresnel", "alpha"}


# ---- item 2: out of range is a ValueError; anything returned is in range ----------------------

def outside(kind, v):
    lo, hi = RANGES[kind]
    return not (lo <= v <= hi)


ANY = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(
    [-1.5, -1.0, -1e-300, -0.0, 0.0, 1e-300, 0.001, 0.000999, 1.0, 1.0000001, 0.996008, 0.9961, 1000.0, 1000.1, 280.0])


@pytest.mark.parametrize("name", sorted(FORMS))
@settings(max_examples=60 * SCALE, deadline=None, derandomize=DERANDOMIZE, database=None)
@given(data=st.data())
def test_every_form_raises_or_returns_a_value_in_range(name, data):
    call, kinds, (lo, hi) = FORMS[name]
    dtype = data.draw(st.sampled_from([None, np.float64, np.float32]))
    values = [data.draw(st.one_of(ANY, in_range(k))) for k in kinds]
    with np.errstate(over="ignore"):  # 1e308 as float32 is inf: out of range as well
        args = values if dtype is None else [np.array([v, v], dtype) for v in values]
    effective = values if dtype is None else [float(np.asarray(a)[0]) for a in args]
    bad = [k for k, v in zip(kinds, effective) if outside(k, v)]
    names = {"cos": ["cos_i"], "eta": ["eta"], "k": ["k"], "f0": ["f0"], "unit": ["f90", "tint"]}
    try:
        result = reflectances(call(*args))
    except ValueError as e:
        assert bad, f"{name}{tuple(values)}: refused in range: {e}"
        message = str(e)
        assert any(message.startswith(n + ":") for k in bad for n in names[k]), message
        assert "is outside [" in message
        return
    assert not bad, f"{name}{tuple(values)} returned {result} for {bad} out of range"
    for r in result:
        r = np.asarray(r, np.float64)
        assert np.all((r >= lo) & (r <= hi)), (name, values, r)


@settings(max_examples=80 * SCALE, deadline=None, derandomize=DERANDOMIZE, database=None)
@given(model=st.sampled_from(["exact", "cook-torrance", "schlick", "schlick:0.8", "conductor", "f82-tint", "constant:0.3"]),
       cos=ANY, surface=st.sampled_from(["ior", "f0", "ior+k", "material"]), a=ANY, b=ANY)
def test_reflectance_raises_or_returns_a_reflectance(model, cos, surface, a, b):
    kw = {"ior": dict(ior=a), "f0": dict(f0=a), "ior+k": dict(ior=a, k=b), "material": dict(material="gold")}[surface]
    try:
        r = f.reflectance(model, np.array([cos, 0.5]), **kw)
    except ValueError as e:
        assert re.match(r"^(cos_i|ior|f0|k|fresnel|--\w+|\w[\w-]*):", str(e)) or "model" in str(e), str(e)
        return
    assert -1 <= cos <= 1
    assert np.all((r >= 0) & (r <= 1)), (model, cos, kw, r)


def test_the_issues_out_of_range_values_raise():
    c = np.linspace(0, 1, 5)
    with pytest.raises(ValueError, match=r"^eta: -1.5 is outside \[0.001, 1000\]"):
        f.dielectric(c, -1.5)
    with pytest.raises(ValueError, match=r"^eta: -1 is outside"):
        f.conductor(c, -1, 2)
    with pytest.raises(ValueError, match=r"^eta: nan is outside"):
        f.dielectric(c, np.nan)
    with pytest.raises(ValueError, match=r"^k: -3.4 is outside \[0, 1000\]"):
        f.conductor(c, 0.2 - 3.4j)
    with pytest.raises(ValueError, match=r"^cos_i: 1.5 is outside \[-1, 1\]"):
        f.reflectance("exact", [0.5, 1.5])
    with pytest.raises(ValueError, match=r"^cos_i: nan is outside"):
        f.schlick(0.04, np.float32("nan"))
    with pytest.raises(ValueError, match=r"^f90: 2 is outside \[0, 1\]"):
        f.schlick(0.04, 2.0, c)
    with pytest.raises(ValueError, match=r"^tint: -0.5 is outside"):
        f.f82_tint(0.9, -0.5, c)
    with pytest.raises(ValueError, match=r"^f0: 1 is outside \[0, 0.996008\]"):
        f.ior_from_f0(1.0)
    with pytest.raises(ValueError, match="broadcast"):
        f.dielectric(np.zeros(2), np.ones(3) * 1.5)
    with pytest.raises(TypeError, match="complex"):
        f.dielectric(0.5 + 0j, 1.5)
    assert f.dielectric(np.zeros((0, 3)), 1.5).shape == (0, 3)  # empty: nothing to check, nothing to refuse


# ---- item 3: every message is one printable line ---------------------------------------------

def assert_printable_line(message):
    assert not any(ord(ch) < 0x20 or ord(ch) == 0x7F for ch in message), repr(message)


def test_a_files_control_characters_are_escaped_in_the_exception():
    with tempfile.TemporaryDirectory() as d:
        model = os.path.join(d, "evil.gltf")
        with open(model, "w") as fh:
            fh.write('{"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_\\u001b]0;pwned\\u0007x"], '
                     '"extensionsRequired": ["KHR_\\u001b]0;pwned\\u0007x"]}')
        with pytest.raises(OSError) as e:
            glance.Scene.load(model)
        assert_printable_line(str(e.value))
        assert "]0;pwned" in str(e.value) and "evil.gltf" in str(e.value)


def test_a_paths_control_characters_are_escaped_and_the_message_kept_whole():
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "a\x1b]0;x\x07\nb.obj")
        for call in (lambda: glance.Scene.load(path), lambda: glance.Environment.load(path)):
            with pytest.raises(OSError) as e:
                call()
            assert_printable_line(str(e.value))
            assert "cannot open" in str(e.value) and "\\nb.obj" in str(e.value), str(e.value)


@pytest.mark.parametrize("call", [
    lambda: glance.render(glance.Scene.load("sphere"), ENV, blend="\x1b[31mred\x07"),
    lambda: glance.render(glance.Scene.load("sphere"), ENV, **{"\x1b]0;k": 1}),
    lambda: glance.render_layers(glance.Scene.load("sphere"), ENV, ["\x1b[2J"]),
    lambda: glance.Environment.load("default", range="\x1b[2J"),
    lambda: glance.write_image("/tmp/x.png", np.zeros((1, 1, 3)), tonemap="\x1b[2J"),
    lambda: f.reflectance("\x1b[2Jexact", 0.5),
    lambda: f.reflectance("exact", 0.5, material="\x1b[2J"),
])
def test_messages_from_options_are_printable(call):
    with pytest.raises((ValueError, TypeError)) as e:
        call()
    assert_printable_line(str(e.value))
    assert "\\e" in str(e.value)


# ---- item 4: a NUL in a path ------------------------------------------------------------------

def test_a_path_with_a_nul_is_a_value_error_and_nothing_is_written():
    with tempfile.TemporaryDirectory() as d:
        img = np.zeros((2, 2, 3), np.float32)
        for path in (os.path.join(d, "a.png\0.exr"), os.path.join(d, "a.png\0.exr").encode()):
            with pytest.raises(ValueError, match="null"):
                glance.write_image(path, img)
        assert os.listdir(d) == []
        for call in (lambda: glance.Scene.load("sphere\0.obj"), lambda: glance.Environment.load("default\0.hdr"),
                     lambda: glance.Scene.load(os.path.join(MODELS, "blender-style.gltf\0x"))):
            with pytest.raises(ValueError, match="null"):
                call()
        # A path may be a str, bytes or os.PathLike, as open() takes them.
        glance.write_image(pathlib.Path(d, "p.pfm"), img)
        glance.write_image(os.path.join(d, "q.pfm").encode(), img)
        assert sorted(os.listdir(d)) == ["p.pfm", "q.pfm"]
        assert glance.Scene.load(pathlib.Path(MODELS, "blender-style.gltf")).triangles > 0


# ---- item 5: one alpha convention, premultiplied ---------------------------------------------

def docs_snippet(containing):
    text = pathlib.Path(DOCS).read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    return next(b for b in blocks if containing in b)


def test_the_docs_render_layers_snippet_passes():
    scene, env = glance.Scene.load("teapot"), ENV
    code = docs_snippet("render_layers(")
    namespace = {"glance": glance, "np": np, "scene": scene, "env": env}
    exec(compile(code, "docs/PYTHON.md", "exec"), namespace)
    out = namespace["out"]
    alpha = out["beauty"][..., 3]
    assert ((alpha > 0) & (alpha < 1)).sum() > 20  # silhouette pixels, where straight and premultiplied differ


def test_render_and_render_layers_are_premultiplied():
    scene, env = glance.Scene.load("sphere"), ENV
    opts = dict(size=(48, 40), spp=4, blend="exact", background="transparent")
    img = glance.render(scene, env, **opts)
    out = glance.render_layers(scene, env, ["mirror", "blinn_phong", "alpha"], **opts)
    assert np.array_equal(img, out["beauty"])
    alpha = img[..., 3]
    edge = (alpha > 0) & (alpha < 1)
    assert edge.sum() > 10
    assert np.array_equal(alpha, out["alpha"][..., 0])
    layers = out["mirror"] + out["blinn_phong"]
    assert np.allclose(layers, img[..., :3], rtol=1e-5, atol=1e-6)  # on every pixel, edges included
    assert np.all(img[alpha == 0][:, :3] == 0)
    # Over a colour the beauty is the same layers composited: premultiplied + (1 - alpha) background.
    bg = np.array([0.2, 0.3, 0.4], np.float32)
    solid = glance.render_layers(scene, env, ["mirror", "blinn_phong", "alpha"], **{**opts, "background": "0.2,0.3,0.4"})
    assert np.allclose(solid["mirror"] + solid["blinn_phong"] + (1 - solid["alpha"]) * bg, solid["beauty"], rtol=1e-5, atol=1e-6)


@pytest.mark.parametrize("model,spp,size", [("sphere", 4, (64, 48)), ("teapot", 3, (80, 60)), ("torus", 5, (48, 48))])
@pytest.mark.parametrize("ext", ["png", "exr"])
def test_render_then_write_image_writes_the_bytes_glance_render_writes(model, spp, size, ext):
    img = glance.render(glance.Scene.load(model), ENV, size=size, spp=spp,
                        background="transparent")
    assert ((img[..., 3] > 0) & (img[..., 3] < 1)).any()
    with tempfile.TemporaryDirectory() as d:
        cli = os.path.join(d, "cli." + ext)
        args = ["render", model, "--size", "%dx%d" % size, "--spp", str(spp), "--background", "transparent", "-q", "-o", cli]
        subprocess.run([GLANCE, *args], check=True)
        mine = os.path.join(d, "py." + ext)
        glance.write_image(mine, img, comment="glance " + " ".join(args))  # the comment glance render stores
        assert pathlib.Path(mine).read_bytes() == pathlib.Path(cli).read_bytes()


# ---- item 6: regular files only, and Ctrl-C during a load ------------------------------------

def run_child(code, timeout=120):
    return subprocess.run([PYTHON, "-c", code], capture_output=True, text=True, timeout=timeout)


def test_what_is_not_a_regular_file_is_refused_at_once():
    with tempfile.TemporaryDirectory() as d:
        fifo = os.path.join(d, "model.obj")
        os.mkfifo(fifo)
        # In a child: were the FIFO opened, the load would wait for a writer for good.
        code = ("import glance, time\n"
                "for load in (glance.Scene.load, glance.Environment.load):\n"
                "    for path in (%r, %r, '/dev/null', '-'):\n"
                "        t = time.monotonic()\n"
                "        try:\n"
                "            load(path)\n"
                "        except OSError as e:\n"
                "            print('%%.2f' %% (time.monotonic() - t), e)\n" % (fifo, d))
        r = run_child(code, timeout=60)
        assert r.returncode == 0, r.stderr
        lines = r.stdout.splitlines()
        assert len(lines) == 8, r.stdout
        assert all(float(line.split()[0]) < 0.5 for line in lines)
        for kind in ("a FIFO", "a directory", "a character device", "standard input"):
            assert sum(kind in line for line in lines) == 2, (kind, r.stdout)


def write_big_obj(path, faces):
    with open(path, "wb") as fh:
        fh.write(b"v 0 0 0\nv 1 0 0\nv 0 1 0\n" + b"f 1 2 3\n" * faces)


def write_big_pfm(path, w, h):
    with open(path, "wb") as fh:
        fh.write(b"PF\n%d %d\n-1.0\n" % (w, h))
        fh.write(np.full((h, w, 3), 0.5, "<f4").tobytes())


@pytest.mark.parametrize("kind", ["Scene", "Environment"])
def test_ctrl_c_interrupts_a_load_within_a_second(kind):
    # A load of seconds (a 100 MB OBJ or map) in a child Python, SIGINT 0.2 s into it:
    # KeyboardInterrupt well within a second, the load left to finish on its own, the process
    # still usable and exiting cleanly (it waits at exit for the abandoned load).
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "big.obj" if kind == "Scene" else "big.pfm")
        if kind == "Scene":
            write_big_obj(path, 10_000_000)
        else:
            write_big_pfm(path, 4096, 2048)
        # The time is measured from the signal itself, not from a timer that a loaded machine may
        # start late; the signal comes 50 ms into a load that takes far longer.
        code = ("import glance, os, signal, threading, time\n"
                "sent = []\n"
                "def fire():\n"
                "    sent.append(time.monotonic())\n"
                "    os.kill(os.getpid(), signal.SIGINT)\n"
                "threading.Timer(0.05, fire).start()\n"
                "try:\n"
                "    glance.%s.load(%r)\n"
                "    print('finished, %%d signals sent' %% len(sent))\n"
                "except KeyboardInterrupt:\n"
                "    print('interrupted after %%.2f s' %% (time.monotonic() - sent[0]))\n"
                "print(glance.Scene.load('sphere').spheres, glance.render(glance.Scene.load('sphere'),\n"
                "      glance.Environment.load('default'), size=(8, 8), spp=1).shape)\n" % (kind, path))
        r = run_child(code)
        assert r.returncode == 0, r.stderr
        lines = r.stdout.splitlines()
        assert lines[0].startswith("interrupted"), r.stdout + r.stderr
        assert float(lines[0].split()[2]) < 1.0  # polled every 50 ms: well within a second of the signal
        assert lines[1] == "1 (8, 8, 3)"


def test_an_abandoned_load_is_joined_at_exit_and_a_forked_child_does_not_wait_for_it():
    # The review of issue 22: the abandoned worker must be joined before the library's statics
    # go (the parent waits for it), and a child made by fork() has no such thread to wait for.
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "big.obj")
        write_big_obj(path, 10_000_000)
        code = ("import glance, os, signal, threading, time\n"
                "threading.Timer(0.05, lambda: os.kill(os.getpid(), signal.SIGINT)).start()\n"
                "try:\n"
                "    glance.Scene.load(%r)\n"
                "except KeyboardInterrupt:\n"
                "    pass\n"
                "pid = os.fork()\n"
                "if pid == 0:\n"
                "    t = time.monotonic()\n"
                "    import atexit; atexit._run_exitfuncs()\n"
                "    os._exit(0 if time.monotonic() - t < 0.5 else 3)\n"
                "_, status = os.waitpid(pid, 0)\n"
                "print('child', os.waitstatus_to_exitcode(status))\n" % path)
        r = run_child(code)
        assert r.returncode == 0, r.stderr
        assert r.stdout.strip() == "child 0", r.stdout + r.stderr


# ---- item 7: an output never replaces an input --------------------------------------------------

def test_write_image_refuses_every_file_a_scene_or_environment_was_loaded_from():
    with tempfile.TemporaryDirectory() as d:
        texture = os.path.join(d, "tex.png")
        glance.write_image(texture, np.full((4, 4, 3), 0.5, np.float32))
        mtl = os.path.join(d, "look.mtl")
        pathlib.Path(mtl).write_text("newmtl look\nKd 1 1 1\nmap_Kd tex.png\n")
        model = os.path.join(d, "model.obj")
        pathlib.Path(model).write_text("mtllib look.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                       "usemtl look\nf 1/1 2/2 3/3\n")
        envmap = os.path.join(d, "map.png")
        glance.write_image(envmap, np.full((8, 16, 3), 0.25, np.float32))
        gltf = os.path.join(d, "gltf")
        shutil.copytree(MODELS, gltf)
        assert glance.Scene.load(model).textures[0]["name"] == "tex.png"
        glance.Environment.load(envmap)
        glance.Scene.load(os.path.join(gltf, "blender-style.gltf"))
        os.link(texture, os.path.join(d, "hard.png"))
        os.symlink(mtl, os.path.join(d, "link.png"))
        targets = [texture, mtl, model, envmap, os.path.join(d, "hard.png"), os.path.join(d, "link.png"),
                   os.path.join(gltf, "blender-style.bin"), os.path.join(gltf, "checker.png"),
                   os.path.join(gltf, "blender-style.gltf")]
        before = {t: pathlib.Path(t).read_bytes() for t in targets}
        img = np.zeros((2, 2, 3), np.float32)
        for t in targets:
            with pytest.raises(OSError, match="is the same file as the input") as e:
                glance.write_image(t, img)
            assert_printable_line(str(e.value))
            assert pathlib.Path(t).read_bytes() == before[t], t
        cwd = os.getcwd()
        try:  # relative to another folder, the same file is still refused
            os.chdir(d)
            with pytest.raises(OSError, match="same file"):
                glance.write_image("tex.png", img)
        finally:
            os.chdir(cwd)
        glance.write_image(os.path.join(d, "new.png"), img)  # any other file is written
        assert os.path.exists(os.path.join(d, "new.png"))
