"""``advcoord uninformed`` (issue 22, item 5): text, JSON (the HTTP shape), exit codes."""

import json

import networkx as nx
import pytest

from solvers import uninformed
from solvers.cli import main
from solvers.graph.uninformed.report import uninformed_json


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_du_text_on_a_small_ring(capsys):
    code, out, _ = run(
        capsys, "uninformed", "--model", "DU", "--alpha", "1/5", "--budget", "3", "--family", "ring", "--param", "n=10"
    )
    assert code == 0
    assert "every placement once (exact law)" in out and "mean η = 5/6" in out
    assert "worst draw: η = 5/6" in out and "stable state yyyyyyyyyy" in out


def test_su_json_is_the_library_law(capsys):
    argv = ["uninformed", "--model", "SU", "--alpha", "3/10", "--gamma", "1/2", "--family", "path", "--param", "n=30"]
    code, out, _ = run(capsys, *argv, "--samples", "50", "--seed", "4", "--ties", "strict", "--json")
    assert code == 0
    lib = uninformed("SU", alpha="3/10", gamma="1/2", graph=nx.path_graph(30), samples=50, seed=4, ties="strict")
    data, want = json.loads(out), uninformed_json(lib)
    assert data["mean"] == want["mean"] and data["quantiles"] == want["quantiles"] and data["draws"] == 50
    assert data["graph"]["agents"] == 30 and not data["exhaustive"]


@pytest.mark.parametrize(
    ("argv", "field"),
    [
        (["--model", "DU", "--family", "ring", "--param", "n=20", "--budget", "2"], "graph"),
        (["--model", "SU", "--budget", "2"], "graph"),
        (["--model", "SU", "--family", "ring", "--param", "n=8", "--budget", "2", "--samples", "0"], "samples"),
    ],
)
def test_bad_input_exits_2_naming_the_field(capsys, argv, field):
    code, _, err = run(capsys, "uninformed", "--alpha", "1/5", *argv)
    assert code == 2 and f"error: {field}:" in err


def test_compare_text_json_and_figure(capsys, tmp_path):
    from solvers import compare
    from solvers.graph.comparison_report import comparison_json

    argv = ["compare", "--alpha", "3/10", "--family", "ring", "--param", "n=8", "--points", "9", "--samples", "30"]
    fig = tmp_path / "c.png"
    code, out, _ = run(capsys, *argv, "--models", "SI,SU,DU", "--figure", str(fig))
    assert code == 0 and "sophistication" in out and "information" in out
    assert "SI and DU cross between γ = 1/4 and 5/8 (tie, undecided in between)\n" in out
    assert fig.read_bytes().startswith(b"\x89PNG")
    code, out, _ = run(capsys, *argv, "--models", "SI,SU,DU", "--json")
    lib = compare(alpha="3/10", graph=nx.cycle_graph(8), points=9, samples=30, models=["SI", "SU", "DU"])
    assert code == 0 and json.loads(out)["points"] == comparison_json(lib)["points"]
    code, _, err = run(capsys, *argv, "--models", "XI")
    assert code == 2 and "error: models:" in err


def test_di_simulated_on_a_graph_is_the_frontier_policy_run(capsys):
    """``simulate --model DI`` on a graph runs the frontier policy (issue 22, item 4)."""
    from solvers import simulate

    argv = ["simulate", "--model", "DI", "--alpha", "3/10", "--budget", "5", "--family", "karate"]
    code, out, _ = run(capsys, *argv, "--beta", "1", "--steps", "20000", "--seed", "2", "--json")
    body = json.loads(out)
    lib = simulate(
        alpha="3/10",
        beta=1,
        graph=nx.karate_club_graph(),
        policy={"kind": "frontier", "budget": 5},
        steps=20000,
        seed=2,
        initial="random",
    )
    assert code == 0 and body["policy"] == {"kind": "frontier", "budget": 5}
    assert body["simulation"]["flips"] == lib.flips and body["simulation"]["mean_efficiency"] == lib.mean_efficiency
    code, out, _ = run(capsys, *argv, "--beta", "1", "--steps", "2000")
    assert code == 0 and "simulated, not a worst case" in out and "at all-y" in out
