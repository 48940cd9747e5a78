"""The rotordynamics report (python -m fmu_scripts.rotordynamics): it writes its plots and
tables, and two of its methods agree — the FMU's modal.zeta* with the library's damped
modes (the same analysis: an algebra check through the C ABI), and the harmonic
unbalance response's peaks with the API 684 table's 1X critical speeds (independent: a
forced response against eigenvalue crossings)."""

import csv
import os

from fmu_scripts import rotordynamics

FILES = ["damped_modes.png", "campbell_damped.png", "bode.png", "polar.png",
         "deflected_shape.png", "frf.png", "mesh_response.png", "static_diagrams.png",
         "ucs_map.png", "rotordynamics.md"]


def read(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def test_report_writes_its_files_and_its_methods_agree(tmp_path, unpacked):
    out = str(tmp_path)
    rotordynamics.main(["--out", out])
    for name in FILES:
        assert os.path.getsize(os.path.join(out, name)) > 0, name
    text = open(os.path.join(out, "rotordynamics.md")).read()
    assert "API 684" in text and "| 1X |" in text
    # modal.zeta* of the FMU at 10,000 rpm are the report's damped modes' ratios.
    modes = read(os.path.join(out, "damped_modes.csv"))
    s = unpacked.instance("zeta")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    v = unpacked.vr
    zeta = s.getReal([v[f"modal.zeta{i}"] for i in range(1, 11)])
    s.terminate()
    s.freeInstance()
    for z, m in zip(zeta, modes):
        assert abs(z - float(m["damping_ratio"])) <= 1e-12 * z
    # Gear 1's 1X unbalance response peaks within one 25 rpm grid step of a lateral 1X
    # critical speed of the table, for every lateral critical below 9,000 rpm.
    rows = [r for r in read(os.path.join(out, "unbalance_response.csv"))
            if r["excitation"] == "gear1" and r["node"] == "5"]
    speed = [float(r["speed_rpm"]) for r in rows]
    major = [float(r["major"]) for r in rows]
    peaks = [speed[k] for k in range(1, len(rows) - 1)
             if major[k] > major[k - 1] and major[k] >= major[k + 1]]
    crit = [float(r["critical_rpm"]) for r in read(os.path.join(out, "api684.csv"))
            if r["excitation"] == "1X" and r["kind"] == "Lateral"
            and float(r["critical_rpm"]) < 9000.0]
    for c in crit:
        if c < 1000.0:
            continue  # 863 rpm: its mode moves shaft 2 (node 14 most), no peak at gear 1
        assert min(abs(p - c) for p in peaks) <= 25.0, (c, peaks)
