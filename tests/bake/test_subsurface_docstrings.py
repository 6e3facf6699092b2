"""The examples in the subsurface docstrings run and print what they say."""

import doctest
import importlib

import numpy as np
import pytest

MODULES = ["dipole", "materials", "octree", "diffusion", "surface"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    mod = importlib.import_module(f"prtkit.bake.subsurface.{name}")
    res = doctest.testmod(mod, extraglobs={"np": np}, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert res.attempted > 0 and res.failed == 0
