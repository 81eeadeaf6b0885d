"""Trustworthy inputs and outputs of the ``suspension`` command (issue: no silent Infinity, no
impossible result without a flag): strict JSON, warnings, exit statuses, one-line errors."""

from __future__ import annotations

import json
import math
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension_lib.cli.main import main


def run(capsys, *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out = capsys.readouterr()
    return code, out.out, out.err


def strict_json(text: str) -> dict:
    """Parse JSON refusing NaN and Infinity (Python's json accepts them by default)."""

    def refuse(token: str) -> float:
        raise AssertionError(f"non-strict JSON token {token}")

    return json.loads(text, parse_constant=refuse)


def one_line_error(code: int, out: str, err: str, status: int = 2) -> str:
    assert code == status, err
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


STEADY = ["simulate", "steady-state", "optf", "--amplitude-mm", "12.7", "--frequency-hz", "1.5"]


def test_steady_state_json_is_strict_and_reports_max_z(capsys):
    code, out, err = run(capsys, *STEADY, "--json")
    assert code == 0, err
    doc = strict_json(out)
    assert doc["warnings"] == []
    assert 0 < doc["max_abs_relative_displacement_m"] < doc["max_travel_m"]


@pytest.mark.parametrize(
    ("changes", "fragment"),
    [
        (["--set", "mass_kg=28800"], "grams typed as kg"),
        (["--set", "spring_rate_N_per_m=1e300"], "spring_rate_N_per_m"),
        (["--set", "mass_kg=1e308"], "mass_kg"),
    ],
)
def test_implausible_values_run_with_a_warning_and_strict_json(capsys, changes, fragment):
    code, out, err = run(capsys, *STEADY, *changes, "--json", "--allow-unconverged")
    assert code == 0, err
    doc = strict_json(out)
    assert any(fragment in w for w in doc["warnings"])
    assert fragment in err


def test_unconverged_exits_1_unless_allowed(capsys):
    args = ["simulate", "steady-state", "optf", "--amplitude-mm", "12.7", "--frequency-hz", "150"]
    code, out, err = run(capsys, *args, "--json")
    assert code == 1
    doc = strict_json(out)
    assert doc["converged"] is False
    assert any(w.startswith("not converged") for w in doc["warnings"])
    assert run(capsys, *args, "--json", "--allow-unconverged")[0] == 0


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--amplitude-mm", "12700", "--frequency-hz", "1.5"], "beyond the travel"),
        (["--amplitude-mm", "12.7", "--frequency-hz", "1e6"], "above 200 Hz"),
        (["--amplitude-mm", "nan", "--frequency-hz", "1.5"], "finite"),
        (["--amplitude-mm", "inf", "--frequency-hz", "1.5"], "finite"),
    ],
)
def test_excitations_the_numerics_cannot_handle_are_refused(capsys, args, fragment):
    line = one_line_error(*run(capsys, "simulate", "steady-state", "optf", *args))
    assert fragment in line


@pytest.mark.parametrize(
    ("velocity", "mass"),
    [("6", "35"), ("8", "33.3")],
)
def test_velocity_steps_past_the_travel_carry_a_warning(capsys, velocity, mass):
    code, out, err = run(capsys, "simulate", "step", "optt", "--velocity-m-s", velocity,
                         "--set", f"mass_kg={mass}", "--json")  # fmt: skip
    assert code == 0, err
    doc = strict_json(out)
    assert doc["max_travel_m"] > doc["travel_limit_m"]
    assert any(w.startswith("travel:") for w in doc["warnings"])


def test_a_huge_step_reports_the_exhausted_air_column(capsys):
    code, out, err = run(capsys, "simulate", "step", "optt", "--velocity-m-s", "1000", "--json")
    assert code == 0, err
    doc = strict_json(out)
    assert any(w.startswith("air volume exhausted") for w in doc["warnings"])


@pytest.mark.parametrize(
    ("grid", "fragment"),
    [
        ("nan:2:3", "LO must be finite"),
        ("0.5:20:3:4", "3 parts"),
        ("0.5:20:1", "N = 1"),
        ("0.5:20:x", "integer N"),
        ("0.5:20:1000000000", "--max-cases"),
    ],
)
def test_malformed_ranges_say_what_is_wrong(capsys, grid, fragment):
    line = one_line_error(*run(capsys, "simulate", "surface", "optf", "--amplitudes-mm",
                               "6.35:25.4:4", "--frequencies-hz", grid))  # fmt: skip
    assert fragment in line


def test_a_negative_range_explains_the_equals_form(capsys):
    line = one_line_error(*run(capsys, "simulate", "surface", "optf", "--amplitudes-mm",
                               "-1:2:3", "--frequencies-hz", "1:2:2"))  # fmt: skip
    assert "--amplitudes-mm=" in line


def test_grid_cap_can_be_raised(capsys):
    args = ["simulate", "surface", "optf", "--amplitudes-mm", "6.35:25.4:3",
            "--frequencies-hz", "1:3:3", "--json"]  # fmt: skip
    line = one_line_error(*run(capsys, *args, "--max-cases", "4"))
    assert "9 cases" in line
    code, out, _ = run(capsys, *args, "--max-cases", "9")
    assert code == 0 and len(strict_json(out)["transmissibility"]) == 3


@pytest.mark.parametrize(
    ("args", "fragment"),
    [
        (["--seed", "-1"], "--seed"),
        (["--vars", "k,k"], "given twice"),
        (["--vars", "zzz"], "not a design factor"),
        (["--max-nfev", "0"], "--max-nfev"),
    ],
)
def test_optimize_bad_input(capsys, args, fragment):
    line = one_line_error(*run(capsys, "optimize", "frequency", "optf", *args))
    assert fragment in line


def test_max_nfev_is_an_upper_bound(capsys):
    code, out, err = run(capsys, "optimize", "frequency", "optf", "--vars", "k",
                         "--max-nfev", "12", "--json")  # fmt: skip
    doc = strict_json(out)
    assert doc["nfev"] <= 12, doc


def test_a_budget_that_stops_the_search_is_a_warning(capsys):
    code, out, err = run(capsys, "optimize", "frequency", "optf", "--max-nfev", "1", "--json")
    assert code == 0, err
    doc = strict_json(out)
    assert doc["nfev"] == 0 and doc["factors"]["k"] == 1.0  # the starting design only
    assert any(w.startswith("budget: the search used all of --max-nfev 1") for w in doc["warnings"])


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs Linux /proc")
def test_curve_csv_where_no_file_can_be_created_is_one_line_exit_2(capsys):
    # /proc refuses new files even to root, for whom os.access says "writable"
    args = ["damper", "fork", "--amplitude-mm", "50", "--frequency-hz", "1"]
    line = one_line_error(*run(capsys, *args, "--curve-csv", "/proc/curve.csv"))
    assert line.endswith("/proc/curve.csv: cannot write there (No such file or directory); give "
                         "another --curve-csv")  # fmt: skip


def test_degenerate_optimum_is_flagged():
    from suspension_lib.cli.optimize import degenerate_warnings

    notes = degenerate_warnings({"k": 1e-16, "T": 0.9, "V0": 2054.0})
    assert len(notes) == 2 and all(n.startswith("degenerate optimum") for n in notes)


FINITE_OR_NOT = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True, width=64),
    st.sampled_from([0.0, -1.0, 1e-300, 1e300, 1e308, 28800.0, float("nan"), float("inf")]),
)
KEYS = st.sampled_from(
    ["mass_kg", "spring_rate_N_per_m", "seal_friction_N", "air_volume_m3", "max_travel_m",
     "quadratic_damping_compression_kg_per_m", "friction_band_m_per_s", "air_gas_constant_J"]
)  # fmt: skip


@settings(
    max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    key=KEYS,
    value=FINITE_OR_NOT,
    amplitude=FINITE_OR_NOT,
    frequency=FINITE_OR_NOT,
    command=st.sampled_from(["steady-state", "step"]),
)
def test_property_exit_0_with_strict_json_or_exit_2_with_one_line(
    capsys, key, value, amplitude, frequency, command
):
    """Random finite and non-finite values and flags: valid strict JSON (exit 0, or 1 for a
    run that did not converge), or one line on stderr with exit 2; never a traceback."""
    args = ["simulate", command, "optf", "--set", f"{key}={value!r}", "--json"]
    if command == "steady-state":
        args += ["--amplitude-mm", repr(amplitude), "--frequency-hz", repr(frequency)]
    else:
        args += ["--velocity-m-s", repr(abs(amplitude) if math.isfinite(amplitude) else amplitude)]
    code, out, err = run(capsys, *args)
    assert "Traceback" not in err
    if code == 2:
        assert out == "" and len(err.strip().splitlines()) == 1, err
    else:
        assert code in (0, 1), err
        doc = strict_json(out)
        assert isinstance(doc["warnings"], list)
        if code == 1:
            assert any(w.startswith("not converged") for w in doc["warnings"])


def test_stochastic_warns_on_its_own_values_and_on_lines_past_the_travel(capsys, tmp_path):
    """A spectrum of 1e6 (m/s²)² per line drives SM50's lines far past the travel; --set
    values are the ones checked for plausibility (they were once ignored)."""
    spectrum = tmp_path / "loud.csv"
    lines = "".join(f"{0.5 * i:g},1e6\n" for i in range(1, 41))
    spectrum.write_text("frequency_hz,ms_acceleration_m2_per_s4\n" + lines)
    args = ["stochastic", "stochastic", "--method", "SLEM", "--case", "coulomb", "--json"]
    code, out, err = run(capsys, *args, "--spectrum", str(spectrum))
    assert code == 0, err
    doc = strict_json(out)
    assert any(w.startswith("travel: max |z|") and "(SM50 lines)" in w for w in doc["warnings"])
    code, out, err = run(capsys, *args, "--spectrum", "white", "--set", "mass_kg=28800")
    assert code == 0, err
    assert any("grams typed as kg" in w for w in strict_json(out)["warnings"])
