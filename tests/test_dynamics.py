"""Dynamic behaviour: symmetry, convergence, divergence."""
import sys

import numpy as np
import pytest

from flatwagon import PAPER_VARIANT, Parameters, TrackInput
from flatwagon import kernels as kn
from flatwagon.scenario import run
from flatwagon.simulator import DivergenceError, InputError, SharedStep, Simulator
from flatwagon.track import Irregularities, Track, TrackLayout

ENTRY = TrackLayout([("tangent", 5.0), ("transition", 25.0, 400.0, 0.1), ("curve", 200.0, 400.0, 0.1)])


def mirrored(track: TrackInput) -> TrackInput:
    """The same track seen in a mirror y → −y: curvature, superelevation (it raises the other
    rail) and lateral irregularities change sign, left and right rails swap."""
    return TrackInput(-track.curvature, -track.superelevation, track.eta_v[:, ::-1], -track.eta_h[:, ::-1],
                      track.eta_v_rate[:, ::-1], -track.eta_h_rate[:, ::-1])


def test_mirror_symmetry_of_a_curving_run_with_shifted_cargo():
    """A_y → −A_y on the mirrored track mirrors every output (left and right swapped)."""
    base = {"cargo.shift_x": 0.77}
    irr = Irregularities(300, "low", seed=3)
    sims = [Simulator(Parameters(dict(base, **{"cargo.shift_y": s}))) for s in (0.1, -0.1)]
    track = Track(ENTRY, irr)
    x_w = sims[0].model.layout.wheelset_x
    v = sims[0].model.speed
    sims[0].reset(track.inputs(0.0, x_w, v))
    sims[1].reset(mirrored(track.inputs(0.0, x_w, v)))
    for n in range(1, 1501):
        inp = track.inputs(v * sims[0].t, x_w, v)
        sims[0].set_inputs(inp)
        sims[1].set_inputs(mirrored(inp))
        for s in sims:
            s.advance(n * 1e-3)
    a, b = (s.outputs() for s in sims)
    assert abs(a["wheel.Y[1].right"]) > 1e4  # flanging: the run is far from trivial
    for key in ("body.y", "body.roll", "body.yaw", "cargo.y", "wheelset.y[1]", "bogie.yaw[2]"):
        assert b[key] == pytest.approx(-a[key], rel=1e-6, abs=1e-10), key
    for w in range(1, 5):
        assert b[f"wheel.Q[{w}].left"] == pytest.approx(a[f"wheel.Q[{w}].right"], rel=1e-6)
        assert b[f"wheel.Y[{w}].left"] == pytest.approx(-a[f"wheel.Y[{w}].right"], rel=1e-6, abs=1e-3)
    assert b["safety.derailment_coefficient"] == pytest.approx(a["safety.derailment_coefficient"], rel=1e-6)


def curve_entry_run(step, duration=1.5, reuse=4):
    p = Parameters({**PAPER_VARIANT, "cargo.shift_x": 0.77, "cargo.shift_y": 0.1, "solver.step": step,
                    "solver.jacobian_reuse": reuse})
    res = run(p, Track(ENTRY, Irregularities(300, "low", seed=1)), duration, output_interval=0.01)
    assert res.error is None
    return np.column_stack([res.outputs[k] for k in ("body.y", "body.roll", "wheelset.y[1]", "bogie.yaw[1]")])


def rel_error(x, ref):
    return np.max(np.sqrt(np.mean((x - ref) ** 2, axis=0)) / np.sqrt(np.mean((ref - ref.mean(0)) ** 2, axis=0)))


def test_convergence_under_step_refinement():
    """Errors against a run at 1/16 of the default step fall as the step is halved, faster than
    first order (every stick–slip transition of a friction element and the side bearer's
    closing are kinks of a force within a step; the centre plate's lift-off is smooth), and the
    default step (5e-4 s) is within 3.5 % of the reference on the body and wheelset motions
    (docs/solver.md). On the paper's variant, for which the step and the reuse were chosen; on
    the defaults the step's error is 2.9 %, the reuse's 0.22 % (0.077 of the step's, where
    the bound below is 0.01): not yet looked into."""
    ref = curve_entry_run(3.125e-5, reuse=1)
    runs = {h: curve_entry_run(h) for h in (1e-3, 5e-4, 2.5e-4)}
    errors = [rel_error(runs[h], ref) for h in runs]
    assert errors[0] > errors[1] > errors[2]
    # measured 2.56 and 2.96 per halving (body.roll: 7.7, 3.0, 1.0 %)
    assert errors[1] / errors[2] > 2.0
    # 3.5 %: in this entry the body rolls across its plates' lift-off and the rear of the body
    # comes down on a side bearer (k_sb b_sb² = 29 MN·m/rad closing); measured body.roll 3.0 %,
    # body.y 1.9 %, wheelset.y 0.20 %, bogie.yaw 0.37 %
    assert errors[1] < 3.5e-2
    # reusing the iteration matrix (a W-method keeps its order) costs far less than the step
    # does: measured 1.1e-5 (with the bilinear plate law, whose kink the matrix did not know,
    # it was 0.56 of the step's error)
    assert rel_error(runs[5e-4], curve_entry_run(5e-4, reuse=1)) < 0.01 * errors[1]


def test_derailing_run_stops_with_a_clear_error_and_keeps_its_results():
    """50 m/s into a 150 m curve without cant: a_q ≈ 17 m/s², the leading wheel climbs."""
    p = Parameters({"speed": 50.0})
    layout = TrackLayout([("tangent", 20.0), ("transition", 20.0, 150.0, 0.0), ("curve", 200.0, 150.0, 0.0)])
    res = run(p, Track(layout), 4.0)
    assert res.error is not None and res.error.startswith("derailment at t = ")
    assert "lifted off the rail" in res.error or "climbed beyond the flange height" in res.error
    assert 0.3 < res.time[-1] < 4.0
    assert all(np.all(np.isfinite(v)) for v in res.outputs.values())


def test_simulator_raises_divergence_error_with_time():
    p = Parameters({"speed": 50.0})
    sim = Simulator(p)
    sim.set_inputs(TrackInput(curvature=[1 / 150.0] * 4))
    with pytest.raises(DivergenceError) as err:
        sim.advance(3.0)
    assert 0 < err.value.time < 3.0
    assert f"t = {err.value.time:.4f} s" in str(err.value)
    assert np.all(np.isfinite(sim.q))  # the state is the last good one


@pytest.mark.parametrize("name, value", [("curvature", np.nan), ("eta_h", 0.2), ("superelevation", np.inf)])
def test_bad_inputs_are_refused_with_their_name(name, value):
    sim = Simulator(Parameters())
    kwargs = {"curvature": [0.0] * 4, "superelevation": [0.0] * 4, "eta_h": np.zeros((4, 2))}
    arr = np.array(kwargs[name], float)
    arr.flat[1] = value
    kwargs[name] = arr
    with pytest.raises(ValueError, match=f"track input {name}"):
        sim.set_inputs(TrackInput(**kwargs))


def _shared(sim, t0=0.0):
    """A SharedStep on `sim` with a value buffer laid out as the FMU's: 24 inputs, then the outputs."""
    values = np.zeros(24 + kn.N_OUTPUTS)
    flags = np.zeros(5, np.int32)
    step = SharedStep(sim, values, 24, np.arange(kn.N_OUTPUTS), 24, flags, np.zeros(kn.TABLE_SIZE, np.int64),
                      t0, sim.model.params["solver.max_communication_step"])
    return step, values, flags


def _set(values, flags, row):
    values[0:24] = row
    flags[1] = 1


def test_shared_step_is_the_python_api_step_and_refuses_what_it_must_without_changing_anything():
    """The FMU's compiled communication step (SharedStep, as the status bridge calls it from C)
    against Simulator.set_input_values + advance: bit-identical outputs and state; its refusals
    (host time, step, input) and a divergence leave the state, and the inputs, as they were."""
    p = Parameters({"cargo.shift_y": 0.1, "speed": 50.0})
    h = 1e-3
    want, got = Simulator(p), Simulator(p)
    step, values, flags = _shared(got)
    rng = np.random.default_rng(3)
    f, phase = rng.uniform(1, 8, 16), rng.uniform(0, 2 * np.pi, 16)
    for k in range(40):
        row = np.concatenate([np.zeros(8), 1e-3 * np.sin(2 * np.pi * f * k * h + phase)])
        want.set_input_values(row)
        want.advance(k * h + h)
        _set(values, flags, row)
        step.take(k * h, h)
        assert step.outcome() is None and flags[1] == 0 and (flags[0], flags[4]) == (0, 1)   # outputs stale
        if k % 3 == 0:              # computed when asked for, from the state then
            step.publish()
            assert (flags[0], flags[4]) == (1, 0)
            np.testing.assert_array_equal(values[24:], want.output_vector())
    assert got.get_state() == want.get_state()

    state, t = got.get_state(), got.t
    for when, span, why in [(np.nan, h, kn.REFUSE_TIME), (t, -h, kn.REFUSE_STEP), (t, np.inf, kn.REFUSE_STEP),
                            (t, 1e3, kn.REFUSE_LONG), (t + 1e-6, h, kn.REFUSE_ELSEWHERE)]:
        step.take(when, span)
        assert step.outcome() == why
        assert got.get_state() == state
    _set(values, flags, np.concatenate([[0.5], np.zeros(23)]))       # 2 m radius
    step.take(t, h)
    with pytest.raises(InputError, match="curvature"):
        step.outcome()
    assert got.get_state() == state and flags[1] == 1

    _set(values, flags, np.concatenate([[1 / 150.0] * 4, row[4:]]))     # the derailing curve above
    with pytest.raises(DivergenceError) as err:
        for k in range(40, 4000):
            step.take(k * h, h)
            step.outcome()
    assert k > 50 and f"t = {err.value.time:.4f} s" in str(err.value)
    assert np.all(np.isfinite(got.q)) and np.all(got.inputs[0:4] == 1 / 150.0)   # last good state, its inputs


def test_shared_step_keeps_the_host_time_arithmetic():
    """From a host time t0 + t the model reaches exactly (t0 + t − t0) + h, the host's own sum
    (no drift between the host's time and the FMU's), and a zero step within the tolerance
    before the model's time leaves it there."""
    sim = Simulator(Parameters())
    t0 = 1234.5678
    step, _, _ = _shared(sim, t0)
    t_host = t0
    for _ in range(7):
        step.take(t_host, 0.1)
        assert step.outcome() is None
        assert sim.t == (t_host - t0) + 0.1
        t_host += 0.1
    before = sim.t
    step.take(t0 + before - 1e-12, 0.0)
    assert step.outcome() is None and sim.t == before


def test_a_diverged_advance_keeps_the_inputs_of_the_last_good_point():
    """Inputs set before the failing advance go back; inputs held over many good steps stay."""
    sim = Simulator(Parameters({"speed": 50.0}))
    sim.set_inputs(TrackInput(curvature=[1 / 150.0] * 4))
    sim.advance(0.01)
    with pytest.raises(DivergenceError):
        sim.advance(3.0)
    assert np.all(sim.inputs[0:4] == 1 / 150.0)
    sim = Simulator(Parameters({"speed": 50.0}))
    sim.set_inputs(TrackInput(curvature=[1 / 150.0] * 4))
    with pytest.raises(DivergenceError):
        sim.advance(3.0)
    assert np.all(sim.inputs[0:4] == 0.0)


def test_advance_rows_is_set_input_values_and_advance_per_row():
    """advance_rows (a staircase of inputs each held over one solver step: the irregular stretch
    of studies/stability.py) gives bit for bit the state and outputs of set_input_values and
    advance row by row, also when a row is refused or a step derails (the same error; the
    state, inputs and outputs of the last good row)."""
    def per_row(sim, rows, t_ends):
        try:
            for row, t in zip(rows, t_ends):
                sim.set_input_values(row)
                sim.advance(t)
        except (InputError, DivergenceError) as exc:
            return type(exc), str(exc)

    def batched(sim, rows, t_ends):
        try:
            sim.advance_rows(rows, t_ends)
        except (InputError, DivergenceError) as exc:
            return type(exc), str(exc)

    p = Parameters({"speed": 50.0})
    t_ends = (np.arange(16000) + 1) * p["solver.step"]
    omega = 2 * np.pi * (1.0 + 0.1 * np.arange(16))             # rad/s: 1-2.5 Hz, one per rail input
    phase = omega * (t_ends[:, None] - 0.5 * p["solver.step"])   # held from mid-step, from 0
    rows = np.zeros((16000, 40))
    rows[:, 0:4] = 1 / 150.0                                   # a curve without cant: derails (above)
    rows[:, 8:24], rows[:, 24:40] = 2e-3 * np.sin(phase), 2e-3 * omega * np.cos(phase)
    refused = rows.copy()
    refused[50, 16] = 0.2                                      # eta_h beyond its 0.05 m
    for case, expected in ((rows[:40], None), (rows, DivergenceError), (refused, InputError)):
        a, b = Simulator(p), Simulator(p)
        got = per_row(a, case, t_ends[:len(case)])
        assert (got and got[0]) is expected
        assert batched(b, case, t_ends[:len(case)]) == got
        assert b.t == a.t and np.array_equal(b.out, a.out)
        for key, value in a.get_state().items():
            assert np.array_equal(b.get_state()[key], value), key


def test_shared_step_refuses_a_buffer_that_does_not_fit_and_reports_a_compiled_failure(monkeypatch):
    """The compiled code indexes the table's arrays without bounds checks: SharedStep checks
    the value buffer's layout first; an array of the wrong size inside the simulator makes the
    compiled step raise, which numba prints and the outcome reports (the C caller gets 0)."""
    sim = Simulator(Parameters())
    table = np.zeros(kn.TABLE_SIZE, np.int64)
    flags = np.zeros(5, np.int32)
    for values, n_in, index, lo in [(np.zeros(30), 24, np.arange(kn.N_OUTPUTS), 24),
                                    (np.zeros(24 + kn.N_OUTPUTS), 30, np.arange(kn.N_OUTPUTS), 24),
                                    (np.zeros(24 + kn.N_OUTPUTS), 24, np.arange(1, kn.N_OUTPUTS + 1), 24)]:
        with pytest.raises(ValueError, match="do not fit"):
            SharedStep(sim, values, n_in, index, lo, flags, table, 0.0, 60.0)
    with pytest.raises(ValueError, match="do not fit"):
        SharedStep(sim, np.zeros(24 + kn.N_OUTPUTS), 24, np.arange(kn.N_OUTPUTS), 24, np.zeros(4, np.int32),
                   table, 0.0, 60.0)
    sim._slip = np.zeros(3)                                  # not the model's friction elements (the property refuses it)
    step, _, _ = _shared(sim)
    state = sim.get_state()
    printed = []                                             # numba: PyErr_WriteUnraisable
    monkeypatch.setattr(sys, "unraisablehook", lambda u: printed.append(str(u.exc_value)))
    step.take(0.0, 1e-3)
    with pytest.raises(RuntimeError, match="compiled communication step raised"):
        step.outcome()
    assert printed == ["shared_step: an array's size does not match the model"]
    assert sim.get_state() == state


def test_the_python_api_step_is_the_kernels_step_and_its_state_assigns_in_place():
    """Simulator.advance / set_input_values (one C callback each, on the Simulator's table)
    give what the compiled kernels give when called with the arrays directly, bit for bit;
    assigning a state array copies into the array the callbacks hold, and a wrong length or
    a wrong number of input values is refused with what was expected."""
    p = Parameters({"cargo.shift_y": 0.1, "speed": 50.0})
    sim, ref = Simulator(p), Simulator(p)
    q, v, slip, filt = ref.q.copy(), ref.v.copy(), ref.slip.copy(), ref.filters.copy()
    inputs, previous, t_inputs = ref.inputs.copy(), ref._previous.copy(), ref._t_inputs.copy()
    work, out = ref._work.copy(), np.empty(kn.N_OUTPUTS)
    rng = np.random.default_rng(5)
    f, phase = rng.uniform(1, 8, 16), rng.uniform(0, 2 * np.pi, 16)
    h, t = 1e-3, 0.0
    for k in range(30):
        row = np.concatenate([np.zeros(8), 1e-3 * np.sin(2 * np.pi * f * k * h + phase)])
        sim.set_input_values(row.tolist())
        assert kn.accept_inputs(row, inputs, previous, t, t_inputs, TrackInput.LIMITS) == -1
        sim.advance(t + h)
        t_reached, status, _ = kn.step_packed(q, v, t, t + h, sim.step, sim.reuse, inputs, slip, filt,
                                              *sim.model.packed, work, sim._aux, sim._acc_rows, out)
        assert status == kn.STATUS_OK and t_reached == sim.t == t + h
        t = t_reached
    np.testing.assert_array_equal(sim.q, q)
    np.testing.assert_array_equal(sim.v, v)
    np.testing.assert_array_equal(sim.output_vector(), out)

    held, moved = sim.q, q.copy()
    moved[1] += 1e-4                       # the body 0.1 mm to the left
    sim.q = moved                          # assignment copies into the array the step holds
    assert sim.q is held and sim.q[1] == moved[1]
    sim.advance(t + h)
    kn.step_packed(q, v, t, t + h, sim.step, sim.reuse, inputs, slip, filt, *sim.model.packed, work, sim._aux,
                   sim._acc_rows, out)
    assert sim.q[1] - q[1] > 0.9e-4        # the step started from the assigned state
    with pytest.raises(ValueError, match=rf"Simulator.slip takes {sim.slip.size} values, not 3"):
        sim.slip = np.zeros(3)
    with pytest.raises(InputError, match="takes 24, 40 or 56 track input values, not 23"):
        sim.set_input_values(np.zeros(23))


def test_shared_step_keeps_its_table_alive():
    """The table's address is what the callbacks read: a SharedStep made with a table nobody
    else holds keeps it, so that memory reused after the caller dropped it changes nothing."""
    import gc
    p = Parameters({"cargo.shift_y": 0.1})
    want, got = Simulator(p), Simulator(p)
    values, flags = np.zeros(24 + kn.N_OUTPUTS), np.zeros(5, np.int32)
    step = SharedStep(got, values, 24, np.arange(kn.N_OUTPUTS), 24, flags, np.zeros(kn.TABLE_SIZE, np.int64),
                      0.0, 60.0)
    gc.collect()
    litter = [np.full(kn.TABLE_SIZE, -1, np.int64) for _ in range(100)]   # would take a freed table's memory
    for k in range(5):
        want.advance((k + 1) * 1e-3)
        step.take(k * 1e-3, 1e-3)
        assert step.outcome() is None
    step.publish()
    np.testing.assert_array_equal(values[24:], want.output_vector())
    assert len(litter) == 100


def test_paper_variant_reproduces_the_reference_run():
    """The paper's variant (PAPER_VARIANT: constant centre-plate moment, square bogie, the
    profile formula with Carter's creep) runs as the model did before the three-piece bogie,
    the load-following plate and the profile tables existed:
    harness/reference/FlatWagon_paper_ref.csv was written by make_reference.py (native
    Simulator, inputs of FlatWagon_in.csv as written) when those were the defaults, before
    any of them, with the iteration matrix then reused for 4 steps (solver.jacobian_reuse's
    default until the profile pairs' flange roots made it 2); every one of its 67 outputs
    over the whole 2 s reference run is reproduced to 1e-9 of its peak (the CSV's 10
    significant digits)."""
    from pathlib import Path

    from flatwagon.scenario import read_csv
    from flatwagon.simulator import OUTPUT_NAMES
    from flatwagon.track import FMU_INPUT_NAMES
    from flatwagon_harness.run.scenario_file import load_scenario
    ref_dir = Path(__file__).resolve().parents[1] / "harness" / "reference"
    sc = load_scenario(ref_dir / "reference_scenario.toml")
    written = read_csv(ref_dir / "FlatWagon_in.csv")
    inputs = np.column_stack([written.outputs[name] for name in FMU_INPUT_NAMES])
    ref = read_csv(ref_dir / "FlatWagon_paper_ref.csv")
    sim = Simulator(sc.parameters.updated({**PAPER_VARIANT, "solver.jacobian_reuse": 4}),
                    TrackInput(values=list(inputs[0]) + [0.0] * 16))
    h = sc.communication_step
    rows = [sim.output_vector().copy()]
    for k in range(len(inputs) - 1):
        if k:
            sim.set_input_values(list(inputs[k]))
        sim.advance((k + 1) * h)
        if np.any(np.isclose(sim.t, ref.time[len(rows):len(rows) + 1])):
            rows.append(sim.output_vector().copy())
    out = np.array(rows)
    assert len(out) == len(ref.time) == 1001
    for j, name in enumerate(OUTPUT_NAMES):
        if name not in ref.outputs:      # the external track's outputs came later
            continue
        peak = np.max(np.abs(ref.outputs[name]))
        assert np.max(np.abs(out[:, j] - ref.outputs[name])) <= 1e-9 * peak, name
