"""The examples in the ldprt docstrings run and give what they show."""

import doctest
import importlib

import numpy as np
import pytest


@pytest.mark.parametrize("name", ["frames", "zhfit", "lobes", "bfgs", "model", "fit", "evaluate", "skinning"])
def test_docstring_examples(name):
    mod = importlib.import_module(f"prtkit.ldprt.{name}")
    res = doctest.testmod(mod, extraglobs={"np": np}, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert res.failed == 0
