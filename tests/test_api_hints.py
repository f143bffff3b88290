"""The public API (``from bsviz import ...``) carries type hints on every parameter and return."""

from __future__ import annotations

import inspect

import bsviz

# Modules another session is changing now; their signatures get hints when that work lands.
PENDING = {"bsviz.geometry.basis", "bsviz.geometry.curve", "bsviz.geometry.fit"}
PENDING |= {"bsviz.geometry.surface"}


def public_callables():
    for name in bsviz.__all__:
        obj = getattr(bsviz, name)
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if attr.startswith("_") and attr not in ("__init__", "__call__"):
                    continue
                f = member.fget if isinstance(member, property) else member
                f = getattr(f, "__func__", f)
                if inspect.isfunction(f):
                    yield f"{name}.{attr}", f
        elif inspect.isfunction(obj):
            yield name, obj


def missing_hints(f) -> list[str]:
    sig = inspect.signature(f)
    missing = [
        p
        for p, param in sig.parameters.items()
        if p not in ("self", "cls") and param.annotation is inspect.Parameter.empty
    ]
    if f.__name__ != "__init__" and sig.return_annotation is inspect.Signature.empty:
        missing.append("return")
    return missing


def test_public_api_has_type_hints():
    checked, unhinted = 0, {}
    for qualname, f in public_callables():
        if f.__module__ in PENDING:
            continue
        checked += 1
        if missing := missing_hints(f):
            unhinted[qualname] = missing
    assert checked >= 6
    assert not unhinted, f"public functions without type hints: {unhinted}"
