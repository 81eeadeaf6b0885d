"""Design-space sweeps: grid and designs, serial = distributed, killed workers, resume, CLI."""

from __future__ import annotations

import math
import os
import signal
from pathlib import Path

import pandas as pd
import pytest
from support import sweep_evaluators  # noqa: F401 - registers test-*

from suspension_lib import params, sweep
from suspension_lib.cli import main as cli
from suspension_lib.cli.objectives import run_named_sweep
from suspension_lib.design import factors, objectives
from suspension_lib.params import ParameterError, SystemParams

TESTS = Path(__file__).resolve().parent
SPACE = factors.FACTOR_SPACE

# Both a validation failure (V0 = 0.85 exhausts the optf air column) and evaluator failures
# (test-flaky raises for stiff springs, k factor > 1.2) are in this grid.
GRID = ["k=0.5:1.5:5", "V0=0.85:1.25:4"]


@pytest.fixture(autouse=True)
def _workers_import_the_test_evaluators(monkeypatch):
    """Dask worker processes unpickle ``support.sweep_evaluators.*`` by reference: they
    inherit ``PYTHONPATH``, so the tests folder goes on it."""
    path = [str(TESTS), *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep))]
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(path))


def static_rows(path) -> list[list[str]]:
    return [line.split(",") for line in path.read_text().splitlines()]


# --- designs ----------------------------------------------------------------------------


def test_parse_vary_and_grid_order():
    assert sweep.parse_vary("k=0.5:1.5:3", SPACE) == ("k", [0.5, 1.0, 1.5])
    assert sweep.parse_vary(" Thyd = 2:2:1 ", SPACE) == ("Thyd", [2.0])
    assert sweep.parse_vary("air_volume_m3=4e-4,5e-4") == ("air_volume_m3", [4e-4, 5e-4])
    key, values = sweep.parse_vary("T=0.1:0.3:3", SPACE)
    assert values[-1] == 0.3  # linspace: the end is exact
    designs = sweep.grid_designs(["k=1:2:2", "V0=1:3:3"], SPACE)
    assert [d["design_id"] for d in designs] == list(range(6))
    assert [(d["k"], d["V0"]) for d in designs] == [
        (1, 1),
        (1, 2),
        (1, 3),
        (2, 1),
        (2, 2),
        (2, 3),
    ]  # the first --vary varies slowest


@pytest.mark.parametrize(
    ("text", "fragment"),
    [
        ("k", "k: --vary needs KEY=LO:HI:N"),
        ("k=0.5:1.5", "k: --vary needs KEY=LO:HI:N"),
        ("k=0.5:x:3", "k: HI must be a number"),
        ("k=0.5:1.5:0", "k: LO:HI:N needs an integer N >= 1"),
        ("k=0.5:1.5:2.5", "k: LO:HI:N needs an integer N >= 1"),
        ("k=0.5:inf:3", "k: HI must be finite"),
        ("k=1:1:3", "k: values repeat"),
        ("wheel=1:2:3", "wheel: unknown design factor or parameter key"),
        ("=1:2:3", "--vary needs KEY=LO:HI:N"),
    ],
)
def test_parse_vary_errors_name_the_key(text, fragment):
    with pytest.raises(ParameterError, match=None) as info:
        sweep.parse_vary(text, SPACE)
    assert fragment in str(info.value)


def test_conflicting_varies_are_refused():
    with pytest.raises(ParameterError, match="spring_rate_N_per_m: sets spring_rate_N_per_m"):
        sweep.normalize_varies(["k=1:2:2", "spring_rate_N_per_m=1000:2000:2"], SPACE)
    with pytest.raises(
        ParameterError,
        match="T: scales quadratic_damping_extension_kg_per_m, which quadratic_damping_ext",
    ):
        sweep.normalize_varies(["quadratic_damping_extension_kg_per_m=1:2:2", "T=1:2:2"], SPACE)
    with pytest.raises(ParameterError, match="k: varied twice"):
        sweep.normalize_varies(["k=1:2:2", "k=3:4:2"], SPACE)


def test_apply_design_factors_and_absolute_keys(optf):
    s: SystemParams = optf.system
    new = factors.apply_design(s, {"design_id": 3, "k": 2.0, "T": 0.5, "mass_kg": 30.0})
    assert new.spring_rate_N_per_m == 2.0 * s.spring_rate_N_per_m
    assert (
        new.quadratic_damping_compression_kg_per_m == 0.5 * s.quadratic_damping_compression_kg_per_m
    )
    assert new.quadratic_damping_extension_kg_per_m == 0.5 * s.quadratic_damping_extension_kg_per_m
    assert new.mass_kg == 30.0 and new.seal_friction_N == s.seal_friction_N
    assert set(factors.DESIGN_FACTORS) == {"k", "V0", "Fseal", "T", "Thyd"}
    with pytest.raises(ParameterError, match="spring_rate_N_per_m: must be >= 0"):
        factors.apply_design(s, {"k": -1.0})


def test_static_evaluator_is_the_tangent_natural_frequency(optf):
    s = optf.system
    out = objectives.static_evaluator(s)
    k_air = s.air_gas_constant_J * s.air_area_m2**2 / s.air_volume_m3**2
    f_n = math.sqrt((s.spring_rate_N_per_m + k_air) / s.mass_kg) / (2 * math.pi)
    assert list(out)[0] == "natural_frequency_hz"
    assert out["natural_frequency_hz"] == pytest.approx(f_n, rel=1e-14)
    # The tangent stiffness is the derivative of the static force at z = 0.
    h = 1e-7
    z = s.replace(max_travel_m=h)
    assert objectives.static_evaluator(z)["force_at_max_travel_N"] / h == pytest.approx(
        s.spring_rate_N_per_m + k_air, rel=1e-5
    )


# --- (a) and (d): serial = LocalCluster; failed designs are reported ---------------------


def test_local_cluster_gives_exactly_the_serial_results(tmp_path):
    serial = run_named_sweep("optf", "test-flaky", GRID, tmp_path / "serial.csv", workers=0)
    local = run_named_sweep("optf", "test-flaky", GRID, tmp_path / "dask.csv", workers=2)
    pd.testing.assert_frame_equal(serial.frame, local.frame, check_exact=True)
    assert (tmp_path / "serial.csv").read_bytes() == (tmp_path / "dask.csv").read_bytes()
    assert serial.computed == local.computed == 20 and serial.skipped == 0

    # (d) the design that breaks validation is failed, with its design and the message.
    frame = serial.frame.set_index("design_id")
    invalid = frame[frame["V0"] == 0.85]
    assert len(invalid) == 5 and (invalid["status"] == "failed").all()
    assert invalid["error"].str.startswith("ParameterError: air_volume_m3: must exceed").all()
    assert invalid["natural_frequency_hz"].isna().all()
    broken = frame[(frame["k"] > 1.2) & (frame["V0"] > 0.85)]
    assert len(broken) == 6 and (broken["status"] == "failed").all()
    assert broken["error"].str.startswith("ValueError: spring rate").all()
    assert not broken["error"].str.contains("\n").any()  # one physical line per record
    ok = frame[frame["status"] == "ok"]
    assert len(ok) == 9 and serial.failed == 11 and ok["error"].eq("").all()
    row = ok.iloc[0]
    system = factors.apply_design(params.load("optf").system, {"k": row["k"], "V0": row["V0"]})
    assert (
        row["natural_frequency_hz"] == objectives.static_evaluator(system)["natural_frequency_hz"]
    )
    meta = serial.meta
    assert meta["objective"] == "test-flaky" and meta["parameter_set"]["name"] == "optf"
    assert meta["parameter_set"]["content"]["parameters"]["mass_kg"]["unit"] == "kg"
    assert [v["key"] for v in meta["varies"]] == ["k", "V0"] and meta["status"] == "complete"


def test_retries_then_failure(tmp_path):
    markers = tmp_path / "markers"
    markers.mkdir()
    opts = {"marker_dir": str(markers)}
    retried = run_named_sweep(
        "optf", "test-transient", ["k=1:2:3"], tmp_path / "a.csv", workers=0, options=opts
    )
    assert retried.failed == 0 and len(retried.frame) == 3
    for marker in markers.iterdir():
        marker.unlink()
    once = run_named_sweep(
        "optf",
        "test-transient",
        ["k=1:2:3"],
        tmp_path / "b.csv",
        workers=0,
        retries=0,
        options=opts,
    )
    assert once.failed == 3
    assert once.frame["error"].eq("OSError: transient failure (first attempt)").all()


def test_evaluator_taking_base_gets_the_unscaled_set(tmp_path):
    result = run_named_sweep(
        "optf", "test-relative", ["k=0.5:1.5:3", "V0=1:2:2"], tmp_path / "b.csv", workers=0
    )
    assert result.frame["k_ratio"].tolist() == pytest.approx(result.frame["k"].tolist())
    assert result.frame["v0_ratio"].tolist() == pytest.approx(result.frame["V0"].tolist())
    with pytest.raises(ParameterError, match="base: set by the sweep"):
        run_named_sweep(
            "optf", "test-relative", ["k=1:2:2"], tmp_path / "c.csv", options={"base": 1}
        )


# --- (b) a worker killed mid-sweep ------------------------------------------------------


def test_killed_worker_loses_nothing_and_the_sweep_completes(tmp_path):
    from distributed import Client, LocalCluster

    out = tmp_path / "kill.csv"
    varies = ["k=0.5:1.5:8", "V0=0.9:1.3:5"]
    state: dict = {}
    with (
        LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        Client(cluster) as client,
    ):
        pids = client.run(os.getpid)

        def kill_one(done: int, total: int) -> None:
            # From the 6th finished design on, at the first report when a worker has a task
            # in flight (right after a completion both may be idle for a moment: killing then
            # would test nothing, and the test used to fail on that race).
            if done < 6 or state:
                return
            busy = {w: keys for w, keys in client.processing().items() if keys}
            if not busy:
                return
            victim = next(iter(busy))
            state["in_flight"] = list(busy[victim])
            state["before"] = sweep.read_table(out).rows
            os.kill(pids[victim], signal.SIGKILL)  # kill -9 of the worker process
            state["victim"] = victim

        result = run_named_sweep(
            "optf",
            "test-slow",
            varies,
            out,
            scheduler=cluster.scheduler_address,
            batch_size=1,
            options={"delay_s": 0.05},
            progress=kill_one,
        )
    assert state.get("in_flight"), "no worker was killed with a task in flight"
    assert len(state["before"]) >= 5  # finished rows were on disk when the worker died
    errors = result.frame.loc[result.frame["status"] != "ok", "error"].tolist()
    assert result.failed == 0, errors
    assert len(result.frame) == 40 and result.complete
    final = sweep.read_table(out).rows
    for design_id, row in state["before"].items():  # nothing finished was lost or changed
        assert final[design_id] == row
    serial = run_named_sweep("optf", "static", varies, tmp_path / "serial.csv", workers=0)
    fields = serial.fields
    pd.testing.assert_frame_equal(result.frame[fields], serial.frame[fields], check_exact=True)


@pytest.mark.parametrize("retries", [2, 0])
def test_result_that_cannot_be_fetched_is_submitted_again(tmp_path, monkeypatch, retries):
    """A task that finished but whose result cannot be fetched (what a worker that dies
    between the two looks like when Dask's own rescheduling gives up): submitted again up
    to ``retries`` times, then its designs are failed with the message."""
    from distributed import Future, LocalCluster

    fetch = Future.result
    calls: list[str] = []

    def lossy(self, *args, **kwargs):
        calls.append(self.key)
        if "-design-2-" in self.key and "-again" not in self.key:  # design 2, first time
            raise OSError("gather failed")
        return fetch(self, *args, **kwargs)

    monkeypatch.setattr(Future, "result", lossy)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False) as cluster:
        result = run_named_sweep(
            "optf",
            "static",
            ["k=0.5:1.5:4"],
            tmp_path / "lost.csv",
            scheduler=cluster.scheduler_address,
            batch_size=1,
            retries=retries,
        )
    again = [key for key in calls if "-design-2-again" in key]
    frame = result.frame.set_index("design_id")
    if retries:
        assert len(again) == 1 and result.failed == 0 and result.complete
        serial = run_named_sweep("optf", "static", ["k=0.5:1.5:4"], tmp_path / "s.csv", workers=0)
        pd.testing.assert_frame_equal(result.frame, serial.frame, check_exact=True)
    else:
        assert again == [] and result.failed == 1
        assert frame.loc[2, "error"] == "OSError: gather failed"
        assert (frame.drop(index=2)["status"] == "ok").all()


def test_design_that_kills_its_worker_is_reported_failed(tmp_path):
    """A design that crashes its worker process: KilledWorker, reported failed; others ok."""
    import dask
    from distributed import LocalCluster

    settings = {
        "distributed.scheduler.allowed-failures": 0,  # give up on the first crash
        "distributed.scheduler.worker-saturation": 1.0,  # nothing else queued on the victim
    }
    with (
        dask.config.set(settings),
        LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
    ):
        result = run_named_sweep(
            "optf",
            "test-crash",
            ["k=0.5:1.5:5"],
            tmp_path / "crash.csv",
            scheduler=cluster.scheduler_address,
            batch_size=1,
        )
    frame = result.frame.set_index("design_id")
    crashed = frame[frame["k"] > 1.21]
    assert len(crashed) == 2 and (crashed["status"] == "failed").all()
    assert crashed["error"].str.startswith("KilledWorker").all()
    assert (frame[frame["k"] < 1.21]["status"] == "ok").all() and result.failed == 2


# --- (c) resume after an interruption ---------------------------------------------------


def test_resume_computes_only_the_missing_designs(tmp_path):
    varies = ["k=0.5:1.5:4", "Fseal=0:2:5"]
    run_named_sweep("optf", "static", varies, tmp_path / "ref.csv", workers=0)
    out = tmp_path / "run.csv"

    def interrupt(done: int, total: int) -> None:
        if done == 7:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_named_sweep("optf", "static", varies, out, workers=0, progress=interrupt)
    assert len(sweep.read_table(out).rows) == 7
    with open(out, "a") as fh:  # a line cut short by a kill -9 during the write
        fh.write("12,1.1666666666666665,0.")
    meta = sweep.load_result(out).meta
    assert meta["status"] == "running"

    with pytest.raises(ParameterError, match="results file exists and is not empty"):
        run_named_sweep("optf", "static", varies, out, workers=0)
    with pytest.raises(ParameterError, match="cannot resume: the varies differ from"):
        run_named_sweep("optf", "static", ["k=0.5:1.5:4", "Fseal=0:2:6"], out, resume=True)
    with pytest.raises(ParameterError, match="cannot resume: the objective differs"):
        run_named_sweep("optf", "test-slow", varies, out, resume=True)
    with pytest.raises(ParameterError, match="cannot resume: the parameter set differs"):
        run_named_sweep("optt", "static", varies, out, resume=True)

    calls: list[int] = []
    resumed = run_named_sweep(
        "optf", "static", varies, out, workers=0, resume=True, progress=lambda d, t: calls.append(d)
    )
    assert resumed.skipped == 7 and resumed.computed == 20 - 7 and len(calls) == 13
    assert calls[0] == 8 and calls[-1] == 20
    assert out.read_bytes() == (tmp_path / "ref.csv").read_bytes()
    again = run_named_sweep("optf", "static", varies, out, workers=0, resume=True)
    assert again.computed == 0 and again.skipped == 20


def test_resume_recomputes_failed_designs(tmp_path):
    out = tmp_path / "r.csv"
    markers = tmp_path / "m"
    markers.mkdir()
    opts = {"marker_dir": str(markers)}
    first = run_named_sweep(
        "optf", "test-transient", ["k=1:2:4"], out, workers=0, retries=0, options=opts
    )
    assert first.failed == 4
    second = run_named_sweep(
        "optf",
        "test-transient",
        ["k=1:2:4"],
        out,
        workers=0,
        retries=0,
        options=opts,
        resume=True,
    )
    assert second.failed == 0 and second.computed == 4 and second.skipped == 0


def test_plot_landscape(tmp_path):
    result = run_named_sweep(
        "optf", "static", ["k=0.5:1.5:6", "V0=1:1.5:4"], tmp_path / "p.csv", workers=0
    )
    xs, ys, z = result.grid("k", "V0")
    assert z.shape == (4, 6) and z[0, 0] == result.frame["natural_frequency_hz"].iloc[0]
    ax = result.plot("k", "V0")
    assert ax.get_xlabel() == "k factor [-]" and ax.get_ylabel() == "V0 factor [-]"
    with pytest.raises(ParameterError, match="Fseal: not a varied key"):
        result.plot("k", "Fseal")


# --- (e) the command line ---------------------------------------------------------------


def test_cli_sweep_runs(tmp_path, capsys):
    out = tmp_path / "cli.csv"
    args = ["sweep", "optf", "--objective", "static", "--vary", "k=0.5:1.5:3"]
    assert cli.main([*args, "--vary", "V0=1:1.2:2", "--workers", "0", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert f"results: {out} (6 designs: 6 ok, 0 failed; computed 6, reused 0" in printed
    assert sweep.load_result(out).frame.shape[0] == 6
    assert cli.main(["sweep", "--list-objectives"]) == 0
    assert "static: " in capsys.readouterr().out


@pytest.mark.parametrize(
    ("extra", "fragment"),
    [
        (["--objective", "nope"], "nope: unknown objective; registered objectives:"),
        (["--vary", "k=0.5:1.5"], "k: --vary needs KEY=LO:HI:N"),
        (["--vary", "k=0.5:1.5:0"], "k: LO:HI:N needs an integer N >= 1"),
        (["--vary", "wheel=1:2:3"], "wheel: unknown design factor or parameter key"),
        (
            ["--vary", "k=1:2:2", "--vary", "spring_rate_N_per_m=1:2:2"],
            "spring_rate_N_per_m: sets spring_rate_N_per_m, which k already sets",
        ),
        (["--workers", "-1"], "--workers: must be an integer >= 0"),
        (["--scheduler", "tcp://127.0.0.1:1"], "not allowed with argument"),
        (["--set", "mass_kg=-1"], "mass_kg: must be > 0"),
        (["--option", "delay=1"], "static: bad objective options"),
        (["--batch-size", "0"], "--batch-size: must be an integer >= 1"),
    ],
)
def test_cli_errors_are_one_line_exit_2(tmp_path, capsys, extra, fragment):
    out = tmp_path / "never.csv"
    base = {"--objective": "static", "--vary": "k=0.5:1.5:3", "--workers": "0"}
    for flag in extra[::2]:
        base.pop(flag, None)
    argv = ["sweep", "optf", "--out", str(out), *extra]
    for flag, value in base.items():
        argv += [flag, value]
    assert cli.main(argv) == 2
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert captured.out == "" and len(lines) == 1 and "Traceback" not in captured.err
    assert fragment in lines[0], lines[0]
    assert not out.exists() and not sweep.meta_path_for(out).exists()  # nothing written


def test_cli_refuses_to_overwrite_and_unknown_set(tmp_path, capsys):
    out = tmp_path / "x.csv"
    argv = ["sweep", "optf", "--objective", "static", "--vary", "k=1:2:2", "--workers", "0"]
    assert cli.main([*argv, "--out", str(out)]) == 0
    before = out.read_bytes()
    capsys.readouterr()
    assert cli.main([*argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{out}: results file exists and is not empty" in err[0]
    assert out.read_bytes() == before
    out.write_text("mine\n")
    assert cli.main([*argv, "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"{out}: not a sweep results file" in err[0]
    assert out.read_text() == "mine\n"
    assert cli.main(["sweep", "nope", *argv[2:], "--out", str(tmp_path / "y.csv")]) == 2
    assert "nope: unknown parameter set" in capsys.readouterr().err
    assert cli.main(["sweep", "optf", "--objective", "static"]) == 2
    err = capsys.readouterr().err
    assert "required: --vary, --out" in err and len(err.strip().splitlines()) == 1


def test_sweep_process_killed_then_resumed(tmp_path):
    """kill -9 of the sweep itself: the finished rows stay, a resume completes the grid."""
    import subprocess
    import sys
    import time

    out = tmp_path / "killed.csv"
    varies = ["k=0.5:1.5:6", "V0=1:1.2:4"]
    code = (
        f"import sys; sys.path.insert(0, {str(Path(__file__).parent)!r})\n"
        "from support import sweep_evaluators\n"
        "from suspension_lib.cli.objectives import run_named_sweep\n"
        f"run_named_sweep('optf', 'test-slow', {varies!r}, {str(out)!r}, workers=0,\n"
        "                options={'delay_s': 0.05})\n"
    )
    proc = subprocess.Popen([sys.executable, "-c", code])
    deadline = time.monotonic() + 30
    try:
        while time.monotonic() < deadline:
            if out.is_file() and len(out.read_bytes().splitlines()) > 7:  # identity, header
                break
            time.sleep(0.01)
        proc.send_signal(signal.SIGKILL)
    finally:
        proc.wait(timeout=30)
    before = sweep.read_table(out).rows
    assert 5 <= len(before) < 24
    with pytest.raises(ParameterError, match="objective options differ from"):
        run_named_sweep(
            "optf", "test-slow", varies, out, workers=0, resume=True, options={"delay_s": 0.0}
        )
    resumed = run_named_sweep(
        "optf", "test-slow", varies, out, workers=0, resume=True, options={"delay_s": 0.05}
    )
    assert resumed.skipped == len(before) and resumed.computed == 24 - len(before)
    final = sweep.read_table(out).rows
    assert all(final[i] == row for i, row in before.items())
    reference = run_named_sweep("optf", "static", varies, tmp_path / "ref.csv", workers=0)
    fields = reference.fields
    pd.testing.assert_frame_equal(resumed.frame[fields], reference.frame[fields], check_exact=True)
