"""``miqp.softform`` (issue #6): the quadratic slacks as DAQP soft rows are the same MIQP."""

import daqp
import numpy as np
import pytest

from sumo_eacc.mpc.controller import MPCController
from sumo_eacc.mpc.miqp import Reducer
from sumo_eacc.mpc.miqp.qpdata import INF, SENSE_BINARY
from sumo_eacc.mpc.miqp.softform import daqp_soft, soft_form
from sumo_eacc.mpc.settings import MPCSettings

from instances import standard_form


@pytest.fixture(scope="module")
def hmpc8():
    return MPCController(MPCSettings(formulation="hmpc", horizon=8, solver="DAQP_BNB"))


def rel(a, b):
    return abs(a - b) / max(1.0, abs(b))


def _daqp_bnb(red, H=None, f=None):
    sense = np.zeros(red.bu.size, dtype=np.int32)
    sense[red.bin_pos] = SENSE_BINARY
    return daqp.solve(red.H if H is None else H, red.f if f is None else f, red.A, red.bu, red.bl, sense,
                      eps_prox=0.0)


@pytest.mark.parametrize("kind", ["follow", "stop"])
def test_soft_form_is_the_same_miqp(hmpc8, kind):
    """The quadratic slacks written as DAQP soft rows: the builder's three slacks per step are
    found (traction rate as a range row, desired gap, stop tolerance), and DAQP's B&B on the
    soft form gives the explicit form's optimum, with the slacks filled in at their optimal
    values; the same holds for every fixed engine sequence (a plain QP)."""
    qp = standard_form(hmpc8, kind, seed=1)
    red = Reducer().reduce(qp, relax=False)
    N = hmpc8.settings.horizon
    form = soft_form(red.H, red.f, red.A, red.bu, red.bl, red.bin_pos, red.squares)
    assert form is not None
    n_slacks = form.slack_cols.size
    assert N <= n_slacks <= 3 * N and form.H.shape[0] == red.H.shape[0] - n_slacks  # no leader: no gap slack
    assert form.A.shape[0] == red.A.shape[0] - N  # one row of each traction-rate range dropped
    z0, fv0, flag0, _ = _daqp_bnb(red)
    sense = np.zeros(red.bu.size, dtype=np.int32)
    sense[red.bin_pos] = SENSE_BINARY
    z1, fv1, flag1, _ = daqp_soft(form, sense, dict(eps_prox=0.0))
    assert flag0 == flag1 == 1
    assert rel(red.value(z1), red.value(np.array(z0))) < 1e-9
    np.testing.assert_allclose(z1, z0, atol=1e-6 * max(1.0, np.abs(z0).max()))
    rng = np.random.default_rng(0)
    for bits in [np.ones(N), np.zeros(N)] + [rng.integers(0, 2, N).astype(float) for _ in range(4)]:
        lo, hi = red.bl.copy(), red.bu.copy()
        lo[red.bin_pos] = hi[red.bin_pos] = bits
        za, _, fa, _ = daqp.solve(red.H, red.f, red.A, hi, lo, np.zeros(red.bu.size, dtype=np.int32), eps_prox=0.0)
        fixed = soft_form(red.H, red.f, red.A, hi, lo, red.bin_pos, red.squares)
        zb, _, fb, _ = daqp_soft(fixed, np.zeros(red.bu.size, dtype=np.int32), dict(eps_prox=0.0))
        assert (fa in (1, 2)) == (fb == 1)
        if fb == 1:
            assert rel(red.value(zb), red.value(np.array(za))) < 1e-9


def test_soft_form_keeps_what_is_not_a_penalized_slack():
    """A candidate with a linear cost, a coupling in H, a finite upper bound or a row with a
    lower side stays an explicit variable (only exact eliminations are made)."""
    # z = (x0, x1, e0, e1, e2, e3): rows x0 - e_k <= 1 (k = 0..3), e_k >= 0 with cost e_k^2
    H = np.diag([1.0, 1.0, 2.0, 2.0, 2.0, 2.0])
    f = np.zeros(6)
    A = np.zeros((4, 6))
    A[:, 0] = 1.0
    A[np.arange(4), 2 + np.arange(4)] = -1.0
    bu = np.r_[INF, INF, INF, INF, INF, INF, np.ones(4)]
    bl = np.r_[-INF, -INF, np.zeros(4), np.full(4, -INF)]
    form = soft_form(H, f, A, bu, bl, np.zeros(0, int))
    assert sorted(form.slack_cols.tolist()) == [2, 3, 4, 5]
    f2 = f.copy()
    f2[2] = 0.5  # linear cost
    H2 = H.copy()
    H2[3, 1] = H2[1, 3] = 0.1  # coupled
    bu2 = bu.copy()
    bu2[4] = 5.0  # bounded above
    bl2 = bl.copy()
    bl2[6 + 3] = -3.0  # two-sided row
    form = soft_form(H2, f2, A, bu2, bl2, np.zeros(0, int))
    assert form is None


def test_native_search_solves_the_explicit_form_when_daqp_cycles_on_the_soft_one(hmpc8, monkeypatch):
    """DAQP's B&B may cycle (exit flag -2) on the soft rows of a degenerate node (Berlin, N = 15:
    a bus at 0.1-0.4 m/s just before a stop, 52 steps on the "fallback1:error" path): the native
    search then solves the same MIQP in its explicit form and returns that optimum."""
    from sumo_eacc.mpc.miqp import native
    from sumo_eacc.mpc.miqp.qpdata import EXIT_CYCLE

    qp = standard_form(hmpc8, "stop", seed=1)
    red = Reducer().reduce(qp, relax=False)
    z0, fv0, flag0, _ = _daqp_bnb(red)
    calls = []

    def cycling(form, sense, settings):
        calls.append(1)
        return None, 0.0, EXIT_CYCLE, {"setup_time": 1e-4, "solve_time": 1e-3, "nodes": 3}

    monkeypatch.setattr(native, "daqp_soft", cycling)
    z, fv, flag, info = native._search(red, dict(eps_prox=0.0), True, {})
    assert calls == [1] and flag0 == flag == 1 and info["soft_cycled"]
    assert rel(red.value(np.asarray(z)), red.value(np.array(z0))) < 1e-9
