"""Click parameter types the commands share: output paths checked before any work, finite numbers.

`OutputPath` runs `prtkit._util.check_writable` when the command line is parsed, so an output that cannot be
written (its folder is a file, read-only, not writable) is refused before a bake or render starts, with the
option's name. `FiniteFloat` refuses NaN and infinities, which click's FloatRange lets through (every
comparison with NaN is false).
"""

from __future__ import annotations

import math
from pathlib import Path

import click

from .._util import check_writable
from ..errors import PrtkitError

__all__ = ["OutputPath", "StoreOrFileOutput", "FiniteFloat", "FINITE", "OUTPUT_FILE", "OUTPUT_DIR"]


class OutputPath(click.Path):
    """A file (or, with `is_dir`, a folder) to write: checked with `check_writable` at parse time.

    Examples
    --------
    >>> OutputPath().convert("/nonexistent-root-dir/x.prt", None, None)   # doctest: +SKIP
    """

    name = "output"

    def __init__(self, is_dir: bool = False):
        super().__init__(dir_okay=is_dir, file_okay=not is_dir, path_type=Path)
        self.is_dir = is_dir

    def convert(self, value, param, ctx):
        path = super().convert(value, param, ctx)
        try:
            check_writable(path, is_dir=self.is_dir)
        except PrtkitError as e:
            self.fail(str(e), param, ctx)
        return path


class StoreOrFileOutput(OutputPath):
    """An output that is a file, or a folder when its name ends in `.zarr` (a chunked `.prt.zarr` store, which
    may already exist: a bake resumes into it); checked with `check_writable` at parse time."""

    def __init__(self):
        super().__init__()
        self.dir_okay = True

    def convert(self, value, param, ctx):
        path = click.Path(path_type=Path).convert(value, param, ctx)
        try:
            check_writable(path, is_dir=path.name.lower().endswith(".zarr"))
        except PrtkitError as e:
            self.fail(str(e), param, ctx)
        return path


class FiniteFloat(click.FloatRange):
    """A float in an optional range that must be finite; `unit` is named in the message.

    Examples
    --------
    >>> FiniteFloat(0.0, 180.0, unit="degrees").convert("nan", None, None)
    Traceback (most recent call last):
    ...
    click.exceptions.BadParameter: expected a finite number of degrees, got 'nan'
    """

    def __init__(self, min=None, max=None, min_open=False, max_open=False, unit: str = ""):
        super().__init__(min, max, min_open=min_open, max_open=max_open)
        self.unit = unit

    def convert(self, value, param, ctx):
        try:
            x = float(value)
        except (TypeError, ValueError):
            x = None
        if x is not None and not math.isfinite(x):
            what = f"a finite number of {self.unit}" if self.unit else "a finite number"
            self.fail(f"expected {what}, got {value!r}", param, ctx)
        return super().convert(value, param, ctx)

    def _describe_range(self) -> str:
        # click writes "x<=None" in the help of a range with no bounds
        if self.min is None and self.max is None:
            return "finite"
        return super()._describe_range()


#: Any finite float (click's `float` accepts "nan" and "inf").
FINITE = FiniteFloat()
#: Shared instances for `-o/--output` options.
OUTPUT_FILE = OutputPath()
OUTPUT_DIR = OutputPath(is_dir=True)
