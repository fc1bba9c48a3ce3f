"""What an FMU instance leaves behind (tests of FlatWagon and TrackLayout, and
benchmarks/memory.py; issue 9 memory)."""
from __future__ import annotations

import gc


def slave_classes(name: str, module_prefix: str) -> int:
    """The slave classes `name` of the FMU's slave modules (`module_prefix<hash>`) alive."""
    gc.collect()
    return sum(1 for o in gc.get_objects() if isinstance(o, type) and o.__name__ == name
               and o.__module__.startswith(module_prefix))


def garbage_owners(free) -> list:
    """The module (or None) of every object that `free()` (an fmi2FreeInstance) leaves to the
    garbage collector: an instance in a reference cycle outlives fmi2FreeInstance until the
    collector runs, and dead instances piling up between collections fragment the heap."""
    gc.collect()
    gc.disable()
    gc.set_debug(gc.DEBUG_SAVEALL)           # the unreachable objects kept in gc.garbage
    try:
        free()
        gc.collect()
        return [getattr(o, "__module__", None) or type(o).__module__ for o in gc.garbage]
    finally:
        gc.set_debug(0)
        gc.garbage.clear()
        gc.enable()


def garbage_modules(free) -> set:
    """The modules of the objects that `free()` leaves to the garbage collector (garbage_owners)."""
    return {m for m in garbage_owners(free) if isinstance(m, str)}
