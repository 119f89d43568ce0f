"""``miqp.perspective`` (issue #6): the perspective shift is exact at every engine sequence and
tightens the root relaxation; the reference values around the warm start."""

from dataclasses import replace

import numpy as np
import pytest

from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.miqp import Reducer, solve_miqp
from sumo_eacc.mpc.miqp.perspective import OFF_FAMILY_KAPPA, perspective_reference, perspective_shift
from sumo_eacc.mpc.miqp.subqp import fixed_solve, root_bound
from sumo_eacc.mpc.settings import MPCSettings

from instances import standard_form


@pytest.fixture(scope="module")
def hmpc8():
    return MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB"))


def rel(a, b):
    return abs(a - b) / max(1.0, abs(b))


def test_perspective_shift_is_exact_at_integer_points_and_tightens(hmpc8):
    """The shifted MIQP has the same value for every engine sequence (bits fixed), a PSD
    Hessian, and a root relaxation that is still a lower bound and tighter than the plain one."""
    qp = standard_form(hmpc8, "follow", seed=1)
    red = Reducer().reduce(qp, relax=False)
    assert red.squares is not None and red.squares[1].size == 2 * hmpc8.settings.horizon  # both squares per step
    nb = red.bin_pos.size
    z_ref = fixed_solve(red, np.ones(nb))
    res = solve_miqp(qp, reducer=Reducer(), method="native")
    rng = np.random.default_rng(0)
    for theta in (0.5, 1.0):
        H2, f2 = perspective_shift(red.H, red.f, red.squares, perspective_reference(red.squares, z_ref), theta)
        shifted = replace(red, H=H2, f=f2)
        assert np.linalg.eigvalsh(H2).min() > -1e-9 * np.abs(H2).max()
        for bits in [np.ones(nb), np.zeros(nb)] + [rng.integers(0, 2, nb).astype(float) for _ in range(6)]:
            z1, z2 = fixed_solve(red, bits), fixed_solve(shifted, bits)
            assert (z1 is None) == (z2 is None)
            if z1 is not None:
                assert rel(shifted.value(z2), red.value(z1)) < 1e-7, (theta, bits)
        root_plain, root_shift = root_bound(red), root_bound(shifted)
        assert root_shift <= res.obj + 1e-6 * abs(res.obj)
        assert root_shift > root_plain + 1e-3 * abs(res.obj), (theta, root_plain, root_shift, res.obj)


def test_perspective_reference_fills_off_steps_from_the_nearest_on_step():
    # two families over bits at z positions 10..14: x_fam0,k = z_k, x_fam1,k = 2 z_k
    nz = 15
    A = np.zeros((10, nz))
    for k in range(5):
        A[k, k] = 1.0
        A[5 + k, k] = 2.0
    bz = np.concatenate([np.arange(10, 15), np.arange(10, 15)])
    sq = (A, bz, np.ones(10))
    z = np.zeros(nz)
    z[[1, 4]] = [3.0, 5.0]  # on at steps 1 and 4
    mem = {}
    t = perspective_reference(sq, z, mem)
    np.testing.assert_allclose(t[:5], [3.0, 3.0, 3.0, 5.0, 5.0])
    np.testing.assert_allclose(t[5:], [6.0, 6.0, 6.0, 10.0, 10.0])
    # engine off throughout: a fraction of the last call's values, kept unscaled in memory
    t2 = perspective_reference(sq, np.zeros(nz), mem)
    np.testing.assert_allclose(t2, OFF_FAMILY_KAPPA * t)
    np.testing.assert_allclose(perspective_reference(sq, np.zeros(nz), mem), t2)  # not kappa^2
    assert np.all(perspective_reference(sq, np.zeros(nz)) == 0.0)  # no memory: nothing to shift
