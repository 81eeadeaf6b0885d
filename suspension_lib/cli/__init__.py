"""The ``suspension`` command: a thin layer over the library, one module per command.

The entry point is :func:`suspension_lib.cli.main.main`.

Start-up (issue #15): the command's NumPy work is on small arrays and its parallelism is
numba's, so OpenBLAS is loaded with one thread unless the user set ``OPENBLAS_NUM_THREADS``:
its worker threads otherwise spin while the command imports, about 0.1 s of process time on
two cores. OpenBLAS reads the variable only when NumPy loads it, so the variable is removed
again at once: processes the command starts (the chapters' kernels, Dask workers) get the
user's environment unchanged.
"""

import os as _os

if "OPENBLAS_NUM_THREADS" not in _os.environ:
    _os.environ["OPENBLAS_NUM_THREADS"] = "1"
    try:
        import numpy as _numpy  # noqa: F401  (loads OpenBLAS with one thread)
    finally:
        del _os.environ["OPENBLAS_NUM_THREADS"]
