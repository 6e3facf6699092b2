"""`BakeSettings`: everything that decides what a bake computes, in one validated, immutable object.

`bake`, `bake_points`, the CLI (`prtkit bake`, `prtkit demo`) and the `.prt` metadata all use it, so a setting is
named, checked and documented in one place (docs/baking.md, "Settings").
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, fields, replace

import numpy as np

from ..errors import PrtkitError

__all__ = ["BakeSettings", "MODES", "SHADING_NORMALS", "MAX_BAKE_ORDER", "MAX_RAYS", "MAX_BOUNCES", "MAX_TEXELS",
           "default_bounce_rays"]

MODES = ("unshadowed", "shadowed", "interreflected")
#: How a bounce hit is shaded: by the interpolated vertex normals (what renderers do) or by the face normal.
SHADING_NORMALS = ("smooth", "face")
MAX_BAKE_ORDER = 16
MAX_RAYS = 1 << 20
MAX_TEXELS = 8192
#: Safety cap on bounces in tolerance mode.
MAX_BOUNCES = 64


def default_bounce_rays(rays: int) -> int:
    """Rays per sample of the bounce passes when not given: rays // 4 (at least 1).

    Bounced light is low frequency and a few times dimmer than the direct light (talk, "Sampling Issues:
    Transport"); benchmarks/bake_bench.py measures what this costs in error.

    Examples
    --------
    >>> default_bounce_rays(1024), default_bounce_rays(2)
    (256, 1)
    """
    return max(1, rays // 4)


def _int(value, name, lo, hi):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise PrtkitError(f"{name} must be an integer, got {value!r}")
    if not lo <= value <= hi:
        raise PrtkitError(f"{name} must be between {lo} and {hi}, got {value}")
    return int(value)


def _real(value) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(value, (bool, np.bool_)) \
        and bool(np.isfinite(value))


@dataclass(frozen=True)
class BakeSettings:
    """The settings of a bake (defaults: the README's bake, order 6, 1024 rays, 2 bounces).

    Attributes
    ----------
    order : int
        SH order (bands), 1..16; transfer has order**2 coefficients.
    rays : int
        Directions per sample of the direct pass (stratified, cosine-weighted).
    mode : {"unshadowed", "shadowed", "interreflected"}
    bounces : int
        Interreflection bounces after the direct light (mode "interreflected").
    tolerance : float or None
        Instead of a fixed count: bounce until a bounce adds less than `tolerance` times the direct light's
        mean DC term (at most MAX_BOUNCES). Interreflected mode only.
    seed : int
        Seed of the direction pattern and the per-sample twists; same seed, same result.
    albedo_apart : bool
        Keep the sample's own albedo out of the transfer (exit radiance = albedo * (light . transfer)); bounce
        light still includes the albedo of the surfaces it came from.
    bounce_rays : int or None
        Rays per sample of the bounce passes (a prefix of the same pattern, at most `rays`); None: rays // 4.
    bounce_order : int or None
        SH order of the bounce passes (at most `order`); None: `order`.
    tmin, tmax : float or None
        Hit distance range (world units): only surfaces between tmin and tmax shadow and bounce light.
    direct : {"shadowed", "unshadowed"}
        Direct light the bounces of an interreflected bake start from ("unshadowed": D3DX's option).
    texels : (W, H) or None
        Bake the receivers' UV layout at W x H texels instead of their vertices (`bake` only): their light-map
        UVs (glTF TEXCOORD_1) where all have them, else their texture UVs.
    texel_density : float or None
        Instead of `texels`: texels per scene unit (per metre in glTF); receivers without TEXCOORD_1 get
        light-map UVs from xatlas (prtkit.scene.lightmap_uv) and the layout's size follows.
    atlas : {"scene", "object"}
        With `texel_density`: one light-map atlas for the scene, or one per object side by side.
    atlas_padding : int
        With `texel_density`: texels between charts.
    stitch_seams : bool
        Texel bakes: least-squares stitch of smooth chart seams so bilinear lookups agree across them
        (prtkit.bake.seams); the seam discontinuity is reported either way.
    cache_spacing : float or None
        Spacing (world units) of the surface cache that carries bounce light (docs/baking.md, "Surface
        cache"): every triangle longer than this gets a barycentric sub-grid of cache points. None: 1/64 of
        the scene's bounding-box diagonal. `float("inf")`: vertices only (the bounce light of a triangle is then
        interpolated from its three corners, as before the cache).
    shading_normals : {"smooth", "face"}
        Normal that shades a bounce hit: interpolated vertex normals (renderers' default, e.g. Mitsuba's mesh
        plugins) or the triangle's face normal (Mitsuba's `face_normals=true`).
    max_edge : float or None
        Vertex bakes: subdivide every receiver until no edge is longer than this (world units;
        `prtkit.scene.subdivide`), so that shadows and bounce light inside large triangles get samples.
    subsurface : prtkit.bake.subsurface.SubsurfaceSettings or None
        Translucent receivers (docs/subsurface.md); objects with a scene-file `subsurface` key are translucent
        anyway.
    fix_folds : bool
        Vertex bakes: give vertices enclosed by their own surface (folds of scanned meshes: > 90% of rays hit
        back faces) the transfer of their nearest visible neighbours (`prtkit.bake.folds`); always counted in
        the repairs.
    threads : int or None
        Worker threads (default: every core). Does not change the result.
    hit_budget : float or None
        Bytes of ray hits kept for the bounces (default: a quarter of the RAM); beyond it rays are cast again.
        Does not change the result.
    order_out : int or None
        Matrix bakes (prtkit.bake.matrix): SH order of the incident radiance (the matrix maps order `order` light
        to order `order_out` radiance); None: `order`.

    Examples
    --------
    >>> s = BakeSettings(order=3, rays=64)
    >>> s.effective_bounce_rays, s.effective_bounce_order
    (16, 3)
    >>> BakeSettings(order=0)
    Traceback (most recent call last):
    ...
    prtkit.errors.PrtkitError: order must be between 1 and 16, got 0
    """

    order: int = 6
    rays: int = 1024
    mode: str = "interreflected"
    bounces: int = 2
    tolerance: float | None = None
    seed: int = 0
    albedo_apart: bool = False
    bounce_rays: int | None = None
    bounce_order: int | None = None
    tmin: float | None = None
    tmax: float | None = None
    direct: str = "shadowed"
    texels: tuple | None = None
    texel_density: float | None = None
    atlas: str = "scene"
    atlas_padding: int = 2
    stitch_seams: bool = False
    cache_spacing: float | None = None
    shading_normals: str = "smooth"
    max_edge: float | None = None
    fix_folds: bool = True
    subsurface: object = None
    threads: int | None = None
    hit_budget: float | None = None
    order_out: int | None = None

    def __post_init__(self):
        order = _int(self.order, "order", 1, MAX_BAKE_ORDER)
        rays = _int(self.rays, "rays", 1, MAX_RAYS)
        object.__setattr__(self, "order", order)
        object.__setattr__(self, "rays", rays)
        if self.mode not in MODES:
            raise PrtkitError(f"mode must be one of {', '.join(MODES)}, got {self.mode!r}")
        object.__setattr__(self, "bounces", _int(self.bounces, "bounces", 0, MAX_BOUNCES))
        if self.tolerance is not None:
            if not (_real(self.tolerance) and 0 < self.tolerance < 1):
                raise PrtkitError(f"tolerance must be a number in (0, 1), got {self.tolerance!r}")
            if self.mode != "interreflected":
                raise PrtkitError(f"tolerance applies to mode interreflected only (mode is {self.mode})")
        object.__setattr__(self, "seed", _int(self.seed, "seed", 0, 2 ** 32 - 1))
        if not isinstance(self.albedo_apart, (bool, np.bool_)):
            raise PrtkitError(f"albedo_apart must be true or false, got {self.albedo_apart!r}")
        if self.bounce_rays is not None:
            object.__setattr__(self, "bounce_rays", _int(self.bounce_rays, "bounce_rays", 1, rays))
        if self.bounce_order is not None:
            object.__setattr__(self, "bounce_order", _int(self.bounce_order, "bounce_order", 1, order))
        for name in ("tmin", "tmax"):
            val = getattr(self, name)
            if val is not None and not (_real(val) and val >= 0):
                raise PrtkitError(f"{name} must be a distance >= 0, got {val!r}")
        if self.tmin is not None and self.tmax is not None and self.tmax <= self.tmin:
            raise PrtkitError(f"tmax ({self.tmax}) must be larger than tmin ({self.tmin})")
        if self.direct not in ("shadowed", "unshadowed"):
            raise PrtkitError(f"direct must be shadowed or unshadowed, got {self.direct!r}")
        if self.texels is not None:
            try:
                w, h = (int(self.texels[0]), int(self.texels[1]))
                if len(self.texels) != 2:
                    raise ValueError
            except (TypeError, ValueError, IndexError):
                raise PrtkitError(f"texels must be (W, H), got {self.texels!r}") from None
            if not (1 <= w <= MAX_TEXELS and 1 <= h <= MAX_TEXELS):
                raise PrtkitError(f"texels: W and H must be in 1..{MAX_TEXELS}, got {w}x{h}")
            object.__setattr__(self, "texels", (w, h))
        if self.texel_density is not None:
            if not (_real(self.texel_density) and self.texel_density > 0):
                raise PrtkitError(f"texel_density must be texels per unit > 0, got {self.texel_density!r}")
            if self.texels is not None:
                raise PrtkitError("give texels (a fixed W x H layout) or texel_density (light-map UVs), not both")
            object.__setattr__(self, "texel_density", float(self.texel_density))
        if self.atlas not in ("scene", "object"):
            raise PrtkitError(f"atlas must be scene or object, got {self.atlas!r}")
        object.__setattr__(self, "atlas_padding", _int(self.atlas_padding, "atlas_padding", 0, 64))
        if not isinstance(self.stitch_seams, (bool, np.bool_)):
            raise PrtkitError(f"stitch_seams must be true or false, got {self.stitch_seams!r}")
        cs = self.cache_spacing
        if cs is not None and not (isinstance(cs, (int, float, np.integer, np.floating))
                                   and not isinstance(cs, (bool, np.bool_)) and cs > 0 and not np.isnan(cs)):
            raise PrtkitError(f"cache_spacing must be a distance > 0 (or inf), got {cs!r}")
        if self.shading_normals not in SHADING_NORMALS:
            raise PrtkitError(f"shading_normals must be one of {', '.join(SHADING_NORMALS)}, "
                              f"got {self.shading_normals!r}")
        if self.max_edge is not None and not (_real(self.max_edge) and self.max_edge > 0):
            raise PrtkitError(f"max_edge must be a length > 0, got {self.max_edge!r}")
        if not isinstance(self.fix_folds, (bool, np.bool_)):
            raise PrtkitError(f"fix_folds must be true or false, got {self.fix_folds!r}")
        if self.threads is not None:
            object.__setattr__(self, "threads", _int(self.threads, "threads", 1, 4096))
        if self.hit_budget is not None and not (_real(self.hit_budget) and self.hit_budget >= 0):
            raise PrtkitError(f"hit_budget must be a number of bytes >= 0, got {self.hit_budget!r}")
        if self.order_out is not None:
            object.__setattr__(self, "order_out", _int(self.order_out, "order_out", 1, MAX_BAKE_ORDER))

    @classmethod
    def from_kwargs(cls, settings: "BakeSettings | None" = None, **kwargs) -> "BakeSettings":
        """`settings` (or the defaults) with the given fields replaced; unknown names are an error."""
        known = {f.name for f in fields(cls)}
        unknown = sorted(set(kwargs) - known)
        if unknown:
            raise PrtkitError(f"unknown bake setting(s): {', '.join(unknown)} (known: {', '.join(sorted(known))})")
        if settings is None:
            return cls(**kwargs)
        if not isinstance(settings, cls):
            raise PrtkitError(f"settings must be a BakeSettings, got {type(settings).__name__}")
        return replace(settings, **kwargs) if kwargs else settings

    @property
    def interreflected(self) -> bool:
        """Whether bounce passes run."""
        return self.mode == "interreflected" and (self.bounces > 0 or self.tolerance is not None)

    @property
    def max_bounces(self) -> int:
        """The most bounce passes this bake may run."""
        if not self.interreflected:
            return 0
        return MAX_BOUNCES if self.tolerance is not None else self.bounces

    @property
    def is_texel_bake(self) -> bool:
        """Whether the output samples are texels (a fixed layout or a texel density)."""
        return self.texels is not None or self.texel_density is not None

    @property
    def shadowed(self) -> bool:
        """Whether the direct pass casts rays for visibility."""
        return self.mode == "shadowed" or (self.mode == "interreflected" and self.direct == "shadowed")

    @property
    def effective_bounce_rays(self) -> int:
        return default_bounce_rays(self.rays) if self.bounce_rays is None else self.bounce_rays

    @property
    def effective_bounce_order(self) -> int:
        return self.order if self.bounce_order is None else self.bounce_order

    def metadata(self) -> dict:
        """The settings that decide the result, JSON-serialisable (threads and hit_budget do not)."""
        sub = self.subsurface
        d = asdict(replace(self, subsurface=None))
        del d["threads"], d["hit_budget"]
        if d["order_out"] is None:  # vector bakes: the .prt metadata stays as it was
            del d["order_out"]
        d["subsurface"] = None if sub is None else repr(sub)
        if d["texels"] is not None:
            d["texels"] = list(d["texels"])
        if d["cache_spacing"] is not None:
            d["cache_spacing"] = float(d["cache_spacing"])
        return d
