"""glance: Fresnel-modulated environment reflections (after Olano 2010), from Python.

    import glance
    glance.fresnel.dielectric(np.cos(theta), 1.5)        # exact, unpolarised
    env = glance.Environment.load("city.hdr")
    img = glance.render(glance.Scene.load("teapot"), env, size=(400, 300), blend="exact")
    glance.write_image("teapot.png", img)

docs/PYTHON.md has the whole tour. Everything is the C++ library's own code (libglance): the
Fresnel forms of glance/fresnel/fresnel.h vectorised over numpy arrays, the environment, the scene and
the renderer, with the command line's options, defaults and checks.

The module's rules (docs/PYTHON.md, "Rules"):

* Arrays: any array numpy can make (any strides, broadcast views, Fortran order, 0-d, empty)
  gives the values np.ascontiguousarray of it would; inputs are read where they lie, never
  expanded to the broadcast shape.
* Values: an argument outside the range `glance fresnel` and render check (cos_i in [-1, 1],
  eta in [0.001, 1000], k in [0, 1000], f0 in [0, 0.996008], f90 and tint in [0, 1]; NaN is
  outside every range) raises ValueError naming the argument and the range: a result is always
  a reflectance in [0, 1].
* Alpha: RGBA colour is premultiplied (weighted by coverage), in render, render_layers and
  write_image, as in the EXR.
* Files: Scene.load and Environment.load read regular files only (a FIFO, device, socket,
  folder or '-' is refused at once); loads and renders run on a worker thread, so Ctrl-C raises
  KeyboardInterrupt at once. A path with a NUL is a ValueError, as for open(). write_image
  refuses a path that is the same file as one this process loaded a Scene or Environment from.
  Messages are one line, control characters shown escaped, as the program prints them.
"""
import atexit as _atexit

from . import _glance
from ._glance import Environment, Scene, render, render_layers, write_image, __version__
from . import fresnel

# A load that Ctrl-C left behind finishes on its worker thread; the process waits for it at exit
# so that it is not cut off while the library's static objects are destroyed.
_atexit.register(_glance._wait_for_loads)

__all__ = ["Environment", "Scene", "render", "render_layers", "write_image", "fresnel", "__version__"]
