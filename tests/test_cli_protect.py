"""``advcoord protect`` (issue 11): text, JSON, CSV, pictures, exit codes."""

import json

import pytest

from solvers.cli import main

RING = ["--family", "ring", "--param", "n=12", "--alpha", "1/2", "--budget", "5"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_protect_text(capsys):
    code, out, _ = run(capsys, "protect", *RING, "--protect", "3")
    assert code == 0
    assert "unprotected: V(0) = 13/18" in out and "K = 3: V = 1 " in out and "(proven)" in out


def test_protect_json_is_the_http_shape(capsys):
    code, out, _ = run(capsys, "protect", *RING, "--protect", "3", "--json")
    data = json.loads(out)
    assert code == 0 and data["efficiency"]["exact"] == "1" and data["unprotected"]["exact"] == "13/18"
    assert len(data["protected"]) == 3 and data["proven"] and data["status"] == "optimal"


def test_up_to_writes_csv_figure_and_picture(capsys, tmp_path):
    csv, fig, pic = tmp_path / "v.csv", tmp_path / "v.png", tmp_path / "g.svg"
    code, out, _ = run(
        capsys,
        "protect",
        *RING,
        "--protect",
        "3",
        "--up-to",
        "--csv",
        str(csv),
        "--figure",
        str(fig),
        "--picture",
        str(pic),
    )
    assert code == 0 and out.count("(proven)") == 4
    rows = csv.read_text().splitlines()
    assert [r.split(",")[1] for r in rows[1:]] == ["13/18", "13/18", "13/18", "1"]
    assert fig.read_bytes().startswith(b"\x89PNG") and b"protected agent" in pic.read_bytes()


def test_not_proven_exits_3(capsys):
    code, out, _ = run(
        capsys,
        "protect",
        "--family",
        "ring",
        "--param",
        "n=30",
        "--alpha",
        "1/2",
        "--budget",
        "18",
        "--protect",
        "5",
        "--time-limit",
        "0.05",
    )
    assert code == 3 and "NOT PROVEN" in out


@pytest.mark.parametrize(
    "argv, field",
    [
        (["--alpha", "1/2", "--budget", "2"], "graph"),
        ([*RING, "--protect", "13"], "protect"),
        ([*RING, "--figure", "x.png"], "figure"),
        ([*RING, "--up-to", "--figure", "x.gif"], "figure"),
    ],
)
def test_bad_input_exits_2(capsys, argv, field):
    code, _, err = run(capsys, "protect", *argv)
    assert code == 2 and f"error: {field}:" in err, err


def test_worst_case_with_protected_agents_on_the_command_line(capsys):
    ring = ["--family", "ring", "--param", "n=12", "--alpha", "1/2", "--budget", "5"]
    assert main(["worst-case", "--model", "SI", *ring, "--protected", "0", "--protected", "5", "--protected", "7"]) == 0
    out = capsys.readouterr().out
    assert "efficiency = 1 " in out and "protected (3): 0 5 7" in out
    assert main(["worst-case", "--model", "SI", "--alpha", "1/2", "--gamma", "1/2", "--protected", "0"]) == 2
    assert capsys.readouterr().err.startswith("advcoord: error: protected: protected agents apply to a graph")
