"""The examples in the volume docstrings run and print what they say."""

import doctest
import importlib

import numpy as np
import pytest

MODULES = ["prtkit.volume.samples", "prtkit.volume.octahedral", "prtkit.volume.grid", "prtkit.volume.tetra",
           "prtkit.volume.leaks", "prtkit.volume.interpolate", "prtkit.volume.gradients", "prtkit.volume.midrange",
           "prtkit.volume.quantize", "prtkit.volume.volume", "prtkit.bake.exitance"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    res = doctest.testmod(importlib.import_module(name), extraglobs={"np": np},
                          optionflags=doctest.NORMALIZE_WHITESPACE)
    assert res.attempted > 0 and res.failed == 0
