# SPDX-License-Identifier: MIT
"""The input contract of every Python entry point, in one place.

Each check takes the argument's name and its value and returns the value in the type the C++
core takes, or raises ``ArgumentError`` (a ``ValueError``, and a ``TypeError`` too, so code
catching either keeps working) whose message starts with the argument's name. Nothing is
converted silently: ``1.5`` is not an integer, ``"12"`` is not a number, ``True`` is neither.
The upper bounds come from the C++ limits table (``LIMITS``, sim/input_limits.hpp).
"""

import math
import numbers
import os

import numpy as np

from . import _dgap

#: The limits table of every input format (the README's input contract), name -> value.
LIMITS = dict(_dgap._limits())

MAX_SEED = 2**64 - 1


class ArgumentError(ValueError, TypeError):
    """A bad argument to a dgap entry point; the message starts with the argument's name."""


def fail(name, what):
    raise ArgumentError(f"{name}: {what}")


def _is_integer(value):
    return isinstance(value, (numbers.Integral, np.integer)) and not isinstance(
        value, (bool, np.bool_))


def _is_real(value):
    return isinstance(value, (numbers.Real, np.floating, np.integer)) and not isinstance(
        value, (bool, np.bool_))


def integer(name, value, low, high):
    """An int in [low, high]; floats (even 2.0), strings and bools are refused."""
    if not _is_integer(value):
        fail(name, f"expected an integer in [{low}, {high}], got {type(value).__name__} {value!r}")
    value = int(value)
    if not low <= value <= high:
        fail(name, f"must be in [{low}, {high}], got {value}")
    return value


def seed(name, value):
    """None or an integer root seed in [0, 2^64 − 1]."""
    return None if value is None else integer(name, value, 0, MAX_SEED)


def real(name, value, *, low=None, high=None, low_open=False):
    """A finite float in [low, high] (or (low, high] with ``low_open``)."""
    if not _is_real(value):
        fail(name, f"expected a number, got {type(value).__name__} {value!r}")
    value = float(value)
    if not math.isfinite(value):
        fail(name, f"must be finite, got {value}")
    if low is not None and (value <= low if low_open else value < low):
        fail(name, f"must be {'>' if low_open else '>='} {low:g}, got {value:g}")
    if high is not None and value > high:
        fail(name, f"must be at most {high:g}, got {value:g}")
    return value


def flag(name, value):
    """A bool (``True``/``False`` or a NumPy bool); 0, 1 and strings are refused."""
    if not isinstance(value, (bool, np.bool_)):
        fail(name, f"expected True or False, got {type(value).__name__} {value!r}")
    return bool(value)


def text(name, value, choices=None):
    """A str, one of ``choices`` when given."""
    if not isinstance(value, str):
        fail(name, f"expected a string, got {type(value).__name__} {value!r}")
    if choices is not None and value not in choices:
        fail(name, f"expected one of {', '.join(choices)}, got {value!r}")
    return value


def file(name, value):
    """An existing regular file's path (str or os.PathLike); FileNotFoundError when absent."""
    if not isinstance(value, (str, os.PathLike)):
        fail(name, f"expected a file path, got {type(value).__name__} {value!r}")
    path = os.fspath(value)
    if isinstance(path, bytes) or not path:
        fail(name, f"expected a file path, got {value!r}")
    if os.path.exists(path) and not os.path.isfile(path):
        fail(name, f"not a regular file: {path}")
    if not os.path.isfile(path):
        raise FileNotFoundError(2, f"{name} not found", path)
    return path


def array(name, value, shape, *, low=None, bound=None):
    """A finite float64 C-contiguous array of ``shape`` (None: any length on that axis), every
    element >= ``low`` and within ±``bound`` when given; numbers only (bool, complex, object
    and string arrays are refused)."""
    try:
        a = np.asarray(value)
    except (ValueError, TypeError) as e:
        fail(name, f"expected an array of shape {_shape_text(shape)}: {e}")
    if a.dtype.kind not in "iuf":
        fail(name, f"expected real numbers, got dtype {a.dtype}")
    if a.ndim != len(shape) or any(s is not None and s != n for s, n in zip(shape, a.shape)):
        fail(name, f"expected shape {_shape_text(shape)}, got {a.shape}")
    a = np.ascontiguousarray(a, dtype=np.float64)
    if not np.isfinite(a).all():
        index = tuple(int(i) for i in np.argwhere(~np.isfinite(a))[0])
        fail(name, f"must be finite, got {a[index]} at {index if a.ndim > 1 else index[0]}")
    if low is not None and a.size and a.min() < low:
        fail(name, f"must be >= {low:g}, got {a.min():g}")
    if bound is not None and a.size and np.abs(a).max() > bound:
        fail(name, f"must be within ±{bound:g}, got {a.flat[np.abs(a).argmax()]:g}")
    return a


def action(name, value, sizes):
    """A finite action vector whose length is one of ``sizes``."""
    a = array(name, value, (None,))
    if a.shape[0] not in sizes:
        fail(name, f"expected shape ({' or '.join(str(s) for s in sizes)},), got {a.shape}")
    return a


def section_dict(name, value):
    """A planner override section: a dict with str keys, values JSON can carry exactly."""
    if not isinstance(value, dict):
        fail(name, f"expected a dict of keys, got {type(value).__name__}")
    _json_value(name, value)
    return value


def _json_value(name, value):
    if isinstance(value, dict):
        for key, item in value.items():
            if not isinstance(key, str):
                fail(name, f"keys must be strings, got {key!r}")
            _json_value(f"{name}.{key}", item)
    elif isinstance(value, (list, tuple)):
        for i, item in enumerate(value):
            _json_value(f"{name}[{i}]", item)
    elif isinstance(value, (bool, str)) or value is None:
        pass
    elif _is_real(value):
        if not math.isfinite(float(value)):
            fail(name, f"must be finite, got {value}")
    else:
        fail(name, f"expected a number, string, bool, list or dict, got {type(value).__name__}")


def _shape_text(shape):
    parts = ["N" if s is None else str(s) for s in shape]
    return "(" + ", ".join(parts) + ("," if len(parts) == 1 else "") + ")"
