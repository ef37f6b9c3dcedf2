"""``advcoord sweep`` on a local cluster, and ``advcoord jobs`` against a running service."""

import csv
import json

import pytest

from solvers.cli import main
from tests.app.test_jobs_durability import _call, _free_port, _kill_group, _server, _wait_up

SPEC_TOML = """
operation = "worst-case"
[base]
model = "SI"
[grid]
alpha = ["3/10", "1/2"]
gamma = ["0", "3/5"]
"""
EXPECTED = {("3/10", "0"): "1", ("3/10", "3/5"): "43/65", ("1/2", "0"): "1", ("1/2", "3/5"): "47/75"}


def test_sweep_writes_one_csv_row_per_case_and_a_figure(tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC_TOML)
    out, fig = tmp_path / "r.csv", tmp_path / "f.png"
    code = main(["sweep", str(spec), "--out", str(out), "--figure", str(fig), "--x", "gamma", "--by", "alpha"])
    assert code == 0
    rows = list(csv.DictReader(out.open()))
    assert {(r["alpha"], r["gamma"]): r["efficiency"] for r in rows} == EXPECTED
    assert [r["case"] for r in rows] == ["0", "1", "2", "3"] and all(r["status"] == "ok" for r in rows)
    assert fig.read_bytes()[:4] == b"\x89PNG"
    err = capsys.readouterr().err
    assert "done: 4 of 4 cases (0 errors)" in err and "sweep: 4/4 cases (100 %)" in err


def test_sweep_json_lines_keep_the_full_results(tmp_path):
    spec = tmp_path / "spec.json"
    spec.write_text(
        json.dumps(
            {
                "operation": "realize",
                "cases": [{"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 10, "ties": "strict"}],
            }
        )
    )
    out = tmp_path / "r.jsonl"
    assert main(["sweep", str(spec), "--out", str(out)]) == 0
    (record,) = [json.loads(line) for line in out.read_text().splitlines()]
    assert record["status"] == "ok" and record["result"]["n"] == 10 and len(record["result"]["profile"]) == 10


@pytest.mark.parametrize(
    "text, message",
    [
        (
            '{"operation": "worst-case", "cases": [{"model": "SI", "alpha": "5/4", "gamma": "0"}]}',
            "advcoord: error: cases[0].alpha: ",
        ),
        (
            '{"operation": "worst-case", "cases": [{"model": "SI", "alpha": "1/2", "colour": 3}]}',
            "advcoord: error: cases[0].colour: unknown field for worst-case",
        ),
        ("{not json", "advcoord: error: spec: "),
    ],
)
def test_a_bad_sweep_spec_exits_2_naming_the_field(tmp_path, capsys, text, message):
    spec = tmp_path / "spec.json"
    spec.write_text(text)
    assert main(["sweep", str(spec), "--out", str(tmp_path / "r.csv")]) == 2
    assert capsys.readouterr().err.startswith(message)


def test_jobs_cannot_reach_a_service_that_is_not_there(capsys):
    assert main(["jobs", "list", "--url", f"http://127.0.0.1:{_free_port()}"]) == 2
    assert "url: cannot reach" in capsys.readouterr().err


def test_jobs_list_follow_and_results_talk_to_a_running_service(tmp_path, capsys):
    port = _free_port()
    base = f"http://127.0.0.1:{port}"
    proc = _server(tmp_path / "jobs.sqlite3", port)
    try:
        _wait_up(base, proc)
        assert main(["jobs", "list", "--url", base]) == 0
        assert capsys.readouterr().out == f"no jobs on {base}\n"
        job_id = _call(
            "POST",
            f"{base}/v1/jobs",
            {
                "operation": "worst-case",
                "base": {"model": "SI"},
                "grid": {"alpha": ["3/10", "1/2"], "gamma": ["0", "3/5"]},
            },
        )["id"]
        assert main(["jobs", "follow", job_id, "--url", base]) == 0
        assert main(["jobs", "list", "--url", base]) == 0
        out = tmp_path / "r.csv"
        assert main(["jobs", "results", job_id, "--url", base, "--out", str(out)]) == 0
        assert main(["jobs", "cancel", job_id, "--url", base]) == 2
        assert main(["jobs", "show", "0123456789abcdef", "--url", base]) == 2
    finally:
        _kill_group(proc)
    text = capsys.readouterr()
    assert f"{job_id}  done" in text.out and "ETA" not in text.out and "nan" not in text.out + text.err
    assert f"advcoord: error: id: job {job_id} has already ended (done)\n" in text.err
    assert "advcoord: error: id: no job 0123456789abcdef" in text.err
    rows = list(csv.DictReader(out.open()))
    assert {(r["alpha"], r["gamma"]): r["efficiency"] for r in rows} == EXPECTED


def test_sweep_refuses_an_unknown_results_format_before_running(tmp_path, capsys):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC_TOML)
    assert main(["sweep", str(spec), "--out", str(tmp_path / "r.xlsx")]) == 2
    assert capsys.readouterr().err.startswith("advcoord: error: out: the file name must end in .csv, .jsonl or .json")
