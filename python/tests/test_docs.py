"""The examples in the docstrings run, and every public function has a docstring."""

import doctest
import inspect

import pytest

import resultant_toolkit
from resultant_toolkit import gyrostat, sweep

MODULES = [resultant_toolkit, gyrostat, sweep]


@pytest.mark.parametrize("mod", MODULES, ids=lambda m: m.__name__)
def test_docstring_examples(mod):
    failed, tried = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
    assert failed == 0
    assert tried > 0


@pytest.mark.parametrize("mod", MODULES, ids=lambda m: m.__name__)
def test_every_public_function_is_documented(mod):
    for name in mod.__all__:
        obj = getattr(mod, name)
        if callable(obj):
            assert inspect.getdoc(obj), f"{mod.__name__}.{name} has no docstring"
