"""Frozen dataclasses that are cheap to make: the snapshots built at every env step.

A frozen dataclass refuses attribute assignment, so the ``__init__`` that ``dataclasses``
writes for it stores each field with ``object.__setattr__``: a lookup and a call per field,
several times the cost of a plain class's ``__init__`` (measured: ~2.8 µs for the 21 fields of
:class:`~sumo_rl_drive.envs.state.DrivingState`, ~0.6 µs with :func:`fast_init`). An env step
makes a dozen such snapshots (states, reports, poses, moves), which added up to ~14 µs of an
``AdaptiveCruiseControl-v0`` step. :func:`fast_init` gives such a class an ``__init__`` that
fills the instance's ``__dict__`` directly: the same fields in the same order with the same
defaults, the same instance, and the class stays frozen (its ``__setattr__`` still refuses).
"""

from __future__ import annotations

import dataclasses
import inspect
from typing import Any, TypeVar

T = TypeVar("T")


def fast_init(cls: type[T]) -> type[T]:
    """Replace the ``__init__`` of the frozen dataclass ``cls`` by one that writes its fields
    into the instance's ``__dict__`` (see the module docstring); returns ``cls``.

    The dataclass's own ``__init__`` stays reachable as ``cls.__init__.dataclass_init`` (the
    tests compare the two). Apply it above ``@dataclass(frozen=True)``.

    Raises:
        TypeError: ``cls`` is not a frozen dataclass, has slots (no ``__dict__``), or needs
            what the dataclass ``__init__`` does beyond storing its arguments: fields left
            out of ``__init__`` or keyword-only, default factories, ``InitVar`` fields or a
            ``__post_init__``.
    """
    params = getattr(cls, "__dataclass_params__", None)
    if params is None or not params.frozen:
        raise TypeError(f"fast_init: {cls.__name__} is not a frozen dataclass")
    if "__slots__" in cls.__dict__:
        raise TypeError(f"fast_init: {cls.__name__} has slots (no __dict__ to fill)")
    if hasattr(cls, "__post_init__"):
        raise TypeError(f"fast_init: {cls.__name__} has a __post_init__")
    names, args, defaults = [], [], {}
    for f in dataclasses.fields(cls):  # type: ignore[arg-type]
        if not f.init or f.kw_only or f.default_factory is not dataclasses.MISSING:
            raise TypeError(
                f"fast_init: field {f.name!r} of {cls.__name__} is left out of __init__, "
                "keyword-only or has a default factory"
            )
        names.append(f.name)
        if f.default is dataclasses.MISSING:
            args.append(f.name)
        else:
            defaults[f"_default_{f.name}"] = f.default
            args.append(f"{f.name}=_default_{f.name}")
    if list(inspect.signature(cls).parameters) != names:
        raise TypeError(f"fast_init: {cls.__name__}'s __init__ takes more than its fields")
    body = "".join(f"    d[{n!r}] = {n}\n" for n in names) or "    pass\n"
    source = f"def __init__(self, {', '.join(args)}):\n    d = self.__dict__\n{body}"
    namespace: dict[str, Any] = {}
    exec(source, defaults, namespace)  # as dataclasses builds its own __init__
    init = namespace["__init__"]
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    init.__module__ = cls.__module__
    init.dataclass_init = cls.__init__
    setattr(cls, "__init__", init)  # noqa: B010 (assigning a method: mypy refuses the plain form)
    return cls
