"""The linearised valve through fmpy and the FMU's directional derivatives alone
(python/pvfmu/linear.py): at the fill-up's flow point and at the magnet valve's two rest
points, B is zero but for the current row, which is the paper's (43) R_sum(xMV)/N^2; the rest
points are stable; C picks the outputs and D is zero; the files and the report are written."""

import numpy as np
import pytest

from pvfmu import linear

POINTS = ["fill-up", "released", "energised"]


@pytest.fixture(scope="module")
def lins(fmu_path):
    out = {"fill-up": linear.at_time(fmu_path, "fill-up", 1.0)}
    for which in ("released", "energised"):
        out[which] = linear.at_point(fmu_path, linear.equilibrium(fmu_path, which), which)
    return out


@pytest.mark.parametrize("name", POINTS)
def test_b_is_the_current_row_of_the_papers_input_affine_form(lins, name):
    lin = lins[name]
    i = linear.STATES.index("I")
    others = np.delete(lin.B, i)
    assert np.all(others == 0.0), others
    rel = abs(lin.B[i] - lin.b_formula) / abs(lin.b_formula)
    print(f"{name}: B[I] = {lin.B[i]:.12g}, R_sum/N^2 = {lin.b_formula:.12g} ({rel:.1e})")
    assert rel <= 1e-9


@pytest.mark.parametrize("name", POINTS)
def test_c_picks_the_outputs_and_d_is_zero(lins, name):
    lin = lins[name]
    expected = np.zeros((len(linear.OUTPUTS), len(linear.STATES)))
    for r, k in enumerate(linear.OUTPUTS):
        expected[r, linear.STATES.index(k)] = 1.0
    assert np.array_equal(lin.C, expected)
    assert np.all(lin.D == 0.0) and np.all(lin.Dd == 0.0)


@pytest.mark.parametrize("name", ["released", "energised"])
def test_the_rest_points_are_at_rest_and_stable(lins, name):
    lin = lins[name]
    print(lin.report())
    # At rest: every derivative at round-off of its state's size.
    x = np.abs(lin.x)
    assert np.all(np.abs(lin.derivative) <= 1e-9 * np.maximum(x, 1.0)), lin.derivative
    # The valve shut, nothing flowing: seated, magnet valve on its limiter.
    assert lin.mode["pvSection"] == 0 and lin.mode["pvFlow"] == 0
    assert lin.mode["mvSection"] == (4 if name == "released" else 0)
    # Every eigenvalue in the closed left half-plane: the closed chambers' masses give
    # eigenvalues of exactly 0, which the eigenvalue computation returns to its round-off.
    lam = lin.eigenvalues
    assert lam.real.max() <= 1e-12 * np.abs(lam).max(), lam
    # The lightly damped stroke limiters: the magnet valve body at 0.01, the piston at 0.035.
    ringing = lam[np.abs(lam.imag) > 1e3]
    zeta = -ringing.real / np.abs(ringing)
    assert 0.005 < zeta.min() < 0.05


def test_the_flow_point_is_the_opening_valve(lins):
    lin = lins["fill-up"]
    assert lin.mode["pvSection"] == 1 and lin.x[linear.STATES.index("xPV")] > 0
    # Opening, the piston runs away from its seat: one unstable real mode.
    assert (lin.eigenvalues.real > 1.0).sum() == 1


def test_the_command_writes_csv_npz_and_report(fmu_path, tmp_path):
    linear.main(["--fmu", str(fmu_path), "--equilibrium", "energised", "--out", str(tmp_path)])
    z = np.load(tmp_path / "energised.npz")
    assert z["A"].shape == (11, 11) and z["B"].shape == (11,) and z["C"].shape == (4, 11)
    a = np.genfromtxt(tmp_path / "energised_A.csv", delimiter=",", names=True, dtype=None, encoding=None)
    assert len(a) == 11 and a.dtype.names[1:] == tuple(linear.STATES)
    report = (tmp_path / "energised.md").read_text()
    assert "stiffness ratio" in report and "damping ratio" in report and "R_sum(xMV)/N^2" in report
