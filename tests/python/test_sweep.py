"""Parameter studies on Dask (fmu_scripts/sweep.py).

A 2-worker LocalCluster runs a small speed sweep with one invalid case; its Parquet
results equal the same cases run serially, bit for bit; the invalid case is reported as
failed with the FMU's message; a rerun skips the cases already done.
Run: bash fmu_scripts/test_python.sh (or .venv/bin/python -m pytest tests/python/test_sweep.py
from the repository root).
"""

import importlib
import math

import numpy as np
import pandas as pd
import pytest

from fmu_scripts import sweep

STUDY = {
    "name": "ci",
    "design": "grid",
    "horizon": 0.05,
    "output_interval": 2e-4,
    "settle": 0.02,
    "fixed": {"input_torque": 126.0},
    "parameters": {"input_speed": {"values": [3000, 6000, 9000, 12000]}},
    "cases": [{"input_speed": 6000, "shaft.radius": -1}],  # invalid: refused at initialization
}


@pytest.fixture(scope="module")
def serial(fmu_path, tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    df, executed, _ = sweep.run_study(STUDY, fmu_path, out, serial=True, progress=False)
    return df, executed, out


@pytest.fixture(scope="module")
def client():
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as c:
        yield c


def worker_runs(client):
    """Cases run_case has executed in each worker process (where Dask imported it as
    fmu_scripts.sweep to unpickle the tasks by reference)."""
    return sum(client.run(lambda: len(importlib.import_module("fmu_scripts.sweep").EXECUTED)).values())


def test_case_list_is_reproducible():
    mc = {"name": "mc", "design": "random", "samples": 6, "seed": 7, "horizon": 0.1,
          "parameters": {"unbalance1.mass": {"uniform": [0.1, 0.3]},
                         "bearing.kyy": {"loguniform": ["1e8", "4e8"]},
                         "unbalance1.eccentricity": {"normal": [0.02, 0.002]},
                         "gear.face_width": {"values": [0.02, 0.03]}}}
    a, b = sweep.make_cases(sweep.normalize_study(mc)), sweep.make_cases(sweep.normalize_study(mc))
    assert a == b and [c["case_id"] for c in a] == list(range(6))
    assert len({c["case_key"] for c in a}) == 6
    for c in a:
        v = c["values"]
        assert 0.1 <= v["unbalance1.mass"] <= 0.3 and 1e8 <= v["bearing.kyy"] <= 4e8
        assert v["gear.face_width"] in (0.02, 0.03)
    other = sweep.make_cases(sweep.normalize_study(mc | {"seed": 8}))
    assert [c["case_key"] for c in other] != [c["case_key"] for c in a]
    grid = sweep.make_cases(sweep.normalize_study(STUDY))
    assert [c["values"]["input_speed"] for c in grid] == [3000.0, 6000.0, 9000.0, 12000.0, 6000.0]
    # The key depends on the values and the simulation settings, not on the case's position.
    longer = sweep.make_cases(sweep.normalize_study(STUDY | {"horizon": 0.06}))
    assert grid[0]["case_key"] != longer[0]["case_key"]


def test_spectral_line_amplitude():
    """The line columns of a case on a synthetic record: at 15,000 rpm 1X is 250 Hz; the
    study's lines (1X, mesh, 24X) are fitted together, hence exactly; 24X = 6000 Hz is
    above Nyquist (5000 Hz)."""
    dt = 1e-4
    t = np.arange(2000) * dt
    res = np.zeros(len(t), dtype=[(n, float) for n in ["time", "gear1.y", "gear1.z",
                                                       *sweep.STRESS, sweep.SAFETY]])
    res["time"] = t
    res["gear1.y"] = 3e-5 * np.sin(2 * np.pi * 250.0 * t) + 1e-6 * np.sin(2 * np.pi * 2000.0 * t) + 1e-3
    res["gear1.z"] = 2e-5 * np.cos(2 * np.pi * 250.0 * t + 1.0) + 4e-3
    study = sweep.normalize_study({"horizon": 0.2, "spectral": {
        "signals": ["gear1.y", "gear1.z"], "lines": {"1X": 1, "mesh": "mesh", "24X": 24}}})
    out = sweep.summarize(res, sweep.sim_settings(study), {"input_speed": 15000.0}, 2000.0)
    assert out["line.1X.freq"] == 250.0 and out["line.mesh.freq"] == 2000.0
    assert out["line.1X.gear1.y"] == pytest.approx(3e-5, rel=1e-9)
    assert out["line.mesh.gear1.y"] == pytest.approx(1e-6, rel=1e-9)
    assert out["line.1X.gear1.z"] == pytest.approx(2e-5, rel=1e-9)
    assert out["line.mesh.gear1.z"] < 1e-9 * 2e-5
    assert math.isnan(out["line.24X.gear1.y"]) and math.isnan(out["line.24X.gear1.z"])


def test_serial_sweep_summaries(serial):
    df, executed, out = serial
    assert len(df) == 5 and len(executed) == 5
    assert list(df["case_id"]) == list(range(5))
    ok = df[df["status"] == "ok"]
    assert len(ok) == 4
    assert np.all(ok["orbit.peak"] > 0) and np.all(np.isfinite(ok["gear1.y.rms"]))
    assert np.all(ok["stress.safety_factor.min"] > 1.0)
    for name in sweep.STRESS:
        assert np.all(ok[f"{name}.peak"] > 0), name
    # von Mises <= Tresca for any stress state.
    assert np.all(ok["stress.von_mises_max.peak"] <= ok["stress.tresca_max.peak"] * (1 + 1e-12))
    assert np.allclose(ok["line.mesh.freq"], 17 * ok["input_speed"] / 60)
    assert np.allclose(ok["line.1X.freq"], ok["input_speed"] / 60)
    assert np.all(ok["line.1X.gear1.y"] > 0)
    assert (out / "results.parquet").is_file()
    files = sweep.plot(df, sweep.normalize_study(STUDY), out)
    assert [f.name for f in files] == ["critical_speed_map.png"] and files[0].stat().st_size > 0


def test_invalid_case_is_reported_failed(serial):
    df = serial[0]
    bad = df[df["status"] == "failed"]
    assert list(bad["case_id"]) == [4]
    row = bad.iloc[0]
    assert row["shaft.radius"] == -1.0 and row["input_speed"] == 6000.0
    assert "fmi2ExitInitializationMode" in row["error"]
    assert "shaft.radius = -1: must be positive" in row["error"]
    assert "shaft.radius" in row["log"]
    assert math.isnan(row["orbit.peak"])


def test_cluster_equals_serial_bit_for_bit(serial, client, fmu_path, tmp_path):
    df_serial = serial[0]
    df, executed, _ = sweep.run_study(STUDY, fmu_path, tmp_path, client=client, progress=False)
    assert len(executed) == 5
    assert worker_runs(client) == 5
    # The returned frame is the one read back from Parquet; compare files and frames exactly.
    pd.testing.assert_frame_equal(df, df_serial, check_exact=True)
    assert df.equals(pd.read_parquet(serial[2] / "results.parquet"))
    num = df_serial.select_dtypes("number").to_numpy()
    assert np.array_equal(df.select_dtypes("number").to_numpy().view(np.uint64), num.view(np.uint64))

    # Resume: only the failed case runs again; the finished ones cause no FMU call.
    df2, executed2, _ = sweep.run_study(STUDY, fmu_path, tmp_path, client=client, progress=False)
    invalid_key = df_serial.loc[df_serial["status"] == "failed", "case_key"].tolist()
    assert executed2 == invalid_key
    assert worker_runs(client) == 6
    pd.testing.assert_frame_equal(df2, df_serial, check_exact=True)


def test_serial_resume_skips_finished_cases(serial, fmu_path):
    df, _, out = serial
    before = len(sweep.EXECUTED)
    # One more speed: the four finished cases are skipped, the new one and the failed one run.
    more = STUDY | {"parameters": {"input_speed": {"values": [3000, 6000, 9000, 12000, 4500]}}}
    df2, executed, _ = sweep.run_study(more, fmu_path, out, serial=True, progress=False)
    assert len(executed) == 2 and len(sweep.EXECUTED) == before + 2
    assert len(df2) == 6 and list(df2["case_id"]) == list(range(6))
    assert df2.loc[df2["input_speed"] == 4500.0, "status"].tolist() == ["ok"]
    same = df2[df2["input_speed"].isin([3000.0, 9000.0, 12000.0])].reset_index(drop=True)
    ref = df[df["input_speed"].isin([3000.0, 9000.0, 12000.0])].reset_index(drop=True)
    pd.testing.assert_frame_equal(same, ref, check_exact=True)
