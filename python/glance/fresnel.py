"""Every Fresnel form of glance/fresnel/fresnel.h, vectorised over numpy arrays.

Names and argument order are fresnel.h's. cos_i is N.V (negative: arrival from the other side,
eta inverted, as pbrt-v4's FrDielectric); eta is n2/n1. Arguments broadcast against each other;
float32 arrays give float32 results, anything else float64. s is E perpendicular to the plane of
incidence (the note's "parallel to the surface"; pbrt's r_perp), p is E in it (pbrt's r_parl,
zero at Brewster's angle).

Every argument is any array numpy can make (any strides, broadcast views, any order, 0-d,
empty), read where it lies. Each must lie in its range, the registry's as `glance fresnel`
checks it: cos_i in [-1, 1], eta in [0.001, 1000], k in [0, 1000], f0 in [0, 0.996008] (F0 of
eta = 1000), f90 and tint in [0, 1]; NaN lies in none. Outside, ValueError names the argument
and the range ("eta: -1.5 is outside [0.001, 1000]"). Over the ranges every reflectance is in
[0, 1], refracted_cos in [0, 1], f0_from_ior in [0, 0.996008] and ior_from_f0 in [1, 1000].
"""
from types import MappingProxyType as _Proxy

import numpy as _np

from ._glance import fresnel as _f

def _is_f32(args):
    """float32 out when every array (or numpy scalar) given is float32, as numpy promotes."""
    arrays = [a for a in args if isinstance(a, (_np.ndarray, _np.generic))]
    return bool(arrays) and all(a.dtype == _np.float32 for a in arrays)


def _form(name):
    f64, f32 = getattr(_f, name), getattr(_f, name + "_f32")

    def form(*args, **kwargs):
        return (f32 if _is_f32(list(args) + list(kwargs.values())) else f64)(*args, **kwargs)

    form.__name__ = name.lstrip("_")
    lines = [line for line in (f64.__doc__ or "").split("\n") if line.strip()]
    form.__doc__ = lines[-1].strip() if len(lines) > 1 else None
    return form


dielectric = _form("dielectric")
refracted_cos = _form("refracted_cos")
cook_torrance = _form("cook_torrance")
schlick_dielectric = _form("schlick_dielectric")
f0_from_ior = _form("f0_from_ior")
ior_from_f0 = _form("ior_from_f0")
f82_tint = _form("f82_tint")
reflectance = _f.reflectance
_dielectric_s, _dielectric_p = _form("_dielectric_s"), _form("_dielectric_p")
_schlick2, _schlick3 = _form("_schlick2"), _form("_schlick3")
_conductor, _conductor_s, _conductor_p = _form("_conductor"), _form("_conductor_s"), _form("_conductor_p")


def dielectric_sp(cos_i, eta):
    """dielectric_sp(cos_i, eta) -> (s, p): the exact reflectances of the two polarisations.

    cos_i in [-1, 1], eta in [0.001, 1000], else ValueError.
    """
    return _dielectric_s(cos_i, eta), _dielectric_p(cos_i, eta)


def schlick(*args):
    """schlick(f0, cos_i) or schlick(f0, f90, cos_i): F0 + (F90 - F0)(1 - cos)^5 (F90 = 1 in the first form).

    The note prints F0 + F90 (1 - c)^5; this is the form that reaches F90 at grazing incidence.
    f0 in [0, 0.996008], f90 in [0, 1], cos_i in [-1, 1], else ValueError.
    """
    if len(args) == 2:
        return _schlick2(*args)
    if len(args) == 3:
        return _schlick3(*args)
    raise TypeError("schlick() takes (f0, cos_i) or (f0, f90, cos_i)")


def _eta_k(eta, k):
    if k is None:
        z = _np.asarray(eta)
        if not _np.iscomplexobj(z):
            raise TypeError("conductor: give k, or eta as a complex index n + ik")
        return z.real, z.imag
    return eta, k


def conductor(cos_i, eta, k=None):
    """conductor(cos_i, eta, k) or conductor(cos_i, n + 1j*k): unpolarised reflectance of a conductor (complex index).

    cos_i in [-1, 1], eta (n) in [0.001, 1000], k in [0, 1000], else ValueError.
    """
    e, kk = _eta_k(eta, k)
    return _conductor(cos_i, e, kk)


def conductor_sp(cos_i, eta, k=None):
    """conductor_sp(cos_i, eta, k) -> (s, p): the conductor's reflectance of each polarisation.

    cos_i in [-1, 1], eta (n) in [0.001, 1000], k in [0, 1000], else ValueError.
    """
    e, kk = _eta_k(eta, k)
    return _conductor_s(cos_i, e, kk), _conductor_p(cos_i, e, kk)


def _frozen(v):
    if isinstance(v, _np.ndarray):
        v = v.copy()
        v.flags.writeable = False
    return v


def _material(m):
    return _Proxy({k: _frozen(v) for k, v in m.items()})


#: The named materials (glance --help lists them), read-only: name -> {conductor, ior, eta, k, source}.
#: Dielectrics have ior; conductors eta and k at 650, 550 and 450 nm (R, G, B).
materials = _Proxy({m["name"]: _material(m) for m in _f._materials})

__all__ = ["dielectric_sp", "dielectric", "refracted_cos", "cook_torrance", "schlick", "schlick_dielectric",
           "conductor", "conductor_sp", "f0_from_ior", "ior_from_f0", "f82_tint", "reflectance", "materials"]
