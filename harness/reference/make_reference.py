"""Write FlatWagon_in.csv, FlatWagon_ref.csv and FlatWagon_ref.opt (FMI cross-check layout)
from the native model (flatwagon.simulator.Simulator, no FMU) on reference_scenario.toml, with
the default parameters (the FMU's default experiment); with --paper, FlatWagon_paper_ref.csv
of the same run with the paper's variant (flatwagon.PAPER_VARIANT; tests/test_dynamics.py).

    python harness/reference/make_reference.py [--paper]

The inputs are the scenario's 24 track inputs at every communication step, rounded as the
input CSV holds them; the native run feeds them exactly as the FMU's slave does (initial inputs for the equilibrium, then
set_input_values before each step, rates estimated by the Simulator), so an FMU built from
the same model sources reproduces the reference to rounding of the CSV (10 digits).
"""
import sys
from pathlib import Path

import numpy as np

from flatwagon import PAPER_VARIANT, TrackInput
from flatwagon.scenario import RunResult, read_csv, write_csv
from flatwagon.simulator import OUTPUT_NAMES, Simulator
from flatwagon.track import FMU_INPUT_NAMES
from flatwagon_harness.run.scenario_file import load_scenario

HERE = Path(__file__).resolve().parent
# the wagon's 67 outputs; the 20 of the external track's coupling (rail.*, wheelset.s[w], last in
# OUTPUT_NAMES) are left out: with them the file exceeds the cross-check rules' 1 MB
REFERENCE_OUTPUTS = OUTPUT_NAMES[:OUTPUT_NAMES.index("rail.Q[1].left")]


def main(paper=False):
    sc = load_scenario(HERE / "reference_scenario.toml")
    h, n = sc.communication_step, int(round(sc.duration / sc.communication_step))
    per_out = int(round(sc.output_interval / h))
    inputs = np.array([sc.track.fmu_inputs(sc.start + sc.speed * k * h, sc.wheelset_x) for k in range(n + 1)])
    write_csv(RunResult(h * np.arange(n + 1), {name: inputs[:, j] for j, name in enumerate(FMU_INPUT_NAMES)}),
              HERE / "FlatWagon_in.csv")
    # the FMU gets the CSV's (rounded) values: so does the native run (a body tipping onto its
    # side bearers makes the outputs sensitive to the last digits of the inputs)
    written = read_csv(HERE / "FlatWagon_in.csv")
    inputs = np.column_stack([written.outputs[name] for name in FMU_INPUT_NAMES])
    params = sc.parameters.updated(PAPER_VARIANT) if paper else sc.parameters
    sim = Simulator(params, TrackInput(values=list(inputs[0]) + [0.0] * 16))
    times, rows = [0.0], [sim.output_vector().copy()]
    for k in range(n):
        if k:
            sim.set_input_values(list(inputs[k]))
        sim.advance((k + 1) * h)
        if (k + 1) % per_out == 0:
            times.append((k + 1) * h)
            rows.append(sim.output_vector().copy())
    out = np.array(rows)
    ref = "FlatWagon_paper_ref.csv" if paper else "FlatWagon_ref.csv"
    write_csv(RunResult(np.array(times), {name: out[:, j] for j, name in enumerate(REFERENCE_OUTPUTS)}), HERE / ref)
    (HERE / "FlatWagon_ref.opt").write_text(f"StartTime,0.0\nStopTime,{sc.duration!r}\nStepSize,{h!r}\nRelTol,1e-06\n")
    print(f"wrote {HERE}/{ref} ({len(times)} rows), FlatWagon_in.csv ({n + 1} rows), FlatWagon_ref.opt")


if __name__ == "__main__":
    main(paper=sys.argv[1:] == ["--paper"])
