"""Compile the engine's cached functions before the test run, the work split over processes.

``make test`` runs this as two processes at once (``python tests/support/precompile.py 0 2``
and ``... 1 2``) before pytest: with a cold numba cache (a fresh clone) each part compiles
its share of the engine's entry points into the on-disk cache, once; without it, both
xdist workers and the first notebook kernels would compile the same functions at the same
time. With a warm cache each part only loads what it calls (about 3 s for the two at once):
a part that has run leaves a stamp (:func:`_write_stamp`), and a part whose stamp still holds
(:func:`_warm`: the same sources, interpreter, numba, processor and numba settings, and its
cache files still there) is skipped, in 0.2 s.

The workload is the public API with the argument types the library passes (a different type
of an argument would be another specialization): every call below is one the tests and the
chapters make.
"""

from __future__ import annotations

import gc
import hashlib
import json
import os
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
#: Where each part's stamp is kept (``make clean`` removes it).
STAMPS = ROOT / "_build" / "precompile"


def _listing_harmonic() -> None:
    from suspension_lib.model import harmonic
    from suspension_lib.params import ParameterSet
    from suspension_lib.stochastic import montecarlo, spectra

    optf = ParameterSet.load("optf").system
    for stick in ("thesis", "karnopp"):
        harmonic.surface(optf, [0.0127], [1.5], stick=stick)
        harmonic.surface(optf, [0.0127], [1.5], stick=stick, accelerate=True)
        harmonic.steady_state(optf, 0.0127, 1.5, stick=stick, trajectory=True)
    spectrum = spectra.load("field")
    if spectrum is not None:  # the Monte Carlo runs share the listing model's helpers
        stochastic = ParameterSet.load("stochastic").system
        montecarlo.monte_carlo(stochastic, spectrum, n_seeds=1, duration_s=0.2, transient_s=0.1)


def _linearization() -> None:
    """The harmonic iterations' compiled loops (their own helpers, none of the engine's)."""
    from suspension_lib.params import ParameterSet
    from suspension_lib.stochastic import linearization, spectra

    spectrum = spectra.load("field")
    if spectrum is not None:
        linearization.linearize(ParameterSet.load("stochastic").system, spectrum, "DHLFM")


def _listing_steps() -> None:
    from suspension_lib.model import transient
    from suspension_lib.params import ParameterSet

    optt = ParameterSet.load("optt").system
    for stick in ("thesis", "karnopp"):
        transient.velocity_steps(optt, np.array([1.0, 2.0]), stick=stick, trajectories=True)
        transient.velocity_steps(optt, np.array([1.0, 2.0]), stick=stick)
        transient.displacement_step(optt, -0.02, 0.5, stick=stick)
        transient.velocity_step(optt, 2.0, stick=stick, base_velocity_m_per_s=0.3)


def _physical_harmonic() -> None:
    from suspension_lib.model import harmonic
    from suspension_lib.params import ParameterSet

    optf = ParameterSet.load("optf").system
    for model in ("physical", "physical-2dof"):
        harmonic.surface(optf, [0.0127], [1.5], model=model)
        harmonic.steady_state(optf, 0.0127, 1.5, model=model)
    harmonic.surface(optf, [0.0127], [1.5], model="physical", accelerate=True)


def _physical_steps() -> None:
    from suspension_lib.model import transient
    from suspension_lib.params import ParameterSet

    optt = ParameterSet.load("optt").system
    for model in ("physical", "physical-2dof"):
        transient.velocity_steps(optt, np.array([1.0, 2.0]), model=model)
        transient.velocity_step(optt, 2.0, model=model)


def _shock() -> None:
    from suspension_lib.dampers import shock

    p = shock.ShockParams.load()
    t = np.linspace(0.0, 0.01, 11)
    shock.simulate(p, t, p.rig_mean_position_m + 0.3 * t, np.full_like(t, 0.3))


PARTS = (
    (_physical_harmonic, _physical_steps, _shock, _linearization),
    (_listing_steps, _listing_harmonic),
)
"""The workloads, one part per process (dealt round-robin): a model's entry points share
their plain-njit helpers, which each process compiles for itself, so a model stays in one
process. Split across the models instead (the physical harmonic runs with the listing steps)
it took 48 s against 63 s. The shock damper (about 5 s) and the linearization's loops
(about 2 s), which have their own helpers, go with the shorter part: from an empty cache,
one part at a time, the physical model took 38.8 s and the listing model with the
stochastic kernels 53.7 s (before the physical segment was one compiled copy, 61.8 s
against 53.0 s, the shock with the listing model); both at once, as ``make test`` runs them,
40.6-45.7 s and 50.0-53.8 s. The listing's steady state (``harmonic_case``) moved to the
physical part took that part to 55-62 s: it compiles the listing's helpers again."""


def _key(index: int, count: int) -> str:
    """What a part's compiled code depends on: every source of the package and this file,
    the interpreter, numba and llvmlite, the processor (numba's cache keys an entry on it)
    and numba's settings from the environment."""
    from importlib.metadata import version

    import llvmlite.binding as ll

    h = hashlib.sha256(f"{index}/{count} {sys.version} {version('numba')} "
                       f"{version('llvmlite')} {ll.get_host_cpu_name()}".encode())  # fmt: skip
    h.update(ll.get_host_cpu_features().flatten().encode())
    settings = sorted((k, v) for k, v in os.environ.items()
                      if k.startswith("NUMBA_") or k.startswith("SUSPENSION_LIB_"))  # fmt: skip
    h.update(json.dumps(settings).encode())
    for path in sorted((ROOT / "suspension_lib").rglob("*.py")) + [Path(__file__).resolve()]:
        h.update(str(path.relative_to(ROOT)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def _stamp(index: int, count: int) -> Path:
    return STAMPS / f"part-{index}-of-{count}.json"


def _warm(index: int, count: int, key: str) -> bool:
    """Whether the part's stamp holds: the same key, and every cache index it saw is there."""
    try:
        stamp = json.loads(_stamp(index, count).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return stamp.get("key") == key and all(os.path.isfile(p) for p in stamp.get("indexes", []))


def _write_stamp(index: int, count: int, key: str) -> None:
    """Record the part as done: its key and the cache index files of the engine's cached
    functions (numba's index, ``*.nbi``, of each function in the digest folder)."""
    from kernel_fork import digest_dispatchers  # this folder, the script's first on sys.path

    paths = (d._cache._cache_file._index_path for d in digest_dispatchers())
    indexes = {path for path in paths if os.path.isfile(path)}
    stamp = _stamp(index, count)
    stamp.parent.mkdir(parents=True, exist_ok=True)
    tmp = stamp.with_suffix(f".tmp{os.getpid()}")
    tmp.write_text(json.dumps({"key": key, "indexes": sorted(indexes)}), encoding="utf-8")
    os.replace(tmp, stamp)


def main(argv: list[str]) -> int:
    index, count = (int(a) for a in argv) if argv else (0, 1)
    key = _key(index, count)
    if _warm(index, count, key):
        return 0
    for k, part in enumerate(PARTS):
        if k % count == index:
            for work in part:
                work()
    _write_stamp(index, count, key)
    return 0


if __name__ == "__main__":
    status = main(sys.argv[1:])
    gc.freeze()  # no collection over the compiler's objects at exit (as the CLI's console_main)
    raise SystemExit(status)
