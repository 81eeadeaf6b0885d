"""The ``suspension stochastic`` command: chapter 7 response spectra of one parameter set.

::

    suspension stochastic NAME|FILE --spectrum white|field|PATH
        [--method all|SLEM|HLEM|DHLEM|SLFM|HLFM|DHLFM]
        [--case all|coulomb|quadratic|coulomb_quadratic] [--set KEY=VALUE]...
        [--model listing|physical|physical-2dof] [--json]

``--model physical`` runs both on the one-mass physical model about its sag
(:func:`suspension_lib.model.physical.about_equilibrium`: gravity balanced, the air spring's
increment about the sag; the stops are not modelled) and adds ``sag_m`` and ``sag_percent``;
``physical-2dof`` is refused (the linearizations have one mass).

Runs the SM50 harmonic sweep ("true" response, :func:`.truth.true_response`) and the chosen
equivalent linearizations (:func:`.linearization.linearize`) of the set, with the chosen
nonlinearity case (default ``all``), and reports per line the ms acceleration
((m/s²)²) and the rms relative displacement (m), and per method the E2M/E2MD errors of
Tables 7.1/7.2 (SI and the listings' US units). ``--case all`` is the full model (all three
nonlinearities), as in the tables' last column. JSON keys: ``frequencies_hz``,
``input_ms_acceleration``, ``true`` and ``methods`` (name → ``ms_acceleration``,
``rms_displacement``), ``errors`` (name → the four error numbers), plus ``spectrum``,
``is_reconstruction``, ``case``, ``parameter_set``.

Bad input raises :class:`~suspension_lib.params.ParameterError` (``"key: rule"``), which
the ``suspension`` command prints as one line with exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from typing import Any

from suspension_lib import params
from suspension_lib.cli.common import add_model_argument, emit, strict
from suspension_lib.params import ParameterError

METHOD_CHOICES: tuple[str, ...] = ("all", "SLEM", "HLEM", "DHLEM", "SLFM", "HLFM", "DHLFM")
CASE_CHOICES: tuple[str, ...] = ("all", "coulomb", "quadratic", "coulomb_quadratic")


def _load_set(name: str, assignments: list[str] | tuple[str, ...] = ()) -> params.ParameterSet:
    pset = params.load(name)
    changes = params.parse_assignments(list(assignments))
    if changes:
        pset = pset.with_values(changes, reason="--set on the command line")
    return pset


def run(
    name: str,
    spectrum: str,
    method: str = "all",
    case: str = "all",
    assignments: list[str] | tuple[str, ...] = (),
    model: str = "listing",
) -> dict[str, Any]:
    """The command's result as a JSON-ready dict (see the module docstring).

    Raises
    ------
    ParameterError
        Unknown set, spectrum, method, case or model, or a bad ``--set``.
    """
    from suspension_lib.stochastic import errors, linearization, spectra
    from suspension_lib.stochastic import sm50 as truth

    if method not in METHOD_CHOICES:
        raise ParameterError(f"method: must be one of {', '.join(METHOD_CHOICES)} (got {method!r})")
    if case not in CASE_CHOICES:
        raise ParameterError(f"case: must be one of {', '.join(CASE_CHOICES)} (got {case!r})")
    pset = _load_set(name, assignments)
    spec = spectra.load(spectrum)
    methods = linearization.METHODS if method == "all" else (method,)
    system = pset.system
    extra: dict[str, Any] = {"model": model}
    if model not in ("listing", "physical"):
        if model == "physical-2dof":
            raise ParameterError("model: the linearizations have one mass (physical-2dof refused)")
        raise ParameterError(f"model: must be listing or physical (got {model!r})")
    if model == "physical":
        from suspension_lib.model import physical

        try:
            physical.check_system(system)
        except ValueError as exc:
            raise ParameterError(str(exc)) from None
        extra["sag_m"] = physical.static_sag_m(system)
        extra["sag_percent"] = physical.sag_percent(system)
        system = physical.about_equilibrium(system)
    sm50 = truth.true_response(system, spec, case)
    results = linearization.linearize_all(system, spec, case, methods)
    out: dict[str, Any] = {
        "parameter_set": pset.name,
        "spectrum": spec.name,
        "is_reconstruction": spec.is_reconstruction,
        "case": case,
        "frequencies_hz": spec.frequencies_hz.tolist(),
        "input_ms_acceleration": spec.ms_acceleration_m2_per_s4.tolist(),
        "true": {
            "ms_acceleration": sm50.ms_acceleration.tolist(),
            "rms_displacement": sm50.rms_displacement_m.tolist(),
        },
        "methods": {},
        "errors": {},
        **extra,
    }
    for m, res in results.items():
        out["methods"][m] = {
            "ms_acceleration": res.ms_acceleration.tolist(),
            "rms_displacement": res.rms_displacement_m.tolist(),
        }
        e = errors.error_measures(sm50, res)
        out["errors"][m] = {
            "ms_acceleration_m2_per_s4": e.ms_acceleration_m2_per_s4,
            "displacement_m": e.displacement_m,
            "ms_acceleration_ft2_per_s4": e.ms_acceleration_ft2_per_s4,
            "displacement_ft": e.displacement_ft,
        }
    return out


def cmd_stochastic(args: argparse.Namespace) -> int:
    """Print the result of :func:`run` (JSON with ``--json``, else a short table)."""
    import numpy as np

    from suspension_lib.model.checks import travel_warnings
    from suspension_lib.params.limits import plausibility_warnings

    out = run(args.name, args.spectrum, args.method, args.case, args.set, args.model)
    system = _load_set(args.name, args.set).system  # the values run, --set included
    warnings = list(plausibility_warnings(system))
    # Each SM50 line is a harmonic steady state: its max |z| is √2 × its rms (about the sag
    # for the physical model, so the sag is added to compare with the travel).
    peak_z_m = np.sqrt(2.0) * np.asarray(out["true"]["rms_displacement"], dtype=float)
    peak_z_m = peak_z_m + float(out.get("sag_m") or 0.0)
    warnings += travel_warnings(system, peak_z_m, " (SM50 lines)")
    if args.json:
        emit(out, True, warnings)
        return 0
    notes: list[str] = []
    out = strict(out, notes)
    for note in [*warnings, *notes]:
        print(f"suspension: warning: {note}", file=sys.stderr)
    flag = " (RECONSTRUCTION)" if out["is_reconstruction"] else ""
    print(f"{out['parameter_set']}, spectrum {out['spectrum']}{flag}, case {out['case']}")
    print("method   E2M [(m/s^2)^2]  E2MD [m]    E2M [(ft/s^2)^2]  E2MD [ft]")
    for m, e in out["errors"].items():
        cells = [
            "—" if v is None else f"{v:.4g}"
            for v in (
                e["ms_acceleration_m2_per_s4"],
                e["displacement_m"],
                e["ms_acceleration_ft2_per_s4"],
                e["displacement_ft"],
            )
        ]
        print(f"{m:<8} {cells[0]:>14}  {cells[1]:>10}  {cells[2]:>16}  {cells[3]:>10}")
    return 0


def add_parser(subparsers: Any) -> argparse.ArgumentParser:
    """Register ``stochastic`` on the ``suspension`` command's subparsers.

    Parameters
    ----------
    subparsers : argparse._SubParsersAction
        The object returned by ``add_subparsers``.

    Returns
    -------
    argparse.ArgumentParser
        The ``stochastic`` parser.
    """
    p = subparsers.add_parser(
        "stochastic",
        help="response spectra by equivalent linearization and the SM50 sweep (chapter 7)",
        description=(
            "The SM50 'true' response and the equivalent linearizations of a parameter set "
            "under a line spectrum (mean square per line, (m/s^2)^2). 'field' is a "
            "RECONSTRUCTION of the unpublished measured spectrum."
        ),
    )
    p.add_argument("name", metavar="NAME|FILE", help="bundled set name or YAML file")
    p.add_argument("--spectrum", required=True, metavar="white|field|PATH", help="input spectrum")
    p.add_argument("--method", default="all", metavar="|".join(METHOD_CHOICES))
    p.add_argument("--case", default="all", metavar="|".join(CASE_CHOICES))
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override (SI)")
    add_model_argument(p)
    p.add_argument("--json", action="store_true", help="print JSON")
    p.set_defaults(func=cmd_stochastic)
    return p


__all__ = ["CASE_CHOICES", "METHOD_CHOICES", "add_parser", "cmd_stochastic", "run"]
