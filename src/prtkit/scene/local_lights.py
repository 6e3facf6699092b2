"""Local lights as plain data: point, spot and quad lights, and emissive surfaces (docs/scenes.md, "Lights").

A `LocalLight` holds only geometry and an RGB emission, in world units:

- ``point``: radiant intensity I (per steradian, linear RGB) at a position; irradiance E = I cos(theta) / d^2.
- ``spot``: a point light whose intensity falls off with the angle to its axis as pbrt-v4's SpotLight::I,
  I(w) = I smoothstep(cos(outer), cos(inner), cos(angle to the axis)).
- ``quad``: a one-sided parallelogram corner + a e1 + b e2 (a, b in [0, 1]) of radiance L, emitting to the side of
  e1 x e2. It is not geometry (it casts no shadow and is not seen); for a visible light use an emissive object.
- ``emissive``: the front faces of a scene object of radiance L (an OBJ material's ``Ke``, a glTF material's
  ``emissiveFactor`` times ``KHR_materials_emissive_strength``, or the scene file's ``emission``).

Power and intensity: a point light of power P has I = P / (4 pi); a spot, I = P / (2 pi (1 - (cos(inner) +
cos(outer)) / 2)) (pbrt-v4's SpotLight::Phi inverted); an area light, L = P / (pi A) (a Lambertian emitter).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import PrtkitError

__all__ = ["LIGHT_KINDS", "LocalLight", "lights_from_spec", "emissive_light", "scene_lights", "lights_outside"]

LIGHT_KINDS = ("point", "spot", "quad", "emissive")
_KEYS = {"point": {"position"}, "spot": {"position", "direction", "inner_angle", "outer_angle"},
         "quad": {"corner", "edge1", "edge2"}}
_COMMON = {"name", "kind", "color", "intensity", "power", "radiance", "group"}


@dataclass(frozen=True)
class LocalLight:
    """One local light (module docstring).

    Attributes
    ----------
    name : str
    kind : {"point", "spot", "quad", "emissive"}
    color : (3,) float64
        Radiant intensity (point, spot) or radiance (quad, emissive), linear RGB, >= 0.
    position : (3,) float64 or None
        Point and spot lights.
    direction : (3,) float64 or None
        Spot lights: unit axis of the cone.
    inner_angle, outer_angle : float
        Spot lights: half-angles in degrees where the falloff starts and where the light ends.
    triangles : (T, 3, 3) float64 or None
        Area lights: the emitting triangles; each emits to the side its counter-clockwise winding faces.
    group : str
        Lights of one group are baked into one map (default: the light's own name).
    source : str
        Scene object an emissive light belongs to ("" otherwise).

    Examples
    --------
    >>> lamp = LocalLight("lamp", "point", np.ones(3), position=np.zeros(3))
    >>> round(lamp.power(), 4)                # 4 pi I
    12.5664
    """

    name: str
    kind: str
    color: np.ndarray
    position: np.ndarray | None = None
    direction: np.ndarray | None = None
    inner_angle: float = 0.0
    outer_angle: float = 0.0
    triangles: np.ndarray | None = None
    group: str = ""
    source: str = ""

    @property
    def group_name(self) -> str:
        return self.group or self.name

    @property
    def is_area(self) -> bool:
        return self.kind in ("quad", "emissive")

    def areas(self) -> np.ndarray:
        """(T,) float64 areas of an area light's triangles."""
        t = self.triangles
        return 0.5 * np.linalg.norm(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]), axis=1)

    def falloff(self, cos_axis: np.ndarray) -> np.ndarray:
        """Spot falloff smoothstep(cos(outer), cos(inner), cos_axis) (pbrt-v4 SpotLight::I); 1 for points."""
        if self.kind != "spot":
            return np.ones_like(cos_axis)
        lo, hi = np.cos(np.radians(self.outer_angle)), np.cos(np.radians(self.inner_angle))
        if hi - lo <= 1e-12:
            return (cos_axis >= lo).astype(np.float64)
        t = np.clip((cos_axis - lo) / (hi - lo), 0.0, 1.0)
        return t * t * (3.0 - 2.0 * t)

    def power(self) -> float:
        """Emitted power, mean over RGB (module docstring)."""
        c = float(np.mean(self.color))
        if self.kind == "point":
            return float(4 * np.pi * c)
        if self.kind == "spot":
            ci, co = np.cos(np.radians(self.inner_angle)), np.cos(np.radians(self.outer_angle))
            return float(2 * np.pi * (1 - 0.5 * (ci + co)) * c)
        return float(np.pi * self.areas().sum() * c)

    def extent(self) -> np.ndarray:
        """(k, 3) points that bound the light: its position or its triangles' corners."""
        return self.position[None] if self.triangles is None else self.triangles.reshape(-1, 3)

    def describe(self) -> dict:
        """JSON-serialisable summary (stored in light-map files)."""
        d = {"name": self.name, "kind": self.kind, "group": self.group_name,
             "color": [float(x) for x in self.color], "power": float(self.power())}
        if self.position is not None:
            d["position"] = [float(x) for x in self.position]
        if self.kind == "spot":
            d.update(direction=[float(x) for x in self.direction], inner_angle=float(self.inner_angle),
                     outer_angle=float(self.outer_angle))
        if self.triangles is not None:
            d.update(triangles=int(len(self.triangles)), area=float(self.areas().sum()))
        if self.source:
            d["object"] = self.source
        return d


def _vec(spec, key, where, n=3) -> np.ndarray:
    v = spec.get(key)
    try:
        a = np.asarray(v, dtype=np.float64).reshape(n)
    except (TypeError, ValueError):
        raise PrtkitError(f"{where}: `{key}` must be {n} numbers, got {v!r}") from None
    if isinstance(v, bool) or not np.all(np.isfinite(a)):
        raise PrtkitError(f"{where}: `{key}` must be {n} finite numbers, got {v!r}")
    return a


def _number(spec, key, where) -> float:
    v = spec[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v):
        raise PrtkitError(f"{where}: `{key}` must be a finite number, got {v!r}")
    return float(v)


def _emission(spec: dict, where: str, kind: str, area: float | None, cone: tuple | None) -> np.ndarray:
    """RGB intensity or radiance from `color` times one of `intensity`/`radiance` (by kind) or `power`."""
    color = np.ones(3)
    if "color" in spec:
        v = spec["color"]
        color = _vec({"c": [v] * 3 if isinstance(v, (int, float)) and not isinstance(v, bool) else v}, "c",
                     f"{where}: color")
        if color.min() < 0:
            raise PrtkitError(f"{where}: `color` must not be negative, got {spec['color']!r}")
    own = "radiance" if kind in ("quad", "emissive") else "intensity"
    wrong = "intensity" if own == "radiance" else "radiance"
    if wrong in spec:
        raise PrtkitError(f"{where}: a {kind} light takes `{own}` or `power`, not `{wrong}`")
    if own in spec and "power" in spec:
        raise PrtkitError(f"{where}: give `{own}` or `power`, not both")
    if "power" in spec:
        p = _number(spec, "power", where)
        if p < 0:
            raise PrtkitError(f"{where}: negative power {p:g} (a light emits power >= 0)")
        if kind == "point":
            scale = p / (4 * np.pi)
        elif kind == "spot":
            ci, co = np.cos(np.radians(cone[0])), np.cos(np.radians(cone[1]))
            scale = p / (2 * np.pi * (1 - 0.5 * (ci + co)))
        else:
            scale = p / (np.pi * area)
        return color * scale
    if own in spec:
        v = spec[own]
        if isinstance(v, (int, float)) and not isinstance(v, bool):
            v = [v] * 3
        val = _vec({own: v}, own, where)
        if val.min() < 0:
            raise PrtkitError(f"{where}: negative {own} {spec[own]!r} (a light emits power >= 0)")
        return color * val
    return color


def lights_from_spec(entries, where: str) -> list[LocalLight]:
    """Parse a scene file's ``[[lights]]`` tables (docs/scenes.md, "Lights") into `LocalLight` objects.

    Examples
    --------
    >>> spot = lights_from_spec([{"name": "s", "kind": "spot", "position": [0, 2, 0], "direction": [0, -1, 0],
    ...                           "outer_angle": 30, "power": 10}], "scene")[0]
    >>> round(spot.power(), 6)
    10.0
    >>> lights_from_spec([{"kind": "laser"}], "scene")
    Traceback (most recent call last):
    ...
    prtkit.errors.PrtkitError: scene: lights[0]: unknown light kind 'laser' (known: point, spot, quad)
    """
    if not isinstance(entries, list):
        raise PrtkitError(f"{where}: `lights` must be a list of tables ([[lights]] in TOML)")
    out = []
    for i, spec in enumerate(entries):
        at = f"{where}: lights[{i}]"
        if not isinstance(spec, dict):
            raise PrtkitError(f"{at} must be a table")
        kind = spec.get("kind")
        if kind not in _KEYS:
            raise PrtkitError(f"{at}: unknown light kind {kind!r} (known: {', '.join(_KEYS)})")
        name = spec.get("name", f"{kind}{i}")
        if not isinstance(name, str) or not name or "=" in name or "," in name:
            raise PrtkitError(f"{at}: `name` must be a non-empty string without '=' or ',', got {name!r}")
        at = f"{at} ({name!r})"
        unknown = set(spec) - _COMMON - _KEYS[kind]
        if unknown:
            raise PrtkitError(f"{at}: unknown key(s) {', '.join(sorted(unknown))} for a {kind} light (known: "
                              f"{', '.join(sorted(_COMMON | _KEYS[kind]))})")
        group = spec.get("group", "")
        if not isinstance(group, str) or "=" in group or "," in group:
            raise PrtkitError(f"{at}: `group` must be a string without '=' or ',', got {group!r}")
        if kind in ("point", "spot"):
            if "position" not in spec:
                raise PrtkitError(f"{at}: a {kind} light needs `position`")
            pos = _vec(spec, "position", at)
            direction, inner, outer = None, 0.0, 0.0
            if kind == "spot":
                if "direction" not in spec or "outer_angle" not in spec:
                    raise PrtkitError(f"{at}: a spot light needs `direction` and `outer_angle` (degrees)")
                direction = _vec(spec, "direction", at)
                norm = np.linalg.norm(direction)
                if norm == 0:
                    raise PrtkitError(f"{at}: `direction` must not be zero")
                direction = direction / norm
                outer = _number(spec, "outer_angle", at)
                inner = _number(spec, "inner_angle", at) if "inner_angle" in spec else outer
                if not 0 < outer <= 180 or not 0 <= inner <= outer:
                    raise PrtkitError(f"{at}: need 0 <= inner_angle <= outer_angle <= 180 degrees and outer_angle "
                                      f"> 0, got {inner:g} and {outer:g}")
            color = _emission(spec, at, kind, None, (inner, outer))
            out.append(LocalLight(name, kind, color, position=pos, direction=direction, inner_angle=inner,
                                  outer_angle=outer, group=group))
        else:
            for key in ("corner", "edge1", "edge2"):
                if key not in spec:
                    raise PrtkitError(f"{at}: a quad light needs `corner`, `edge1` and `edge2`")
            c, e1, e2 = (_vec(spec, k, at) for k in ("corner", "edge1", "edge2"))
            area = float(np.linalg.norm(np.cross(e1, e2)))
            if area <= 1e-12 * max(1.0, np.dot(e1, e1) + np.dot(e2, e2)):
                raise PrtkitError(f"{at}: `edge1` and `edge2` span no area")
            tris = np.array([[c, c + e1, c + e1 + e2], [c, c + e1 + e2, c + e2]])
            out.append(LocalLight(name, "quad", _emission(spec, at, "quad", area, None), triangles=tris,
                                  group=group))
    names = [o.name for o in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise PrtkitError(f"{where}: light names must be unique, repeated: {', '.join(dup)}")
    return out


def emissive_light(obj, radiance) -> LocalLight:
    """The area light of a scene object's front faces, of RGB radiance `radiance`.

    Examples
    --------
    >>> from prtkit.scene import object_from_arrays
    >>> from prtkit.scene.shapes import plane_mesh
    >>> v, f, _ = plane_mesh((1.0, 1.0), 2)
    >>> round(emissive_light(object_from_arrays("panel", v, f), [1, 1, 1]).power(), 4)   # pi L A
    3.1416
    """
    rad = np.asarray(radiance, dtype=np.float64).reshape(3)
    return LocalLight(obj.name, "emissive", rad, triangles=obj.vertices[obj.faces].astype(np.float64),
                      source=obj.name)


def scene_lights(scene) -> list[LocalLight]:
    """The scene file's lights, then one emissive light per object with a non-zero emission."""
    lights = list(getattr(scene, "lights", []) or [])
    for o in scene.objects:
        e = getattr(o, "emission", None)
        if e is not None and np.any(np.asarray(e) > 0):
            lights.append(emissive_light(o, e))
    names = [light.name for light in lights]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise PrtkitError(f"scene {scene.name!r}: light names must be unique (emissive lights are named after "
                          f"their objects), repeated: {', '.join(dup)}")
    return lights


def lights_outside(scene, lights, margin: float = 0.01) -> list[str]:
    """Warnings for lights not inside the scene's bounding box grown by `margin` of its diagonal."""
    lo, hi = scene.bounds()
    pad = margin * float(np.linalg.norm(hi - lo))
    notes = []
    for light in lights:
        p = light.extent()
        if np.any(p < lo - pad) or np.any(p > hi + pad):
            notes.append(f"light {light.name!r} ({light.kind}) lies outside the scene's bounds "
                         f"[{', '.join(f'{x:.3g}' for x in lo)}] to [{', '.join(f'{x:.3g}' for x in hi)}]")
    return notes
