"""The paper-case report runs end to end through the FMU and shows the paper's physics:
the mesh-frequency line in the tooth force only with the time-varying mesh stiffness
(Section 3), and the 1X ± 32 Hz sidebands of the 32 Hz torque ripple (Fig. 6) only with
the ripple; and the free vibrations still in the steady window decay at Rayleigh's rate.
2 s runs (steady state from 1 s)."""

import math

from fmu_scripts import paper_case


def test_paper_case_report(tmp_path):
    result = paper_case.main(["--horizon", "2", "--out", str(tmp_path)])
    for name in ["fig4_displacement.png", "fig5_orbit.png", "fig6_ripple.png",
                 "fig7_stress.png", "compare_mesh.png", "compare_unbalance.png",
                 "campbell.png", "paper_summary.md"]:
        assert (tmp_path / name).stat().st_size > 0, name
    lines = result["lines"]
    tv = lines["mesh line in the tooth force, time-varying [N]"]
    cm = lines["mesh line in the tooth force, constant mean [N]"]
    assert tv > 10.0 and tv > 1e3 * cm, (tv, cm)
    for side in ("1X − 32 Hz", "1X + 32 Hz"):
        with_ripple = lines[f"{side} line with ripple [m]"]
        without = lines[f"{side} line without ripple [m]"]
        assert with_ripple > 5.0 * without, (side, with_ripple, without)
    calc = result["calculated"]
    assert abs(calc["mesh.frequency"] - 17 * 10_000 / 60) < 1e-6
    assert abs(calc["mesh.contact_ratio"] - 1.515) < 1e-3
    # The dynamic eccentric element and the classic force give the same 1X line (the
    # static twist only turns the mass), within the 2 % of the extra inertia.
    a = lines["1X line, dynamic element [m]"]
    b = lines["1X line, constant force [m]"]
    assert abs(a / b - 1.0) < 0.1, (a, b)
    # What is left of the start's free vibrations in the window decays at the Rayleigh rate
    # sigma = a1/2 + a2 w²/2 (paper eq. 33-34; lambda = 0.02 between the first natural
    # frequency, torsional and the same at rest, and the mesh frequency) from the window's
    # first half (1-1.5 s) to its second (1.5-2 s); 0.7 % off here (a decaying line fitted
    # as a steady one, gyroscopic coupling).
    assert result["window"] == 1.0
    fv = result["free_vibration"]
    wi, wj, w = (2 * math.pi * f for f in (calc["modal.f1"], calc["mesh.frequency"], fv["f"]))
    sigma = 0.02 * wi * wj / (wi + wj) + 0.02 * w ** 2 / (wi + wj)
    first, second = fv["halves"]
    expected = math.exp(-sigma * (2.0 - fv["t_half"]))
    assert math.isclose(second / first, expected, rel_tol=0.02), (fv, sigma)
