"""glance: Fresnel-modulated environment reflections (after Olano 2010), from Python.

    import glance
    glance.fresnel.dielectric(np.cos(theta), 1.5)        # exact, unpolarised
    env = glance.Environment.load("city.hdr")
    img = glance.render(glance.Scene.load("teapot"), env, size=(400, 300), blend="exact")
    glance.write_image("teapot.png", img)

docs/PYTHON.md has the whole tour. Everything is the C++ library's own code (libglance): the
Fresnel forms of glance/fresnel.h vectorised over numpy arrays, the environment, the scene and
the renderer, with the command line's options, defaults and checks.
"""
from . import _glance
from ._glance import Environment, Scene, render, render_layers, write_image, __version__
from . import fresnel

__all__ = ["Environment", "Scene", "render", "render_layers", "write_image", "fresnel", "__version__"]
