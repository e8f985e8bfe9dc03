"""What the child sends back, decoded into the structure the submission returned.

The child (:mod:`diskplan.grade.child`) encodes a returned path faithfully (numbers,
lists, tuples, numpy arrays and scalars, and anything else as its type's name and repr);
:func:`decode` rebuilds it here, in the grader, so that :func:`diskplan.check_path` judges
the very structure the submission returned, without the submission's code in this process.
"""

from __future__ import annotations

from typing import Any

import numpy as np

__all__ = ["Opaque", "decode"]


class Opaque:
    """Stands for a value the child could only describe: its class is named like the
    original's type (so messages say "a Foo"), its repr is the original's."""

    def __init__(self, text: str):
        self._text = text

    def __repr__(self) -> str:
        return self._text


_CLASSES: dict[str, type] = {}


def _opaque(type_name: str, text: str) -> Opaque:
    cls = _CLASSES.get(type_name)
    if cls is None:
        module, _, name = type_name.rpartition(".")
        cls = type(name or "object", (Opaque,), {"__module__": module or "submission"})
        _CLASSES[type_name] = cls
    return cls(text)


def decode(data: Any) -> tuple[Any, str | None]:
    """The value the child encoded, and a problem the grader found with it (a path longer
    than the child sends), or None."""
    problems: list[str] = []
    value = _decode(data, problems)
    return value, (problems[0] if problems else None)


def _decode(data: Any, problems: list[str]) -> Any:
    if not isinstance(data, dict):
        return data
    if "list" in data or "tuple" in data:
        kind = "list" if "list" in data else "tuple"
        items = [_decode(v, problems) for v in data[kind]]
        if "length" in data:
            problems.append(f"the path has {data['length']} vertices, more than the grader reads ({len(items)})")
        return items if kind == "list" else tuple(items)
    if "ndarray" in data:
        shape = tuple(data["shape"])
        if data["ndarray"] == "object":
            array = np.empty(len(data["items"]), dtype=object)
            array[:] = [_decode(v, problems) for v in data["items"]]
            return array.reshape(shape)
        return np.array(data["items"], dtype=np.dtype(data["ndarray"])).reshape(shape)
    if "scalar" in data:
        try:
            return np.dtype(data["scalar"]).type(data["value"])
        except TypeError:
            return float(data["value"])
    if "opaque" in data:
        return _opaque(str(data["opaque"]), str(data.get("repr", "")))
    return _opaque("dict", repr(data))
