"""The one shape every sample file shares: .prt, .prtc, .prtm, .prtmc, .prtl, .prtlc and .ldprt
(docs/formats.md).

Each is the npz container of `prtkit.io.npzfile` with a JSON header laid out the same way,

    {"format": "prtkit.<kind>", "version": V, <extra integers, e.g. order_out>, <extra JSON values, e.g. lights>,
     "order": ..., "sample_kind": ..., "albedo_applied": ..., "texel_resolution": ..., "metadata": {...},
     <extras, e.g. skin>}

and arrays in a fixed order: the format's own (transfer, or means and basis, ...) then the shared geometry of
`prtkit.io.samples.GEOMETRY_ARRAYS`. A `SampleContainer` describes one format (its name, version, arrays and their
file dtypes, required arrays, extra header entries); its `save` and `load` do the rest, so the formats differ
only in that description and their dataclass's `validate`.

Examples
--------
>>> from prtkit.io.prtfile import PRT_FILE
>>> PRT_FILE.suffix, PRT_FILE.names[:3]
('.prt', ('transfer', 'bounces', 'positions'))
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import PrtkitError
from .npzfile import read_npz, write_npz
from .samples import GEOMETRY_ARRAYS, SampleGeometry, shared_header

__all__ = ["SampleContainer"]


@dataclass(frozen=True)
class SampleContainer:
    """One sample file format in the shared container (module docstring).

    Attributes
    ----------
    format : str
        Header `format`, "prtkit.<kind>"; the suffix in messages is ".<kind>".
    version : int
        The only version written and read.
    arrays : dict of name -> numpy dtype or None
        The format's own arrays in file order and the dtype each is written as (None: kept as given, for arrays
        whose dtype carries meaning, such as int16 or float32 weights).
    required : tuple of str
        Arrays a file must hold.
    header_ints : tuple of str
        Integer attributes of the data written into the header after `version` (e.g. "order_out").
    header_values : tuple of str
        Attributes of the data written as they are (JSON values, checked by the data's `validate`) after the
        header integers (e.g. a light map's "lights").
    geometry : bool
        Whether the shared geometry arrays (GEOMETRY_ARRAYS) follow the format's own.
    """

    format: str
    version: int
    arrays: dict = field(default_factory=dict)
    required: tuple = ()
    header_ints: tuple = ()
    header_values: tuple = ()
    geometry: bool = True

    @property
    def suffix(self) -> str:
        return "." + self.format.split(".")[-1]

    @property
    def names(self) -> tuple:
        """All arrays the format may hold, in file order."""
        return tuple(self.arrays) + (tuple(GEOMETRY_ARRAYS) if self.geometry else ())

    def save(self, path, data, extra_header: dict | None = None, extra_arrays: dict | None = None) -> Path:
        """Validate `data` and write it to `path` atomically (arrays are streamed into the archive: a
        memory-mapped array of the file dtype is not copied whole).

        Parameters
        ----------
        path : path-like
        data : a dataclass with `validate()`, the shared header attributes and this format's arrays
        extra_header, extra_arrays : dict, optional
            Appended after the header entries and the arrays (e.g. an .ldprt's skin).
        """
        data.validate()
        header = {"format": self.format, "version": self.version,
                  **{name: int(getattr(data, name)) for name in self.header_ints},
                  **{name: getattr(data, name) for name in self.header_values}, **shared_header(data),
                  **(extra_header or {})}
        arrays = {name: np.asarray(a) if dt is None else np.asarray(a, dtype=dt)
                  for name, dt in self.arrays.items() if (a := getattr(data, name)) is not None}
        if self.geometry:
            arrays.update(data.geometry_arrays())
        arrays.update(extra_arrays or {})
        return write_npz(path, header, arrays)

    def read(self, path) -> tuple[dict, dict]:
        """(header, fields): the checked header and the keyword arguments of the data's constructor (the shared
        header fields, the header integers and values, and every array present); PrtkitError naming the file on a
        problem (a header value is passed on as read: the data's `validate` checks it)."""
        header, arrays = read_npz(path, self.format, self.version, self.names)
        missing = [name for name in self.required if name not in arrays]
        if missing:
            raise PrtkitError(f"{path}: {self.suffix} file lacks the array(s) {', '.join(missing)}")
        fields = SampleGeometry.fields_from_header(header, path, self.suffix)
        for name in self.header_ints:
            value = header.get(name)
            if isinstance(value, bool) or not isinstance(value, int):
                raise PrtkitError(f"{path}: {self.suffix} header: {name} must be an integer, got {value!r}")
            fields[name] = value
        fields.update({name: header.get(name) for name in self.header_values})
        fields.update({name: arrays.get(name) for name in self.names})
        return header, fields

    def load(self, path, cls):
        """Read `path` into `cls(**fields)` and validate it, naming the file in any error."""
        _, fields = self.read(path)
        return cls(**fields).validate(str(path))
