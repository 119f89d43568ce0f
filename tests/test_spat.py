"""spat.py: windows from programs, green-wave speed (paper eq. 1), stop rules. Pure, no SUMO."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sumo_eacc.spat import (DEFAULT_V_MIN_MPS, MIN_MARGIN_S, GreenWave, LightAhead, PhaseSpec, SignalWindow,
                            bus_stop_as_red, could_stop, feasible_speeds, green_wave_speed,
                            latest_green_end, merge_windows, must_stop_for, signal_class, windows_from_program)

INF = float("inf")
W = SignalWindow


def light(d, *wins, exact=True, tid="L"):
    return LightAhead(tid, d, tuple(W(*w) for w in wins), exact=exact)


# ----------------------------------------------------------------------- classes, merging
def test_signal_classes():
    assert [signal_class(c) for c in "GgyYrRusoOx"] == list("GGYYRRRRGGR")


def test_merge_windows_merges_and_fills_gaps():
    got = merge_windows([W(0, 5, "G"), W(5, 8, "G"), W(8, 8, "Y"), W(10, 12, "Y"), W(12, 20, "R")])
    assert got == (W(0, 8, "G"), W(8, 10, "R"), W(10, 12, "Y"), W(12, 20, "R"))


# ----------------------------------------------------------------------- windows_from_program
FIX = [("GGrr", 30), ("yyrr", 4), ("rrrr", 2), ("rrGG", 25), ("rryy", 4), ("rrrr", 2)]


def test_fixed_time_with_offset_matches_sumo_hand_case():
    # SUMO: offset 17, cycle 67; at t=0 phase 3 (rrGG) with nextSwitch 11 (measured).
    w = windows_from_program(FIX, 0, 3, 11.0, 150.0)
    assert w == (W(0, 17, "R"), W(17, 47, "G"), W(47, 51, "Y"), W(51, 84, "R"), W(84, 114, "G"),
                 W(114, 118, "Y"), W(118, 151, "R"))
    w3 = windows_from_program(FIX, 3, 3, 11.0, 80.0)
    assert w3[:4] == (W(0, 11, "G"), W(11, 15, "Y"), W(15, 53, "R"), W(53, 78, "G"))
    assert w3[-1].end_s >= 80.0


def test_fixed_minor_green_and_red_yellow_merge():
    ph = [("G", 20), ("g", 5), ("y", 3), ("u", 2), ("r", 25)]
    assert windows_from_program(ph, 0, 0, 4.0, 60.0) == (
        W(0, 9, "G"), W(9, 12, "Y"), W(12, 39, "R"), W(39, 64, "G"))


def test_constant_link_and_tuple_or_object_phases():
    assert windows_from_program([("Gr", 10), ("Gy", 3), ("Gr", 7)], 0, 1, 2.0) == (W(0, INF, "G"),)
    ph = [PhaseSpec("Gr", 10), PhaseSpec("rG", 10)]
    assert windows_from_program(ph, 1, 0, 10.0, 25.0) == (
        W(0, 10, "R"), W(10, 20, "G"), W(20, 30, "R"))


def test_branching_program_ends_known_sequence():
    ph = [PhaseSpec("G", 10, next=(1, 2)), PhaseSpec("r", 10), PhaseSpec("G", 10)]
    la = LightAhead("x", 50, windows_from_program(ph, 0, 0, 6.0, 100.0))
    assert la.windows == (W(0, 6, "G"),) and la.state_at(7.0) == "R"


def test_bad_arguments():
    with pytest.raises(ValueError):
        windows_from_program(FIX, 9, 0, 1.0)
    with pytest.raises(ValueError):
        windows_from_program(FIX, 0, 6, 1.0)


def test_actuated_guaranteed_windows_hand_case():
    # P0 green [10, 20]; P1 amber 3; P2 red (other approach) [10, 14]. Now in P2 for 5 s,
    # next decision in 5 s. P2 ends in [5, 9] -> P0 in [5|9, 15|29]: green sure on [9, 15);
    # then P1 [15|29, 18|32] (no sure amber), P2 [18|32, 28|46], P0 [28|46, 38|66]: none.
    ph = [("G", 15, 10, 20), ("y", 3), ("r", 12, 10, 14)]
    w = windows_from_program(ph, 0, 2, 5.0, 100.0, actuated=True, time_in_phase_s=5.0)
    # [15, 18): P0 or P1 (green or amber), no red before P2's earliest start 18: "Y"
    assert w == (W(0, 9, "R"), W(9, 15, "G"), W(15, 18, "Y"), W(18, 100, "R"))
    # unknown time in phase: the earliest end is the next decision, the latest maxDur
    w = windows_from_program(ph, 0, 2, 5.0, 100.0, actuated=True, time_in_phase_s=None)
    assert w == (W(0, 14, "R"), W(14, 15, "G"), W(15, 18, "Y"), W(18, 100, "R"))
    # green now for 3 s of a [10, 20] phase: sure until its minDur
    w = windows_from_program(ph, 0, 0, 7.0, 100.0, actuated=True, time_in_phase_s=3.0)
    assert w[0] == W(0, 7, "G")


def test_actuated_green_deciding_now_is_not_red():
    # green now for 12 s of a [10, 20] phase whose next decision is now (SUMO extends it step by
    # step): green or amber until the amber's end at the earliest (3 s), red only after that.
    # It read "R" from now, and a bus that could no longer stop got a red stop target it could
    # not reach: level-3 fallbacks in the Berlin fleet (issue 20).
    ph = [("G", 15, 10, 20), ("y", 3), ("r", 12, 10, 14)]
    w = windows_from_program(ph, 0, 0, 0.0, 100.0, actuated=True, time_in_phase_s=12.0)
    assert w[0] == W(0, 3, "Y") and w[1].start_s == 3 and w[1].state == "R"
    latest = latest_green_end(ph, 0, 0, 0.0, 12.0)
    assert latest == pytest.approx(8.0)
    la = LightAhead("act", 12.0, w, exact=False)
    # 12 m ahead at 10 m/s: no stop is possible (25 m at 2 m/s^2) -> proceed, as at an amber
    assert not must_stop_for(la, 10.0, 2.0, margin_s=1.0)
    # 80 m ahead at 10 m/s: it can stop, but it reaches the line within the latest green -> the
    # stop is planned when the amber comes (as for a green it can clear)
    far = LightAhead("act", 60.0, w, exact=False, green_latest_end_s=latest)
    assert not must_stop_for(far, 10.0, 2.0, margin_s=1.0)
    # too far to clear even the latest green: stop
    farther = LightAhead("act", 90.0, w, exact=False, green_latest_end_s=latest)
    assert must_stop_for(farther, 10.0, 2.0, margin_s=1.0)
    # a real amber (not green by its program: no latest green end) still means stop if possible
    amber = LightAhead("act", 60.0, w, exact=False)
    assert must_stop_for(amber, 10.0, 2.0, margin_s=1.0)


def _realize(phases, current, first_len, durations, t_end):
    """Brute force: class at integer-ish sample times of one realization."""
    seq = [(first_len, phases[current][0])]
    k = current
    t = first_len
    i = 0
    while t < t_end:
        k = (k + 1) % len(phases)
        d = durations[i % len(durations)][k]
        seq.append((d, phases[k][0]))
        t += d
        i += 1
    return seq


def _class_at(seq, t, link):
    acc = 0.0
    for d, s in seq:
        if acc <= t < acc + d:
            return signal_class(s[link])
        acc += d
    return None


phase_st = st.lists(st.tuples(st.sampled_from(["Gr", "gr", "yr", "rG", "ry", "rr", "ur"]),
                              st.integers(1, 40)), min_size=2, max_size=6)


@settings(max_examples=150, deadline=None)
@given(phase_st, st.data())
def test_fixed_windows_property(phases, data):
    cur = data.draw(st.integers(0, len(phases) - 1))
    rem = data.draw(st.floats(0.0, phases[cur][1]))
    link = data.draw(st.integers(0, 1))
    wins = windows_from_program(phases, link, cur, rem, 200.0)
    seq = [(rem, phases[cur][0])]
    k, t = cur, rem
    while t < 400:
        k = (k + 1) % len(phases)
        seq.append((phases[k][1], phases[k][0]))
        t += phases[k][1]
    la = LightAhead("x", 1, wins)
    for i in range(400):
        tt = i * 0.5 + 0.25
        if tt >= 200.0:
            break
        assert la.state_at(tt) == _class_at(seq, tt, link)


@settings(max_examples=150, deadline=None)
@given(st.data())
def test_actuated_guaranteed_green_property(data):
    n = data.draw(st.integers(2, 5))
    phases = []
    for _ in range(n):
        s = data.draw(st.sampled_from(["Gr", "yr", "rG", "ry", "rr"]))
        lo = data.draw(st.integers(1, 30))
        hi = lo + data.draw(st.integers(0, 15))
        phases.append((s, float(lo), float(lo), float(hi)))
    cur = data.draw(st.integers(0, n - 1))
    tin = data.draw(st.floats(0.0, phases[cur][3]))
    # SUMO schedules the next decision no later than the phase's realised end
    real_rem = data.draw(st.floats(max(0.0, phases[cur][2] - tin), max(0.0, phases[cur][3] - tin)))
    nsw = data.draw(st.floats(0.0, real_rem))
    known_tin = data.draw(st.booleans())
    wins = windows_from_program(phases, 0, cur, nsw, 150.0, actuated=True,
                                time_in_phase_s=tin if known_tin else None)
    durs = [[data.draw(st.floats(p[2], p[3])) for p in phases] for _ in range(3)]
    seq = _realize([(p[0],) for p in phases], cur, real_rem, durs, 400.0)
    for w in wins:
        end = min(w.end_s, 300.0)
        for f in (0.0, 0.25, 0.5, 0.75, 0.999):
            t = w.start_s + f * (end - w.start_s)
            if w.state == "G":
                assert _class_at(seq, t, 0) == "G", (w, t)
            elif w.state == "Y":  # green or amber, never red
                assert _class_at(seq, t, 0) != "R", (w, t)


# ----------------------------------------------------------------------- green wave, hand cases
def test_single_light_red_now():
    la = light(200, (0, 20, "R"), (20, 50, "G"), (50, 53, "Y"), (53, 100, "R"))
    gw = green_wave_speed([la], 3.0, 13.9, 12.0, margin_s=2.0, start_margin_s=0.5)
    assert gw.feasible and gw.target is la and gw.stop_at is None
    assert gw.v_ref_mps == pytest.approx(200 / 48)
    assert gw.window == W(20, 50, "G") and gw.arrival_s == pytest.approx(48)


def test_green_now_needs_speed():
    la = light(100, (0, 10, "G"), (10, 13, "Y"), (13, 60, "R"), (60, 90, "G"), (90, 400, "R"))
    gw = green_wave_speed([la], 3.0, 13.9, 12.0, margin_s=2.0)
    assert gw.feasible and gw.v_ref_mps == pytest.approx(12.5)   # 100 m in 8 s
    gw = green_wave_speed([la], 1.0, 13.9, 12.0, margin_s=2.0, start_margin_s=0.5)
    assert gw.v_ref_mps == pytest.approx(100 / 88)                # slower: the next green
    assert gw.window == W(60, 90, "G")


def test_green_for_ever_gives_v_min():
    gw = green_wave_speed([light(300, (0, INF, "G"))], 3.0, 13.9, 12.0)
    assert gw.feasible and gw.v_ref_mps == 3.0


def test_too_close_to_red_none_feasible():
    la = light(30, (0, 20, "R"), (20, 50, "G"), (50, 100, "R"))
    gw = green_wave_speed([la], 3.0, 13.9, 12.0)
    assert not gw.feasible and gw.stop_at is la and gw.target is None
    assert gw.v_ref_mps == 12.0
    assert green_wave_speed([la], 3.0, 10.0, 12.0).v_ref_mps == 10.0  # set speed capped


def test_amber_is_red_and_v_min_floor():
    la = light(150, (0, 3, "Y"), (3, 30, "R"), (30, 60, "G"), (60, 300, "R"))
    gw = green_wave_speed([la], 3.0, 13.9, 12.0)
    assert gw.feasible and gw.v_ref_mps == pytest.approx(3.0)  # [150/58, 150/30.5] ∩ [3, 13.9]
    # amber now and close: nothing reaches green
    la2 = light(20, (0, 3, "Y"), (3, 30, "R"), (30, 60, "G"), (60, 300, "R"))
    assert not green_wave_speed([la2], 3.0, 13.9, 12.0).feasible


def test_several_lights_common_speed():
    l1 = light(100, (0, 20, "G"), (20, 60, "R"), (60, 80, "G"), (80, 300, "R"), tid="a")
    l2 = light(400, (0, 40, "R"), (40, 70, "G"), (70, 300, "R"), tid="b")
    gw = green_wave_speed([l2, l1], 3.0, 13.9, 12.0, margin_s=2.0, start_margin_s=0.5)
    assert gw.feasible and gw.target is l1 and gw.covered == (l1, l2)
    assert gw.v_ref_mps == pytest.approx(400 / 68)
    # an incompatible second light: only the first one is planned
    l3 = light(400, (0, 100, "R"), (100, 130, "G"), (130, 300, "R"), tid="c")
    gw = green_wave_speed([l1, l3], 3.0, 13.9, 12.0, margin_s=2.0, start_margin_s=0.5)
    assert gw.covered == (l1,) and gw.v_ref_mps == pytest.approx(100 / 18)
    # max_lights=1 is the paper's light-by-light recomputation
    gw = green_wave_speed([l1, l2], 3.0, 13.9, 12.0, margin_s=2.0, max_lights=1)
    assert gw.v_ref_mps == pytest.approx(100 / 18)
    # lights beyond the lookahead are ignored
    far = light(1500, (0, 10, "R"), tid="far")
    gw = green_wave_speed([far], 3.0, 13.9, 12.0, lookahead_m=1000.0)
    assert gw.feasible and gw.target is None and gw.v_ref_mps == 12.0


def test_no_lights_and_bus_stop():
    gw = green_wave_speed([], 3.0, 13.9, 11.0)
    assert gw == GreenWave(11.0, None, None, True)
    bs = bus_stop_as_red("bs1", 150.0)
    assert bs.kind == "bus_stop" and bs.state_at(1e6) == "R"
    l_far = light(300, (0, 10, "R"), tid="after")
    gw = green_wave_speed([l_far], 3.0, 13.9, 11.0, bus_stop=bs)
    assert gw.feasible and gw.stop_at is bs and gw.v_ref_mps == 11.0
    l_near = light(100, (0, INF, "G"), tid="before")
    gw = green_wave_speed([l_near, l_far], 3.0, 13.9, 11.0, bus_stop=bs)
    assert gw.target is l_near and gw.stop_at is bs and gw.covered == (l_near,)
    standing = bus_stop_as_red("bs1", 0.0, dwell_remaining_s=4.0)
    assert standing.state_at(3.9) == "R" and standing.state_at(4.0) == "G"
    assert must_stop_for(standing, 0.0) and not must_stop_for(bus_stop_as_red("b", 0, 0.0), 0.0)


def test_actuated_light_uses_guaranteed_windows_only():
    ph = [("G", 15, 10, 20), ("y", 3), ("r", 12, 10, 14)]
    wins = windows_from_program(ph, 0, 2, 5.0, 100.0, actuated=True, time_in_phase_s=5.0)
    la = LightAhead("act", 100.0, wins, exact=False)
    gw = green_wave_speed([la], 3.0, 13.9, 12.0, margin_s=1.0, start_margin_s=0.5)
    # sure green [9, 15): arrive in [9.5, 14] -> [100/14, 100/9.5]
    assert gw.feasible and gw.v_ref_mps == pytest.approx(100 / 14)
    assert not green_wave_speed([LightAhead("a", 300.0, wins, exact=False)], 3, 13.9, 12).feasible


def test_at_the_line():
    assert green_wave_speed([light(0, (0, 5, "G"))], 3, 13.9, 12, margin_s=1).feasible
    assert not green_wave_speed([light(0, (0, 5, "R"), (5, 30, "G"))], 3, 13.9, 12).feasible


# ----------------------------------------------------------------------- stop rules
def test_could_stop():
    assert could_stop(30, 10, 2) and not could_stop(20, 10, 2)
    assert could_stop(0, 0, 2) and not could_stop(30, 10, 0)
    assert not could_stop(25.5, 10, 2, reaction_s=0.2) and could_stop(27, 10, 2, reaction_s=0.2)


def test_must_stop_for():
    amber = lambda d: light(d, (0, 3, "Y"), (3, 40, "R"), (40, 70, "G"))
    assert must_stop_for(amber(50), 10, 2)            # can stop comfortably: amber = red
    assert not must_stop_for(amber(15), 10, 2)        # dilemma zone: proceed
    red = lambda d: light(d, (0, 5, "R"), (5, 40, "G"), (40, 80, "R"))
    assert must_stop_for(red(15), 10, 2)              # red: never proceed
    assert not must_stop_for(red(100), 10, 2)         # arrives at 10 s, green then
    g10 = light(100, (0, 10, "G"), (10, 13, "Y"), (13, 60, "R"))
    assert not must_stop_for(g10, 10, 2, v_max_mps=13.9)
    g5 = light(100, (0, 5, "G"), (5, 8, "Y"), (8, 60, "R"))
    assert must_stop_for(g5, 10, 2, v_max_mps=13.9)   # cannot make it, can stop
    g05 = light(8, (0, 0.5, "G"), (0.5, 3, "Y"), (3, 60, "R"))
    assert not must_stop_for(g05, 10, 2, v_max_mps=13.9)  # cannot make it, cannot stop either


# ----------------------------------------------------------------------- green wave, property
@st.composite
def lights_st(draw):
    n = draw(st.integers(1, 3))
    d = 0.0
    out = []
    for i in range(n):
        d += draw(st.floats(0.0 if i == 0 else 20.0, 600.0))
        t, wins = 0.0, []
        s = draw(st.sampled_from("GYR"))
        while t < 200.0:
            dur = draw(st.floats(0.5, 60.0) | st.floats(20.0, 120.0))
            wins.append(W(t, t + dur, s))
            t += dur
            s = draw(st.sampled_from("GYR".replace(s, "")))
        if draw(st.booleans()):
            last = wins[-1]
            wins[-1] = W(last.start_s, INF, last.state)
        out.append(LightAhead(f"L{i}", d, tuple(wins), exact=draw(st.booleans())))
    return out


def _passes(la, v, margin, start_margin):
    """Arriving at constant v: inside one green with the margins (brute force over windows)."""
    d = la.distance_m
    t = d / v
    for g in la.green_windows():
        g0 = g.start_s + start_margin if g.start_s > 0 else 0.0
        if g0 - 1e-7 <= t <= g.end_s - margin + 1e-7:
            return True
    return False


@settings(max_examples=200, deadline=None,
          suppress_health_check=[HealthCheck.large_base_example, HealthCheck.too_slow])
@given(lights_st(), st.floats(0.5, 5.0), st.floats(8.0, 20.0), st.floats(0.0, 3.0),
       st.floats(0.0, 1.0))
def test_green_wave_property(lights, v_min, v_max, margin, start_margin):
    gw = green_wave_speed(lights, v_min, v_max, 10.0, margin_s=margin, start_margin_s=start_margin)
    first = min(lights, key=lambda l: l.distance_m)
    eff_margin = max(margin, MIN_MARGIN_S)   # the function never plans to arrive at a green's end
    if gw.feasible:
        v = gw.v_ref_mps
        assert v_min - 1e-9 <= v <= v_max + 1e-9
        assert gw.target is first and gw.covered[0] is first
        for la in gw.covered:
            t = la.distance_m / v
            assert la.state_at(t) == "G"
            # never inside a red: one green window holds [t, t + margin]
            assert any(g.start_s <= t and t + margin <= g.end_s + 1e-7 for g in la.green_windows())
            assert _passes(la, v, margin, start_margin)
        if len(gw.covered) == 1:   # minimality: nothing slower passes the next light
            for k in range(50):
                vv = v_min + (v - v_min) * k / 50
                if vv < v - 1e-6:
                    assert not _passes(first, vv, eff_margin, start_margin)
    else:
        assert gw.stop_at is first and gw.v_ref_mps == pytest.approx(min(10.0, v_max))
        for k in range(201):
            vv = v_min + (v_max - v_min) * k / 200
            # stricter margins: arriving exactly on a window boundary (e.g. margin 0, t = 234.375 =
            # green end, found by hypothesis) is a boundary the function may exclude
            assert not _passes(first, vv, eff_margin + 1e-6, start_margin + 1e-6)


def test_default_v_min_is_sensible():
    assert 2.0 <= DEFAULT_V_MIN_MPS <= 5.0


def test_amber_drive_on_only_when_over_the_line_before_red():
    """The amber rule lets a bus that cannot stop drive on only if it is then over the line before
    red can come; one that would reach the line after the amber must stop all the same."""
    from sumo_eacc.spat import clears_before_red, red_in_s
    amber = (W(0, 1.4, "Y"), W(1.4, 60, "R"), W(60, 300, "G"))
    # 29.4 m at 10.9 m/s: no stop at 2 m/s² (29.7 m), line in 2.7 s, red in 1.4 s -> stop
    la = LightAhead("x", 29.4, amber)
    assert red_in_s(la) == pytest.approx(1.4) and not clears_before_red(la, 10.9)
    assert must_stop_for(la, 10.9, 2.0, margin_s=1.0)
    # 14 m at 10.9 m/s: over the line in 1.3 s -> drive on (dilemma zone, no violation)
    near = LightAhead("x", 14.0, amber)
    assert clears_before_red(near, 10.9) and not must_stop_for(near, 10.9, 2.0, margin_s=1.0)
    # green-or-amber windows then red: red comes at their end; red now: 0; never red: inf
    assert red_in_s(LightAhead("x", 5, (W(0, 2, "G"), W(2, 5, "Y"), W(5, 30, "R")))) == 5
    assert red_in_s(LightAhead("x", 5, (W(0, 30, "R"),))) == 0
    assert red_in_s(LightAhead("x", 5, (W(0, INF, "G"),))) == INF
