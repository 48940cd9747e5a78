"""Parameter studies of HelicalGearRotor.fmu on Dask: speed sweeps and Monte Carlo.

    .venv/bin/python -m fmu_scripts.sweep fmu_scripts/studies/speed_sweep.yaml
    .venv/bin/python -m fmu_scripts.sweep STUDY.yaml --scheduler tcp://host:8786
    .venv/bin/python -m fmu_scripts.sweep STUDY.yaml --serial      # no Dask, same cases
(from the repository root).

A study is a YAML (or JSON) file: parameters with ranges or distributions, the design
(grid or random samples), the horizon and the summaries (see docs/studies.md#parameter-studies).
Each case runs one FMU instance through FMPy inside a Dask task (a LocalCluster with one
single-threaded worker per core unless --scheduler is given); the FMU file itself is
scattered to the workers and, on an existing cluster, this package is uploaded to them as
a zip, so any cluster that has the dependencies of fmu_scripts/requirements.txt can run it.
Results: one Parquet row per case (status "ok" or "failed", with the exception and the
FMU's log for failed ones) in OUT/results.parquet; rerunning skips the cases already there
with status "ok" (by case key, a hash of the case's start values and simulation settings).
The summaries cover t >= settle of a run that starts from the static state: with the
studies' horizons (0.05-0.3 s) that is the start transient, not the steady state (the
paper case's slowest modes decay with about 1.25 s; 6 of those would be 7.5 s per case).
The steady-state response over speed is the harmonic solution, bin harmonic_response.
Plots: OUT/critical_speed_map.png (peak orbit and peak stress vs speed) for studies that
vary input_speed, OUT/histograms.png for random (Monte Carlo) designs.
"""

from __future__ import annotations

import argparse
import atexit
import hashlib
import itertools
import json
import math
import os
import pathlib
import sys
import tempfile
import threading
import time
import zipfile

import numpy as np

from fmu_scripts.hgr.fmu import ROOT, Unpacked, rotor_fmu
from fmu_scripts.hgr.spectrum import line_phasors
from fmu_scripts.hgr.variables import SAFETY, STRESS

DEFAULT_SIGNALS = ["gear1.y", "gear1.z"]
DEFAULT_LINES = {"1X": 1.0, "mesh": "mesh"}
META = ["case_id", "case_key", "status", "error", "log"]


# ---------------------------------------------------------------------------------------
# Study file and case list
# ---------------------------------------------------------------------------------------

def _num(x):
    """A YAML scalar as a number (PyYAML reads `2e8` as a string)."""
    if isinstance(x, bool):
        raise ValueError(f"not a number: {x!r}")
    if isinstance(x, (int, float)):
        return x
    if isinstance(x, str):
        try:
            return int(x)
        except ValueError:
            return float(x)
    raise ValueError(f"not a number: {x!r}")


def _plain(x):
    """numpy scalars -> Python scalars (stable JSON, Parquet-friendly)."""
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.floating):
        return float(x)
    return x


def load_study(path) -> dict:
    path = pathlib.Path(path)
    text = path.read_text()
    if path.suffix.lower() == ".json":
        study = json.loads(text)
    else:
        import yaml

        study = yaml.safe_load(text)
    if not isinstance(study, dict):
        raise ValueError(f"{path}: a study is a mapping")
    study.setdefault("name", path.stem)
    return normalize_study(study)


def normalize_study(study: dict) -> dict:
    s = dict(study)
    s.setdefault("name", "study")
    s["design"] = s.get("design", "grid")
    if s["design"] not in ("grid", "random"):
        raise ValueError(f"design must be grid or random, not {s['design']!r}")
    s["horizon"] = float(_num(s.get("horizon", 0.3)))
    s["output_interval"] = float(_num(s.get("output_interval", 1e-4)))
    s["settle"] = float(_num(s.get("settle", 0.0)))
    if not 0 <= s["settle"] < s["horizon"]:
        raise ValueError("settle must be in [0, horizon)")
    s["seed"] = int(_num(s.get("seed", 0)))
    s["samples"] = int(_num(s.get("samples", 0)))
    s["fixed"] = {k: _num(v) if not isinstance(v, str) or _isnum(v) else v
                  for k, v in (s.get("fixed") or {}).items()}
    s["parameters"] = dict(s.get("parameters") or {})
    s["cases"] = [dict(c) for c in (s.get("cases") or [])]
    spec = s.get("spectral") or {}
    s["spectral"] = {
        "signals": list(spec.get("signals", DEFAULT_SIGNALS)),
        "lines": dict(spec.get("lines", DEFAULT_LINES)),
    }
    s["outputs"] = list(s.get("outputs") or [])  # extra outputs: max |.| and RMS about the mean
    return s


def _isnum(v):
    try:
        _num(v)
        return True
    except ValueError:
        return False


def _grid_values(name, spec):
    """The value list of a grid parameter."""
    if isinstance(spec, list):
        return [_num(v) for v in spec]
    if not isinstance(spec, dict) or len(spec) != 1:
        raise ValueError(f"{name}: give a list or one of linspace/logspace/values/uniform/normal/loguniform")
    (kind, a), = spec.items()
    if kind == "values":
        return [_num(v) for v in a]
    if kind == "linspace":
        lo, hi, n = _num(a[0]), _num(a[1]), int(_num(a[2]))
        return [float(v) for v in np.linspace(lo, hi, n)]
    if kind == "logspace":  # [low, high, n] in the parameter's units
        lo, hi, n = _num(a[0]), _num(a[1]), int(_num(a[2]))
        return [float(v) for v in np.geomspace(lo, hi, n)]
    raise ValueError(f"{name}: {kind} is a distribution, use design: random")


def _draw(name, spec, rng, n):
    """n samples of a random-design parameter."""
    if isinstance(spec, list):
        spec = {"values": spec}
    if not isinstance(spec, dict) or len(spec) != 1:
        raise ValueError(f"{name}: give one of uniform/normal/loguniform/values/linspace")
    (kind, a), = spec.items()
    if kind == "uniform":
        return [float(v) for v in rng.uniform(_num(a[0]), _num(a[1]), n)]
    if kind == "normal":  # [mean, standard deviation]
        return [float(v) for v in rng.normal(_num(a[0]), _num(a[1]), n)]
    if kind == "loguniform":
        lo, hi = math.log(_num(a[0])), math.log(_num(a[1]))
        return [float(math.exp(v)) for v in rng.uniform(lo, hi, n)]
    if kind in ("values", "linspace", "logspace"):
        vals = _grid_values(name, {kind: a})
        return [_plain(vals[i]) for i in rng.integers(0, len(vals), n)]
    raise ValueError(f"{name}: unknown distribution {kind!r}")


def _as_float(v):
    v = _plain(v)
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v


def sim_settings(study):
    return {k: study[k] for k in ("horizon", "output_interval", "settle")} | {
        "spectral": study["spectral"], "outputs": study["outputs"]}


def case_key(values: dict, settings: dict) -> str:
    """Stable key of a case: a hash of its start values and the simulation settings."""
    blob = json.dumps({"values": values, "settings": settings}, sort_keys=True, default=str)
    return hashlib.sha256(blob.encode()).hexdigest()[:16]


def make_cases(study: dict) -> list[dict]:
    """The study's case list: reproducible (seeded), case id = index."""
    params = study["parameters"]
    names = list(params)
    if study["design"] == "grid":
        grids = [_grid_values(n, params[n]) for n in names]
        combos = [dict(zip(names, vals)) for vals in itertools.product(*grids)] if names else []
    else:
        n = study["samples"]
        if n <= 0:
            raise ValueError("design: random needs samples > 0")
        rng = np.random.default_rng(study["seed"])
        draws = {name: _draw(name, params[name], rng, n) for name in names}
        combos = [{name: draws[name][i] for name in names} for i in range(n)]
    combos += [{k: _num(v) if _isnum(v) else v for k, v in c.items()} for c in study["cases"]]
    settings = sim_settings(study)
    cases = []
    for i, c in enumerate(combos):
        # Numbers as floats (3000 and 3000.0 are one case); run_case casts Integer variables.
        values = {k: _as_float(v) for k, v in (study["fixed"] | c).items()}
        cases.append({"case_id": i, "case_key": case_key(values, settings), "values": values})
    return cases


# ---------------------------------------------------------------------------------------
# One case (runs on a worker, or in this process with --serial)
# ---------------------------------------------------------------------------------------

_UNPACKED: dict = {}
_LOCK = threading.Lock()
EXECUTED = []  # case keys run by run_case in this process (the tests count them)


def _unpack(fmu_bytes: bytes) -> Unpacked:
    """The FMU unpacked once per process (keyed by content hash), removed at exit."""
    digest = hashlib.sha256(fmu_bytes).hexdigest()[:16]
    with _LOCK:
        if digest not in _UNPACKED:
            _UNPACKED[digest] = Unpacked(fmu_bytes)
            atexit.register(_UNPACKED[digest].close)
        return _UNPACKED[digest]


def _dyn(x):
    return x - np.mean(x)


def summarize(res, study_settings, values, mesh_frequency):
    """The summary columns of one case (docs/studies.md#results) over t >= settle: res
    is fmpy's result, values the case's start values, mesh_frequency [Hz] the FMU's."""
    t = res["time"]
    steady = t >= study_settings["settle"] - 1e-12
    out = {}
    y, z = res["gear1.y"][steady], res["gear1.z"][steady]
    for name, x in (("gear1.y", y), ("gear1.z", z)):
        out[f"{name}.rms"] = float(np.sqrt(np.mean(_dyn(x) ** 2)))  # RMS about the mean
        out[f"{name}.peak"] = float(np.max(np.abs(x)))
    r = np.sqrt(y ** 2 + z ** 2)
    out["orbit.max"] = float(np.max(r))
    out["orbit.peak"] = float(np.max(r) - np.mean(r))  # dynamic amplitude of the orbit radius
    for name in STRESS:
        out[f"{name}.peak"] = float(np.max(res[name][steady]))
    out[f"{SAFETY}.min"] = float(np.min(res[SAFETY][steady]))
    for name in study_settings["outputs"]:
        x = res[name][steady]
        out[f"{name}.peak"] = float(np.max(np.abs(x)))
        out[f"{name}.rms"] = float(np.sqrt(np.mean(_dyn(x) ** 2)))
    speed = abs(float(values.get("input_speed", 10000.0)))
    dt = study_settings["output_interval"]
    lines = study_settings["spectral"]["lines"]
    freqs = {label: float(mesh_frequency if line == "mesh" else float(_num(line)) * speed / 60.0)
             for label, line in lines.items()}
    signals = study_settings["spectral"]["signals"]
    distinct = sorted(set(freqs.values()))  # the study's lines, fitted together; NaN above Nyquist
    amps = {sig: dict(zip(distinct, np.abs(line_phasors(res[sig][steady], dt, distinct))))
            for sig in signals}
    for label, f in freqs.items():
        out[f"line.{label}.freq"] = f
        for sig in signals:
            out[f"line.{label}.{sig}"] = float(amps[sig][f])
    return out


def _typed(md, values):
    types = {v.name: v.type for v in md.modelVariables}
    return {k: int(v) if types.get(k) == "Integer" and float(v).is_integer() else v
            for k, v in values.items()}


def run_case(fmu_bytes: bytes, case: dict, settings: dict) -> dict:
    """Simulate one case and summarize it; never raises: a failure is a row with
    status "failed", the exception message and the FMU's log."""
    EXECUTED.append(case["case_key"])
    row = {"case_id": case["case_id"], "case_key": case["case_key"], "status": "ok",
           "error": None, "log": None} | dict(case["values"])
    fmu = None
    try:
        unpacked = _unpack(fmu_bytes)
        outputs = ["gear1.y", "gear1.z", *STRESS, SAFETY, "mesh.frequency"]
        outputs += [o for o in settings["outputs"] + settings["spectral"]["signals"] if o not in outputs]
        with unpacked.instance(f"case-{case['case_id']}") as fmu:
            res = unpacked.simulate(fmu, stop_time=settings["horizon"],
                                    output_interval=settings["output_interval"],
                                    start_values=_typed(unpacked.md, case["values"]),
                                    output=outputs)
        row |= summarize(res, settings, case["values"], float(res["mesh.frequency"][0]))
    except Exception as e:  # noqa: BLE001 - every failure becomes a reported row
        row["status"] = "failed"
        # The FMU's own reason (e.g. "shaft.radius = -1: must be positive") is in its log.
        why = fmu.errors() if fmu is not None else []
        row["error"] = f"{type(e).__name__}: {e}" + (f" -- {why[-1]}" if why else "")
    if fmu is not None and fmu.log:
        row["log"] = "\n".join(fmu.log)
    return row


# ---------------------------------------------------------------------------------------
# Results file
# ---------------------------------------------------------------------------------------

def _is_summary(col):
    return col.startswith("line.") or col.endswith((".rms", ".peak", ".min", ".max"))


def read_results(path):
    import pandas as pd

    path = pathlib.Path(path)
    if path.exists():
        return pd.read_parquet(path)
    return None


def write_results(path, rows):
    import pandas as pd

    df = pd.DataFrame(rows)
    df = df.sort_values("case_id", kind="stable").reset_index(drop=True)
    summary = [c for c in df if c not in META and _is_summary(c)]
    cols = [c for c in META if c in df] + [c for c in df if c not in META and c not in summary] + summary
    df = df[cols]
    for c in ("error", "log"):
        df[c] = df[c].astype(object)
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".parquet.tmp")
    df.to_parquet(tmp, engine="pyarrow", index=False)
    os.replace(tmp, path)
    return df


# ---------------------------------------------------------------------------------------
# Running a study
# ---------------------------------------------------------------------------------------

def run_study(study, fmu_path=None, out=None, client=None, serial=False,
              scheduler=None, workers=None, progress=True, save_every=5.0):
    """Runs the study's cases not yet in OUT/results.parquet with status ok.

    fmu_path: the FMU, by default hgr.fmu.rotor_fmu() ($HGR_FMU or the built one).
    client: an existing dask.distributed Client; else scheduler (address), else a new
    LocalCluster (workers = cores, one thread each), else (serial=True) this process.
    Returns (DataFrame of all rows, list of executed case keys)."""
    if isinstance(study, (str, pathlib.Path)):
        study = load_study(study)
    else:
        study = normalize_study(study)
    out = pathlib.Path(out or ROOT / "out/sweep" / study["name"])
    result_file = out / "results.parquet"
    cases = make_cases(study)
    settings = sim_settings(study)
    old = read_results(result_file)
    rows = {}
    if old is not None:
        valid = {c["case_key"] for c in cases}
        for r in old.to_dict("records"):
            if r["status"] == "ok" and r["case_key"] in valid:
                rows[r["case_key"]] = {k: _clean(v) for k, v in r.items()}
    todo = [c for c in cases if c["case_key"] not in rows]
    ids = {c["case_key"]: c["case_id"] for c in cases}
    for k in rows:  # a case keeps its key, its id follows the current study file
        rows[k]["case_id"] = ids[k]
    print(f"{study['name']}: {len(cases)} cases, {len(cases) - len(todo)} already done, "
          f"{len(todo)} to run", flush=True)
    print(window_note(study), flush=True)
    fmu_bytes = pathlib.Path(fmu_path or rotor_fmu()).read_bytes()
    executed = [c["case_key"] for c in todo]
    bar = _bar(len(todo), progress)
    last = time.monotonic()

    def done(row):
        nonlocal last
        rows[row["case_key"]] = row
        bar.update(1)
        if row["status"] != "ok":
            bar.write(f"case {row['case_id']} failed: {row['error']}")
        if time.monotonic() - last > save_every:
            write_results(result_file, list(rows.values()))
            last = time.monotonic()

    t0 = time.perf_counter()
    try:
        if todo and serial:
            for c in todo:
                done(run_case(fmu_bytes, c, settings))
        elif todo:
            _run_dask(todo, settings, fmu_bytes, done, client, scheduler, workers)
    finally:
        bar.close()
        if rows:
            write_results(result_file, list(rows.values()))
    wall = time.perf_counter() - t0
    df = read_results(result_file)
    failed = df[df["status"] != "ok"] if df is not None else []
    print(f"{len(todo)} cases run in {wall:.1f} s ({'serial' if serial else 'dask'}); "
          f"results: {result_file}", flush=True)
    if len(failed):
        print(f"{len(failed)} failed case(s):")
        pnames = [c for c in df.columns if c in set().union(*(c['values'] for c in cases))]
        for r in failed.to_dict("records"):
            params = {k: r[k] for k in pnames if not _isnan(r[k])}
            print(f"  case {r['case_id']} {params}\n    {r['error']}")
            if r["log"]:
                print("    FMU log:\n      " + r["log"].replace("\n", "\n      "))
    return df, executed, wall


def _clean(v):
    return None if _isnan(v) else _plain(v)


def _isnan(v):
    return v is None or (isinstance(v, float) and math.isnan(v))


def _bar(n, enabled):
    from tqdm import tqdm

    return tqdm(total=n, unit="case", disable=not enabled, file=sys.stderr, dynamic_ncols=True)


def _package_zip(directory):
    """The Python files of fmu_scripts zipped into directory/fmu_scripts.zip: uploaded to
    an existing cluster's workers, whose tasks import run_case as fmu_scripts.sweep."""
    path = pathlib.Path(directory) / "fmu_scripts.zip"
    with zipfile.ZipFile(path, "w") as zf:
        for f in sorted((ROOT / "fmu_scripts").rglob("*.py")):
            zf.write(f, f.relative_to(ROOT))
    return path


def _run_dask(todo, settings, fmu_bytes, done, client, scheduler, workers):
    from dask.distributed import Client, LocalCluster, as_completed

    own_cluster = own_client = None
    t_start = time.perf_counter()
    try:
        if client is None:
            if scheduler:
                client = own_client = Client(scheduler)
                with tempfile.TemporaryDirectory() as d:
                    client.upload_file(str(_package_zip(d)))
            else:
                own_cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1,
                                           threads_per_worker=1, processes=True,
                                           dashboard_address=None)
                client = own_client = Client(own_cluster)
                print(f"LocalCluster: {len(own_cluster.workers)} workers x 1 thread, started in "
                      f"{time.perf_counter() - t_start:.1f} s", flush=True)
        fmu_future = client.scatter(fmu_bytes, broadcast=True)
        by_key = {}
        for c in todo:
            fut = client.submit(run_case, fmu_future, c, settings, key=f"hgr-case-{c['case_id']}-{c['case_key']}",
                                pure=False, retries=0)
            by_key[fut.key] = (fut, c)
        for fut in as_completed([f for f, _ in by_key.values()]):
            case = by_key[fut.key][1]
            try:
                row = fut.result()
            except Exception as e:  # noqa: BLE001 - e.g. a worker died
                row = {"case_id": case["case_id"], "case_key": case["case_key"], "status": "failed",
                       "error": f"{type(e).__name__}: {e}", "log": None} | dict(case["values"])
            done(row)
    finally:
        if own_client is not None:
            own_client.close()
        if own_cluster is not None:
            own_cluster.close()


# ---------------------------------------------------------------------------------------
# Plots
# ---------------------------------------------------------------------------------------

def window_note(study) -> str:
    """What the summaries' window is: part of the start, not the steady state."""
    return (f"summaries over t = {study['settle']}-{study['horizon']} s after a start from the "
            "static state: the start transient, NOT the steady state (the paper case's slowest "
            "modes decay with a time constant of about 1.25 s; steady-state unbalance response: "
            "cargo run --release --bin harmonic_response, docs/model.md#harmonic-response)")


def plot(df, study, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = pathlib.Path(out)
    ok = df[df["status"] == "ok"]
    files = []
    if ok.empty:
        return files
    if "input_speed" in ok and ok["input_speed"].nunique() > 1:
        s = ok.sort_values("input_speed")
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
        a1.plot(s["input_speed"], s["orbit.peak"] * 1e6, "o-", ms=3, label="peak orbit (max r - mean r)")
        a1.plot(s["input_speed"], s["gear1.y.peak"] * 1e6, "s--", ms=2, lw=0.8, label="peak |y|")
        a1.plot(s["input_speed"], s["gear1.z.peak"] * 1e6, "^--", ms=2, lw=0.8, label="peak |z|")
        a1.set_ylabel("gear 1 displacement [µm]")
        a1.set_yscale("log")
        a1.legend(fontsize=8)
        a1.grid(True, which="both", alpha=0.3)
        for name in STRESS:
            a2.plot(s["input_speed"], s[f"{name}.peak"] / 1e6, "o-", ms=3,
                    label=name.split(".")[1].replace("_max", ""))
        a2.set_ylabel("peak equivalent stress [MPa]")
        a2.set_xlabel("input speed [rpm]")
        a2.legend(fontsize=8)
        a2.grid(True, alpha=0.3)
        a1.set_title(f"{study['name']}: peaks vs speed ({len(s)} cases), window "
                     f"{study['settle']}-{study['horizon']} s of the start transient, not steady",
                     fontsize=9)
        fig.tight_layout()
        files.append(out / "critical_speed_map.png")
        fig.savefig(files[-1], dpi=110)
        plt.close(fig)
    if study["design"] == "random":
        cols = ["orbit.peak", "stress.unified_max.peak", f"{SAFETY}.min", "line.1X.gear1.y"]
        cols = [c for c in cols if c in ok] + [p for p in study["parameters"] if p in ok]
        n = len(cols)
        ncol = 3
        fig, axes = plt.subplots(math.ceil(n / ncol), ncol, figsize=(11, 3 * math.ceil(n / ncol)))
        for ax, c in zip(np.ravel(axes), cols):
            ax.hist(ok[c].dropna(), bins=max(5, int(math.sqrt(len(ok)))), color="tab:blue", alpha=0.8)
            ax.set_title(c, fontsize=9)
        for ax in np.ravel(axes)[n:]:
            ax.axis("off")
        fig.suptitle(f"{study['name']}: Monte Carlo, {len(ok)} cases")
        fig.tight_layout()
        files.append(out / "histograms.png")
        fig.savefig(files[-1], dpi=110)
        plt.close(fig)
    return files


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("study", help="study file (.yaml/.yml/.json)")
    ap.add_argument("--fmu", help="the FMU (default: $HGR_FMU, else "
                    "target/fmu/HelicalGearRotor.fmu, built when missing)")
    ap.add_argument("--out", help="output directory (default: out/sweep/<study name>)")
    ap.add_argument("--scheduler", help="address of an existing dask scheduler (tcp://host:8786)")
    ap.add_argument("--workers", type=int, help="LocalCluster workers (default: cores)")
    ap.add_argument("--serial", action="store_true", help="run the cases in this process, no Dask")
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args(argv)
    study = load_study(a.study)
    out = pathlib.Path(a.out or ROOT / "out/sweep" / study["name"])
    fmu = pathlib.Path(a.fmu) if a.fmu else rotor_fmu()
    if not fmu.exists():
        sys.exit(f"{fmu} is missing")
    df, _, _ = run_study(study, fmu, out, serial=a.serial, scheduler=a.scheduler,
                         workers=a.workers, progress=not a.no_progress)
    if not a.no_plots and df is not None:
        for f in plot(df, study, out):
            print(f"plot: {f}")
    return 1 if df is None or (df["status"] != "ok").any() else 0


if __name__ == "__main__":
    # main() of the module fmu_scripts.sweep, not of __main__: Dask then pickles run_case by
    # reference to fmu_scripts.sweep, which the workers import.
    from fmu_scripts import sweep

    sys.exit(sweep.main())
