"""OpenBLAS threads of numpy and scipy, scoped per solve.

The solver's dense algebra is small (100 x 200 products, LU solves): on the shared 2-core
machine a multi-threaded OpenBLAS made it up to 100x slower (threads spin against the other
processes). ``solve_miqp`` therefore runs inside ``openblas_threads(BLAS_THREADS)``, which
restores the previous counts afterwards; importing or constructing the solver changes no
process state.
"""

from __future__ import annotations

import contextlib
import os

#: OpenBLAS threads during a solve (option ``blas_threads``; None = leave OpenBLAS alone)
BLAS_THREADS = 1

_OPENBLAS = None


def _openblas():
    """(get, set) thread-count functions of the OpenBLAS copies shipped with numpy and scipy."""
    global _OPENBLAS
    if _OPENBLAS is None:
        import ctypes
        import glob

        import numpy
        import scipy

        found = []
        for m in (numpy, scipy):
            d = os.path.join(os.path.dirname(m.__file__), "..", f"{m.__name__}.libs")
            for lib in sorted(glob.glob(os.path.join(d, "*openblas*"))):
                try:
                    h = ctypes.CDLL(lib)  # the copy numpy / scipy loaded (same file)
                except OSError:
                    continue
                for prefix in ("scipy_openblas", "openblas"):
                    for suffix in ("64_", ""):
                        get = getattr(h, f"{prefix}_get_num_threads{suffix}", None)
                        put = getattr(h, f"{prefix}_set_num_threads{suffix}", None)
                        if get is not None and put is not None:
                            get.restype, put.argtypes = ctypes.c_int, [ctypes.c_int]
                            found.append((get, put))
                            break
                    else:
                        continue
                    break
        _OPENBLAS = found
    return _OPENBLAS


@contextlib.contextmanager
def openblas_threads(n=1):
    """OpenBLAS (numpy's and scipy's) with ``n`` threads inside the block, the previous counts
    restored after it (n = None: no change). A few µs per use."""
    libs = _openblas() if n else []
    saved = [get() for get, _ in libs]
    for (_, put), old in zip(libs, saved):
        if old != n:
            put(n)
    try:
        yield
    finally:
        for (_, put), old in zip(libs, saved):
            if old != n:
                put(old)


def limit_blas_threads(n=1):
    """Set the OpenBLAS threads of numpy and scipy for the whole process (for tools that want it
    once; the solver itself scopes it per solve, see ``openblas_threads``). Returns how many
    libraries were set."""
    libs = _openblas()
    for _, put in libs:
        put(n)
    return len(libs)
