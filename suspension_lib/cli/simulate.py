"""``suspension simulate``: the system's responses (chapters 4 and 5).

::

    suspension simulate steady-state NAME|FILE --amplitude-mm Y --frequency-hz F [--stick ...]
    suspension simulate step NAME|FILE --velocity-m-s V
    suspension simulate surface NAME|FILE --amplitudes-mm LO:HI:N --frequencies-hz LO:HI:N
                                [--max-cases N]

Each takes ``--model listing|physical|physical-2dof`` (default the listing's model). The
physical models report the sag (``sag_m``, ``sag_percent``) and the absolute travel from full
extension (``min_travel_m``, ``max_travel_reached_m``), which the travel stops keep within
``max_travel_m`` up to the stop's penetration.

Every result carries its ``warnings`` (stderr, and in the JSON): implausible parameter values,
travel beyond ``max_travel_m``, air volume exhausted, not converged. A result that did not
converge exits with status 1 unless ``--allow-unconverged``.
"""

from __future__ import annotations

import argparse
import math
import sys
from typing import Any

from suspension_lib.cli.common import (
    EXIT_FAILURE,
    _fail,
    _Parser,
    _progress,
    add_model_argument,
    add_set_arguments,
    emit,
    load_set_checked,
)

PROGRESS_MIN_CASES = 300
"""A surface of more cases shows a progress bar (on a terminal, without ``--json``)."""


def _positive(value: float, name: str) -> float:
    if not (math.isfinite(value) and value > 0):
        _fail(f"{name}: must be a finite number > 0 (got {value})")
    return value


def _grid(text: str, name: str, max_n: int) -> list[float]:
    """``LO:HI:N`` (:func:`suspension_lib.sweep.parse_range`, the package's only parser)."""
    from suspension_lib.sweep import parse_range

    return parse_range(text, name, max_n=max_n)


def _physical_fields(res: Any) -> dict[str, float]:
    """The sag and the absolute travel of a physical model's result (empty for the listing)."""
    if getattr(res, "sag_m", None) is None:
        return {}
    out = {"sag_m": float(res.sag_m), "sag_percent": float(res.sag_percent)}
    for key in ("min_travel_m", "max_travel_reached_m"):
        if getattr(res, key, None) is not None:
            out[key] = float(getattr(res, key))
    return out


def cmd_simulate_steady(args: argparse.Namespace) -> int:
    from suspension_lib.model.harmonic import steady_state

    pset, warnings = load_set_checked(args.name, args.set)
    amplitude_m = _positive(args.amplitude_mm, "--amplitude-mm") / 1000.0
    frequency_hz = _positive(args.frequency_hz, "--frequency-hz")
    res = steady_state(pset.system, amplitude_m, frequency_hz, stick=args.stick, model=args.model)
    warnings += list(getattr(res, "warnings", ()))
    out = {
        "model": args.model,
        "transmissibility": float(res.transmissibility),
        "relative_amplitude_m": float(res.relative_amplitude_m),
        "max_abs_relative_displacement_m": float(res.max_abs_relative_displacement_m),
        "max_travel_m": float(pset.system.max_travel_m),
        "stuck": bool(res.stuck),
        "converged": bool(res.converged),
        "periods": int(res.periods),
        "status": res.status,
        "event_time_s": res.event_time_s,
    }
    out.update(_physical_fields(res))
    emit(out, args.json, warnings)
    return 0 if res.converged or args.allow_unconverged else EXIT_FAILURE


def cmd_simulate_step(args: argparse.Namespace) -> int:
    from suspension_lib.model.transient import velocity_step

    pset, warnings = load_set_checked(args.name, args.set)
    velocity = _positive(args.velocity_m_s, "--velocity-m-s")
    res = velocity_step(pset.system, velocity, model=args.model)
    warnings += list(getattr(res, "warnings", ()))
    out = {
        "model": args.model,
        "peak_force_N": float(res.peak_force_N),
        "max_travel_m": float(res.max_travel_m),
        "travel_limit_m": float(pset.system.max_travel_m),
        "it_percent": float(res.it_percent),
        "it_limit_percent": float(res.it_limit_percent),
        "status": res.status,
        "event_time_s": res.event_time_s,
    }
    out.update(_physical_fields(res))
    emit(out, args.json, warnings)
    return 0


def cmd_simulate_surface(args: argparse.Namespace) -> int:
    import numpy as np

    from suspension_lib.model.harmonic import surface
    from suspension_lib.params.limits import check_grid_size

    pset, warnings = load_set_checked(args.name, args.set)
    amps_mm = [
        _positive(a, "--amplitudes-mm")
        for a in _grid(args.amplitudes_mm, "--amplitudes-mm", args.max_cases)
    ]
    freqs = [
        _positive(f, "--frequencies-hz")
        for f in _grid(args.frequencies_hz, "--frequencies-hz", args.max_cases)
    ]
    check_grid_size(len(amps_mm) * len(freqs), args.max_cases, "surface")
    amps_m = np.array(amps_mm) / 1000.0
    rows = [amps_m]
    bar = None
    if _progress() and not args.json and len(amps_mm) * len(freqs) > PROGRESS_MIN_CASES:
        from tqdm import tqdm

        rows = [amps_m[i : i + 1] for i in range(amps_m.size)]  # one engine call per amplitude
        bar = tqdm(total=len(rows), desc="surface", unit="amplitude", file=sys.stderr)
    parts = []
    for row in rows:
        parts.append(surface(pset.system, row, np.array(freqs), stick=args.stick, model=args.model))
        if bar is not None:
            bar.update(1)
    if bar is not None:
        bar.close()
    res = parts[0]
    tr = np.concatenate([p.transmissibility for p in parts])
    converged = np.concatenate([p.converged for p in parts])
    for part in parts:
        warnings += [w for w in part.warnings if w not in warnings]
    out = {
        "model": args.model,
        "amplitudes_mm": amps_mm,
        "frequencies_hz": freqs,
        "transmissibility": tr.round(6).tolist(),
        "seconds": float(sum(p.seconds for p in parts)),
    }
    if res.sag_m is not None:
        out["sag_m"] = float(res.sag_m)
        out["sag_percent"] = float(res.sag_percent)
        out["min_travel_m"] = float(min(np.min(p.min_travel_m) for p in parts))
        out["max_travel_reached_m"] = float(max(np.max(p.max_travel_reached_m) for p in parts))
    emit(out, args.json, warnings)
    return 0 if bool(np.all(converged)) or args.allow_unconverged else EXIT_FAILURE


def add_parser(sub: Any) -> None:
    """Register ``simulate`` and its sub-commands."""
    from suspension_lib.params.limits import MAX_CASES

    p_sim = sub.add_parser("simulate", help="system responses (chapters 4 and 5)")
    ssub = p_sim.add_subparsers(dest="simulate_command", required=True, parser_class=_Parser)

    def allow(p: argparse.ArgumentParser) -> None:
        p.add_argument(
            "--allow-unconverged",
            action="store_true",
            help="exit 0 even when a steady state was not reached (the warning stays)",
        )

    p_ss = ssub.add_parser("steady-state", help="steady-state harmonic response")
    add_set_arguments(p_ss)
    p_ss.add_argument("--amplitude-mm", type=float, required=True, help="base amplitude Y [mm]")
    p_ss.add_argument("--frequency-hz", type=float, required=True, help="frequency f [Hz]")
    p_ss.add_argument("--stick", choices=("thesis", "karnopp"), default="thesis")
    add_model_argument(p_ss)
    allow(p_ss)
    p_ss.set_defaults(func=cmd_simulate_steady)

    p_st = ssub.add_parser("step", help="velocity step, first compression stroke")
    add_set_arguments(p_st)
    p_st.add_argument("--velocity-m-s", type=float, required=True, help="initial velocity [m/s]")
    add_model_argument(p_st)
    p_st.set_defaults(func=cmd_simulate_step)

    p_su = ssub.add_parser("surface", help="transmissibility over amplitude × frequency")
    add_set_arguments(p_su)
    p_su.add_argument("--amplitudes-mm", required=True, metavar="LO:HI:N")
    p_su.add_argument("--frequencies-hz", required=True, metavar="LO:HI:N")
    p_su.add_argument("--stick", choices=("thesis", "karnopp"), default="thesis")
    add_model_argument(p_su)
    p_su.add_argument(
        "--max-cases",
        type=int,
        default=MAX_CASES,
        metavar="N",
        help=f"largest grid run without complaint (default {MAX_CASES})",
    )
    allow(p_su)
    p_su.set_defaults(func=cmd_simulate_surface)
