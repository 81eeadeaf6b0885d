"""Snapshot of representative engine outputs, to check a refactor changes no number.

Usage (from the checkout, before and after a change)::

    python tests/support/engine_snapshot.py before.npz
    python tests/support/engine_snapshot.py after.npz before.npz   # compares, exactly

Records: the TR surface of optf on a 6 × 8 grid and four large-amplitude optt cases
(hydraulic stop) with both stick models (every engine output column, evaluations
included); the 26 velocity steps of optt (all listing velocities) with both stick models,
with their trajectories; a displacement step of optf and a velocity step of optt on a moving
base; steady states of optf with trajectories, the karnopp ones with stick-slip events
(sticking for part of each period near the break frequency); a short Monte Carlo run of the
stochastic set (its integrator reuses the engine's RK4 and force kernels). The comparison
is ``np.array_equal`` on every array (bit-identical). Runs in ~10 s with a warm cache.
"""

import sys
import time

import numpy as np

from suspension_lib.model import harmonic, transient
from suspension_lib.params import ParameterSet
from suspension_lib.performance import listing
from suspension_lib.stochastic import montecarlo, spectra


def main(argv: list[str]) -> None:
    t0 = time.time()
    optf = ParameterSet.load("optf").system
    optt = ParameterSet.load("optt").system
    res = {}
    _, amps_all = listing.listing_amplitudes()
    amps = np.linspace(amps_all.min(), amps_all.max(), 6)
    freqs = np.geomspace(0.5, 20.0, 8)
    aa, ff = np.meshgrid(amps, freqs, indexing="ij")
    for stick in ("thesis", "karnopp"):
        out, _ = harmonic.run_grid(optf, aa.ravel(), ff.ravel(), stick)
        res[f"surface_optf_{stick}"] = out
        out, _ = harmonic.run_grid(optf, aa.ravel(), ff.ravel(), stick, accelerate=True)
        res[f"surface_optf_{stick}_accelerated"] = out
        # An undamped corner design (the accelerated run gives up early).
        bare = optf.replace(
            seal_friction_N=0.0,
            laminar_damping_N_s_per_m=0.0,
            quadratic_damping_compression_kg_per_m=0.0,
            quadratic_damping_extension_kg_per_m=0.0,
        )
        out, _ = harmonic.run_grid(bare, aa.ravel(), ff.ravel(), stick, accelerate=True)
        res[f"surface_bare_{stick}_accelerated"] = out
        # optt harmonic (hydraulic stop engaged at large amplitude)
        out, _ = harmonic.run_grid(optt, np.full(4, 0.06), np.array([1.0, 2.0, 3.0, 5.0]), stick)
        res[f"surface_optt_{stick}"] = out
        v = listing.listing_velocities()
        r = transient.velocity_steps(optt, v, stick=stick, trajectories=True)
        res[f"steps_optt_{stick}_peak"] = r.peak_force_N
        res[f"steps_optt_{stick}_travel"] = r.max_travel_m
        res[f"steps_optt_{stick}_ended"] = r.stroke_ended
        for i, s in enumerate(r.steps):
            res[f"steps_optt_{stick}_{i}_t"] = s.time_s
            res[f"steps_optt_{stick}_{i}_z"] = s.z_m
            res[f"steps_optt_{stick}_{i}_f"] = s.force_N
        d = transient.displacement_step(optf, -0.02, 3.0, stick=stick)
        for k, val in vars(d).items():
            if isinstance(val, (np.ndarray, float, int, bool)):
                res[f"dstep_optf_{stick}_{k}"] = np.asarray(val)
        vb = transient.velocity_step(optt, 2.0, stick=stick, base_velocity_m_per_s=0.3)
        for k, val in vars(vb).items():
            if isinstance(val, (np.ndarray, float, int, bool)):
                res[f"vbstep_optt_{stick}_{k}"] = np.asarray(val)
    for amp, f in (
        (0.0127, 1.5),
        (0.00635, 2.2),
        (0.0254, 0.9),
        (0.00635, 6.0),
        (0.0127, 1.12),
        (0.0127, 1.25),
        (0.00635, 1.6),
    ):
        for stick in ("thesis", "karnopp"):
            r = harmonic.steady_state(optf, amp, f, stick=stick, trajectory=True)
            for k, val in vars(r).items():
                if isinstance(val, (np.ndarray, float, int, bool)) and not isinstance(val, str):
                    res[f"ss_{amp}_{f}_{stick}_{k}"] = np.asarray(val)
    for model in ("physical", "physical-2dof"):
        out, _, _ = harmonic.physical_run_grid(optf, aa.ravel(), ff.ravel(), model)
        res[f"surface_optf_{model}"] = out
        r = transient.velocity_steps(optt, listing.listing_velocities(), model=model)
        res[f"steps_optt_{model}_peak"] = r.peak_force_N
        res[f"steps_optt_{model}_travel"] = r.max_travel_m
        one = transient.velocity_step(optt, 3.0, model=model)
        for k, val in vars(one).items():
            if isinstance(val, (np.ndarray, float, int, bool)):
                res[f"pstep_optt_{model}_{k}"] = np.asarray(val)
    stoch = ParameterSet.load("stochastic").system
    spec = spectra.load("field")
    if spec is not None:
        mc = montecarlo.monte_carlo(stoch, spec, n_seeds=2, duration_s=5.0, transient_s=1.0)
        res["mc_acc"] = mc.ms_acceleration_samples
        res["mc_disp"] = mc.rms_displacement_m
    print("computed in", round(time.time() - t0, 1), "s;", len(res), "arrays")
    np.savez(argv[0], **res)
    if len(argv) > 1:
        ref = np.load(argv[1])
        bad = [
            k
            for k in ref.files
            if k not in res or not np.array_equal(ref[k], res[k], equal_nan=True)
        ]
        missing = set(res) - set(ref.files)
        print("differ:", len(bad), bad[:20], "new:", sorted(missing)[:5])
        for k in bad[:20]:
            if k in res and ref[k].shape == np.shape(res[k]):
                print(k, np.nanmax(np.abs(ref[k] - res[k])))


if __name__ == "__main__":
    main(sys.argv[1:])
