"""Sweeps that cannot mix up or lose results (issue 11): the identity line of a results file,
resumes checked against the rows, interrupted starts, option and output checks before any
work, grid caps, exit statuses (2: bad input, 1: runtime failure or every design failed)."""

from __future__ import annotations

import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from support import sweep_evaluators  # noqa: F401 - registers test-*

from suspension_lib import sweep
from suspension_lib.cli import main as cli
from suspension_lib.cli import sweep as sweep_command
from suspension_lib.cli.objectives import run_named_sweep
from suspension_lib.params import ParameterError
from suspension_lib.sweep import executor, journal

TESTS = Path(__file__).resolve().parent


@pytest.fixture(autouse=True)
def _workers_import_the_test_evaluators(monkeypatch):
    path = [str(TESTS), *filter(None, os.environ.get("PYTHONPATH", "").split(os.pathsep))]
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(path))


def run_cli(capsys, *argv: str) -> tuple[int, str, list[str]]:
    code = cli.main(["sweep", *argv])
    captured = capsys.readouterr()
    return code, captured.out, captured.err.strip().splitlines()


def one_line_error(err: list[str]) -> str:
    assert len(err) == 1 and "Traceback" not in err[0], err
    assert err[0].startswith("suspension: error: "), err
    return err[0]


STATIC = ["optf", "--objective", "static", "--vary", "k=0.5:1.5:3", "--workers", "0"]


# --- the identity line ------------------------------------------------------------------


def test_results_file_starts_with_its_identity(tmp_path):
    out = tmp_path / "s.csv"
    result = run_named_sweep("optf", "static", ["k=0.5:1.5:3"], out, workers=0)
    first, header = out.read_text().splitlines()[:2]
    digest = journal.identity_digest(result.meta)
    assert first == f"# suspension_lib.sweep/2 sha256={digest} objective=static set=optf"
    assert header.startswith("design_id,k,status,error,natural_frequency_hz")
    assert result.meta["sha256"] == digest and result.meta["format"] == sweep.FILE_FORMAT
    table = sweep.read_table(out)
    assert table.identity == {
        "format": "suspension_lib.sweep/2",
        "sha256": digest,
        "objective": "static",
        "set": "optf",
    }
    loaded = sweep.load_result(out)  # the data lines are unchanged
    pd.testing.assert_frame_equal(loaded.frame, result.frame, check_exact=True)
    plain = pd.read_csv(out, skiprows=1, keep_default_na=False)
    assert plain["natural_frequency_hz"].tolist() == result.frame["natural_frequency_hz"].tolist()
    # The same sweep gives the same digest; options and values change it.
    again = journal.build_meta(result_set(), "static", {}, [("k", [0.5, 1.0, 1.5])], sweep_space())
    assert journal.identity_digest(again) == digest
    assert journal.identity_digest({**again, "options": {"a": 1}}) != digest
    changed = {**again, "varies": [{**again["varies"][0], "values": [0.5, 1.0, 1.6]}]}
    assert journal.identity_digest(changed) != digest


def result_set():
    from suspension_lib import params

    return params.load("optf")


def sweep_space():
    from suspension_lib.design import factors

    return factors.FACTOR_SPACE


# --- resume checks the rows -------------------------------------------------------------


def test_frequency_rows_beside_a_time_sidecar_are_refused(tmp_path, capsys):
    """The issue's case: a U_f file beside the sidecar of a U_t sweep ("computed 0, reused
    100", U_f rows kept as U_t) is refused; the U_f sweep itself still resumes."""
    varies = ["k=0.9:1.1:2"]
    freq, time_ = tmp_path / "uf.csv", tmp_path / "ut.csv"
    run_named_sweep("optf", "frequency", varies, freq, workers=0)
    run_named_sweep("optf", "time", varies, time_, workers=0)
    mixed = tmp_path / "mixed.csv"
    shutil.copy(freq, mixed)
    shutil.copy(sweep.meta_path_for(time_), sweep.meta_path_for(mixed))
    before = mixed.read_bytes()

    with pytest.raises(ParameterError, match="cannot resume: its rows belong to another sweep"):
        run_named_sweep("optf", "time", varies, mixed, workers=0, resume=True)
    code, out, err = run_cli(
        capsys, "optf", "--objective", "time", "--vary", varies[0], "--workers", "0",
        "--out", str(mixed), "--resume",
    )  # fmt: skip
    line = one_line_error(err)
    assert code == 2 and out == ""
    assert "its rows belong to another sweep (objective 'frequency' on set 'optf'" in line
    assert mixed.read_bytes() == before  # nothing touched

    # The rows are U_f's: resuming the U_f sweep is right, whatever sidecar sits beside.
    resumed = run_named_sweep("optf", "frequency", varies, mixed, workers=0, resume=True)
    assert resumed.computed == 0 and resumed.skipped == 2
    assert mixed.read_bytes() == freq.read_bytes()
    assert json.loads(sweep.meta_path_for(mixed).read_text())["objective"] == "frequency"


def test_foreign_rows_without_a_sidecar_are_refused(tmp_path):
    out = tmp_path / "r.csv"
    run_named_sweep("optf", "static", ["k=0.5:1.5:3"], out, workers=0)
    sweep.meta_path_for(out).unlink()
    with pytest.raises(ParameterError, match="objective 'static' on set 'optf'.*this one: 'test"):
        run_named_sweep("optf", "test-relative", ["k=0.5:1.5:3"], out, workers=0, resume=True)
    # The same sweep resumes without its sidecar: the file says whose rows it holds.
    again = run_named_sweep("optf", "static", ["k=0.5:1.5:3"], out, workers=0, resume=True)
    assert again.skipped == 3 and sweep.meta_path_for(out).is_file()


def test_sidecar_of_the_rows_says_what_differs(tmp_path):
    out = tmp_path / "r.csv"
    run_named_sweep("optf", "static", ["k=0.5:1.5:3"], out, workers=0)
    with pytest.raises(ParameterError, match="cannot resume: the varies differ from"):
        run_named_sweep("optf", "static", ["k=0.5:1.5:4"], out, workers=0, resume=True)
    with pytest.raises(ParameterError, match="cannot resume: the parameter set differs"):
        run_named_sweep("optt", "static", ["k=0.5:1.5:3"], out, workers=0, resume=True)


def test_old_format_file_with_rows_is_refused_in_one_line(tmp_path, capsys):
    out = tmp_path / "old.csv"
    run_named_sweep("optf", "static", ["k=0.5:1.5:3"], out, workers=0)
    lines = out.read_text().splitlines(keepends=True)
    out.write_text("".join(lines[1:]))  # a file of format 1: no identity line
    code, printed, err = run_cli(capsys, *STATIC, "--out", str(out), "--resume")
    line = one_line_error(err)
    assert code == 2 and printed == ""
    assert "cannot resume: the file has no identity line (format 1" in line
    assert out.read_text() == "".join(lines[1:])
    code, _, err = run_cli(capsys, *STATIC, "--out", str(out))  # and no overwrite either
    assert code == 2 and "results file exists and is not empty (3 designs)" in one_line_error(err)


@pytest.mark.parametrize(
    "content",
    [
        "design_id,k,status,error\n",  # format 1, header only (the lost scheduler's file)
        "# suspension_lib.sweep/2 sha256=00 objective=time set=optt\n",  # no header yet
        "# suspension_lib.sweep/2 sha256=00 objective=time set=optt\ndesign_id,k,status,error\n",
        "design_id,k,status,error,natural_frequency_hz\n3,1.5,o",  # a row cut short
    ],
)
@pytest.mark.parametrize("resume", [False, True])
def test_interrupted_start_does_not_block_a_rerun(tmp_path, capsys, content, resume):
    out = tmp_path / "start.csv"
    out.write_text(content)
    code, printed, err = run_cli(
        capsys, *STATIC, "--out", str(out), *(["--resume"] if resume else [])
    )
    assert code == 0 and err == [], err
    assert "(3 designs: 3 ok, 0 failed; computed 3, reused 0" in printed
    assert sweep.read_table(out).identity["objective"] == "static"


def test_a_file_that_is_not_a_sweep_is_never_overwritten(tmp_path, capsys):
    out = tmp_path / "notes.csv"
    out.write_text("mine\n")
    for extra in ([], ["--resume"]):
        code, _, err = run_cli(capsys, *STATIC, "--out", str(out), *extra)
        assert code == 2 and "not a sweep results file" in one_line_error(err)
    assert out.read_text() == "mine\n"


# --- checked before any work ------------------------------------------------------------


def test_unknown_option_value_is_refused_before_any_work(tmp_path, capsys):
    out = tmp_path / "uf.csv"
    code, printed, err = run_cli(
        capsys, "optf", "--objective", "frequency", "--vary", "k=0.5:1.5:3", "--workers", "0",
        "--out", str(out), "--option", "stick=zzz",
    )  # fmt: skip
    line = one_line_error(err)
    assert code == 2 and printed == ""
    assert 'frequency: the objective options {"stick": "zzz"} fail at the set' in line
    assert "stick: must be one of thesis, karnopp (got 'zzz')" in line
    assert not out.exists() and not sweep.meta_path_for(out).exists()
    code, _, err = run_cli(
        capsys, "optf", "--objective", "stochastic", "--vary", "k=0.5:1.5:3", "--workers", "0",
        "--out", str(out), "--option", "method=XYZ",
    )  # fmt: skip
    assert code == 2 and "method: must be one of" in one_line_error(err)
    assert not out.exists()


def test_option_check_does_not_blame_options_for_a_failing_design(tmp_path):
    """When the set's own design fails without the options too, the design is at fault:
    the sweep runs and each design reports its own result."""
    calls: list[dict] = []

    def picky(system, scale: float = 1.0):
        calls.append({"scale": scale})
        raise ValueError("this design is broken")

    result = sweep.run_sweep(
        "optf", picky, ["mass_kg=20:30:2"], tmp_path / "p.csv", workers=0,
        options={"scale": 2.0}, check_options=True, retries=0,
    )  # fmt: skip
    assert result.failed == 2 and calls[:2] == [{"scale": 2.0}, {"scale": 1.0}]
    with pytest.raises(ParameterError, match="fail at the set's own design"):
        sweep.run_sweep(
            "optf", sweep_evaluators.flaky, ["mass_kg=20:30:2"], tmp_path / "q.csv",
            workers=0, options={"fail_above_N_per_m": 1.0}, check_options=True,
        )  # fmt: skip
    assert not (tmp_path / "q.csv").exists()


@pytest.mark.parametrize(
    ("target", "fragment"),
    [
        ("{tmp}", "--out is a folder; give a file name"),
        ("{tmp}/file.txt/r.csv", "file.txt is a file, not a folder"),
        ("{tmp}/file.txt/deeper/r.csv", "file.txt is a file, not a folder"),
        ("/proc/sweep-test.csv", "cannot write there"),
        ("/proc/missing/sweep-test.csv", "cannot write there"),
        ("/dev/null", "not a regular file"),
    ],
)
def test_out_that_cannot_be_written_is_one_line_exit_2(tmp_path, capsys, target, fragment):
    (tmp_path / "file.txt").write_text("x")
    out = target.format(tmp=tmp_path)
    code, printed, err = run_cli(capsys, *STATIC, "--out", out)
    assert code == 2 and printed == "" and fragment in one_line_error(err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file.txt"]  # nothing written


def test_missing_folders_of_out_are_made(tmp_path, capsys):
    out = tmp_path / "runs" / "uf" / "s.csv"
    code, _, err = run_cli(capsys, *STATIC, "--out", str(out))
    assert code == 0 and err == [] and sweep.load_result(out).complete


@pytest.mark.parametrize(
    ("varies", "extra", "fragment"),
    [
        (["k=0.5:1.5:1000000000"], [], "k: N = 1000000000 points is more than 100000"),
        (["k=0.5:1.5:400", "V0=1:2:400"], [], "sweep: 160000 cases is more than 100000"),
        (["k=0.5:1.5:4", "V0=1:2:3"], ["--max-cases", "10"], "sweep: 12 cases is more than 10"),
        (["k=0.5:1.5:20"], ["--max-cases", "10"], "k: N = 20 points is more than 10"),
        (["k=0.5:1.5:3"], ["--max-cases", "0"], "--max-cases: must be an integer >= 1"),
    ],
)
def test_grid_size_is_capped(tmp_path, capsys, varies, extra, fragment):
    out = tmp_path / "big.csv"
    argv = ["optf", "--objective", "static", "--workers", "0", "--out", str(out), *extra]
    start = time.perf_counter()
    code, _, err = run_cli(capsys, *argv, *(a for v in varies for a in ("--vary", v)))
    assert code == 2 and fragment in one_line_error(err)
    assert time.perf_counter() - start < 5 and not out.exists()
    code, _, _ = run_cli(capsys, *STATIC, "--out", str(tmp_path / "ok.csv"), "--max-cases", "3")
    assert code == 0


# --- exit statuses at run time ----------------------------------------------------------


def test_every_design_failed_exits_1_with_a_summary(tmp_path, capsys):
    out = tmp_path / "bad.csv"
    code, printed, err = run_cli(
        capsys, "optf", "--objective", "static", "--vary", "V0=0.5:0.85:3", "--workers", "0",
        "--out", str(out),
    )  # fmt: skip
    line = one_line_error(err)
    assert code == 1 and "every design failed (3 of 3; the first: ParameterError:" in line
    assert "(3 designs: 0 ok, 3 failed" in printed  # the file and its rows are there
    assert sweep.load_result(out).failed == 3
    code, printed, err = run_cli(  # some failed, some not: exit 0, the failures listed
        capsys, "optf", "--objective", "static", "--vary", "V0=0.5:1.2:3", "--workers", "0",
        "--out", str(tmp_path / "some.csv"),
    )  # fmt: skip
    assert code == 0 and err == [] and "failed: design 0" in printed


def closed_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_no_scheduler_exits_1_and_writes_nothing(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(executor, "SCHEDULER_TIMEOUT_S", 0.5)  # nothing listens: refused
    out = tmp_path / "lost.csv"
    argv = ["optf", "--objective", "static", "--vary", "k=0.5:1.5:3", "--out", str(out)]
    start = time.perf_counter()
    code, printed, err = run_cli(capsys, *argv, "--scheduler", f"tcp://127.0.0.1:{closed_port()}")
    line = one_line_error(err)
    assert code == 1 and printed == "" and time.perf_counter() - start < 30
    assert "--scheduler: cannot connect to tcp://127.0.0.1:" in line
    assert not out.exists() and not sweep.meta_path_for(out).exists()  # no header-only file
    code, _, _ = run_cli(capsys, *argv, "--workers", "0")  # the rerun is not blocked
    assert code == 0
    argv[-1] = str(tmp_path / "other.csv")
    code, _, err = run_cli(capsys, *argv, "--scheduler", "nonsense://x")
    assert code == 2 and "--scheduler: nonsense://x" in one_line_error(err)


SCHEDULER = """
import time
from distributed import LocalCluster
cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tcp://",
                       host="127.0.0.1", dashboard_address=None)
print(cluster.scheduler_address, flush=True)
time.sleep(120)
"""


def test_scheduler_dying_mid_run_keeps_the_rows_and_resume_completes(tmp_path):
    """kill -9 of the scheduler (and its worker) mid-sweep: ExecutionError, the finished rows
    are in the file, a resume computes the rest and gives the serial results."""
    out = tmp_path / "died.csv"
    varies = ["k=0.5:1.5:30"]
    proc = subprocess.Popen(
        [sys.executable, "-c", SCHEDULER], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
        text=True,
    )  # fmt: skip
    try:
        address = proc.stdout.readline().strip()
        assert address.startswith("tcp://127.0.0.1:"), address

        def kill_scheduler(done: int, total: int) -> None:
            if done == 4:
                os.kill(proc.pid, signal.SIGKILL)

        start = time.perf_counter()
        with pytest.raises(sweep.ExecutionError, match="rerun with --resume"):
            run_named_sweep(
                "optf", "test-slow", varies, out, scheduler=address, batch_size=1,
                options={"delay_s": 0.05}, progress=kill_scheduler,
            )  # fmt: skip
        assert time.perf_counter() - start < 60
    finally:
        proc.kill()
        proc.wait(timeout=30)
    before = sweep.read_table(out).rows
    assert 4 <= len(before) < 30 and all(r["status"] == "ok" for r in before.values())
    resumed = run_named_sweep(
        "optf", "test-slow", varies, out, workers=0, resume=True, options={"delay_s": 0.05}
    )
    assert resumed.skipped == len(before) and resumed.complete and resumed.failed == 0
    reference = run_named_sweep("optf", "static", varies, tmp_path / "ref.csv", workers=0)
    fields = reference.fields
    pd.testing.assert_frame_equal(resumed.frame[fields], reference.frame[fields], check_exact=True)


# --- progress ---------------------------------------------------------------------------


def test_progress_bar_only_on_a_terminal(tmp_path, capsys, monkeypatch):
    code, _, err = run_cli(capsys, *STATIC, "--out", str(tmp_path / "a.csv"))
    assert code == 0 and err == []  # stderr is not a terminal here: no bar
    monkeypatch.setattr(sweep_command, "_progress", lambda: True)
    code, _, err = run_cli(capsys, *STATIC, "--out", str(tmp_path / "b.csv"))
    assert code == 0 and any("sweep static" in line and "3/3" in line for line in err), err
