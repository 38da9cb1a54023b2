"""Config tables that grow with a registry: the shared keys plus one table per registered kind."""

from __future__ import annotations

import dataclasses

from twin.fields import spec
from twin.registry import Registry


def with_tables(name: str, shared: type, registry: Registry, doc: str) -> type:
    """The config class `name`: the `shared` settings plus one table per entry of `registry` that has one.

    An entry's table is the key of its name (`[controller.lmpc]`, `[conveyor.<cell kind>]`), so a
    new kind brings its keys with its registry row and this schema stays as it is.
    """
    tables = [(n, entry.table, spec(entry.table(), doc=entry.doc)) for n, entry in registry.items() if entry.table]
    made = dataclasses.make_dataclass(name, tables, bases=(shared,), frozen=True, namespace={"__module__": __name__})
    made.__doc__ = doc
    return made
