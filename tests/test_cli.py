"""The native command line: `flatwagon simulate` and `flatwagon params`, and `flatwagon build`'s refusals."""
import csv

import numpy as np

from flatwagon import Parameters
from flatwagon.simulator import OUTPUT_NAMES
from flatwagon_harness.cli import main


def test_simulate_writes_csv_and_plot(tmp_path, capsys):
    assert main(["simulate", "--duration", "0.5", "--out", str(tmp_path)]) == 0
    with open(tmp_path / "simulate.csv") as f:
        rows = list(csv.reader(f))
    assert rows[0] == ["time"] + list(OUTPUT_NAMES)
    data = np.array(rows[1:], float)
    assert data[0, 0] == 0.0 and data[-1, 0] == 0.5 and len(data) == 51
    assert np.all(np.isfinite(data))
    assert (tmp_path / "simulate.png").stat().st_size > 10_000


def test_simulate_refuses_bad_parameters_with_the_range(tmp_path, capsys):
    assert main(["simulate", "--speed", "-10", "--out", str(tmp_path)]) == 2
    assert "speed = -2.77" in capsys.readouterr().err


def test_params_round_trip(tmp_path):
    out = tmp_path / "p.toml"
    assert main(["params", "--out", str(out)]) == 0
    assert Parameters.from_toml(out) == Parameters()


def test_report_reads_back_a_run(tmp_path, capsys):
    """`flatwagon report` on the CSV of `simulate`: the summary extremes are those of the CSV."""
    assert main(["simulate", "--duration", "0.3", "--out", str(tmp_path)]) == 0
    assert main(["report", str(tmp_path), "--out", str(tmp_path / "rep")]) == 0
    import json
    summary = json.loads((tmp_path / "rep" / "simulate_summary.json").read_text())
    with open(tmp_path / "simulate.csv") as f:
        rows = list(csv.reader(f))
    col = rows[0].index("body.ay")
    ay = np.array([float(r[col]) for r in rows[1:]])
    assert summary["max_abs_body_ay"]["value"] == abs(ay).max()
    assert (tmp_path / "rep" / "simulate.png").exists()


def test_report_refuses_a_file_that_is_not_a_result(tmp_path, capsys):
    bad = tmp_path / "x.csv"
    bad.write_text("a,b\n1,2\n")
    assert main(["report", str(bad)]) == 2
    assert "first column must be 'time'" in capsys.readouterr().err


def test_build_refuses_a_self_contained_fmu_without_the_status_bridge(tmp_path, capsys):
    """The self-contained FMU (the default) is started by the status bridge: without it the
    build stops before building anything and says to build lean."""
    assert main(["build", "--no-status-bridge", "--dest", str(tmp_path / "FlatWagon.fmu")]) == 2
    assert "--lean" in capsys.readouterr().err
    assert not any(tmp_path.iterdir())
