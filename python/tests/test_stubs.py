"""poly4/__init__.pyi is checked against the package: the constants are the extension's CONSTANTS
(declared once, in python/src/poly4_module.cpp), every public class has a stub, and every public
function has a stub with the same parameter names, in the same order, with defaults in the same
places."""
import ast
import inspect
import os

import poly4
from poly4 import _poly4

STUB = os.path.join(os.path.dirname(poly4.__file__), "__init__.pyi")


def _stub():
    with open(STUB) as f:
        tree = ast.parse(f.read())
    constants = {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)
                 and isinstance(n.annotation, ast.Name) and n.annotation.id == "int"}
    functions = {n.name: n for n in tree.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name for n in tree.body if isinstance(n, ast.ClassDef)}
    return constants, functions, classes


def test_constants_are_declared_once_and_stubbed():
    constants, _, _ = _stub()
    assert constants == set(_poly4.CONSTANTS)
    for name, value in _poly4.CONSTANTS.items():
        assert getattr(poly4, name) == value
        assert name in poly4.__all__


def test_every_public_function_has_a_matching_stub():
    _, functions, classes = _stub()
    public = {name for name in poly4.__all__ if callable(getattr(poly4, name)) and not isinstance(getattr(poly4, name), type)}
    assert public == set(functions)
    assert {name for name in poly4.__all__ if isinstance(getattr(poly4, name), type)} == classes
    for name in public:
        f = getattr(poly4, name)
        try:
            params = list(inspect.signature(f).parameters.values())
        except ValueError:  # a pybind11 function re-exported as it is: its stub is checked by name only
            continue
        stub = functions[name].args
        assert [p.name for p in params] == [a.arg for a in stub.args], name
        with_default = [p.name for p in params if p.default is not inspect.Parameter.empty]
        stub_default = [a.arg for a in stub.args[len(stub.args) - len(stub.defaults):]]
        assert with_default == stub_default, name
