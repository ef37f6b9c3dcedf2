import json

import pytest

from solvers.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_worst_case_json_shape(capsys):
    code, out, _ = run(capsys, "worst-case", "--model", "SI", "--alpha", "3/10", "--gamma", "3/5", "--json")
    data = json.loads(out)
    assert code == 0
    assert data["efficiency"] == {"exact": "43/65", "value": 43 / 65}
    assert [(p["lx"], p["ly"], p["share"]["exact"]) for p in data["patterns"]] == [(4, 9, "13/20"), (2, 5, "7/20")]


def test_worst_case_milp_json_prints_the_certificate(capsys):
    code, out, _ = run(
        capsys,
        "worst-case",
        "--model",
        "DI",
        "--alpha",
        "3/10",
        "--gamma",
        "3/5",
        "--method",
        "milp",
        "--cross-check",
        "--json",
    )
    cert = json.loads(out)["certificate"]
    assert code == 0 and cert["status"] == "optimal" and cert["cross_check"]["exact"] == "37/65"
    trace = cert["dinkelbach_trace"]
    assert trace[-1]["F"]["exact"] == "0" and cert["solves"] >= len(trace) and cert["mip_gap"] == 0


def test_worst_case_exact_method_has_no_certificate(capsys):
    code, out, _ = run(
        capsys, "worst-case", "--model", "SI", "--alpha", "0.3", "--gamma", "0.6", "--method", "exact", "--json"
    )
    assert code == 0 and json.loads(out)["certificate"] is None


def test_worst_case_finite_text(capsys):
    code, out, _ = run(
        capsys, "worst-case", "--model", "DI", "--alpha", "0.5", "--gamma", "0.6", "--n", "10", "--ties", "strict"
    )
    assert code == 0 and "efficiency = 17/30" in out and "budget ⌊γn⌋ = 6" in out


def test_saturation(capsys):
    code, out, _ = run(capsys, "saturation", "--alpha", "1/2", "--json")
    data = json.loads(out)
    assert code == 0 and data["ell_star"] == 5 and data["gamma_sat_di"]["exact"] == "4/7"  # defended at the tie α = 1/2


def test_curve_csv(capsys):
    code, out, _ = run(capsys, "curve", "--model", "SI", "--alpha", "1/2", "--points", "5", "--csv")
    rows = out.strip().splitlines()
    assert code == 0 and len(rows) == 6 and rows[-1].endswith(",11/21")


@pytest.mark.parametrize(
    "argv, field",
    [
        (["--model", "SI", "--alpha", "1", "--gamma", "0.5"], "alpha"),
        (["--model", "SI", "--alpha", "-0.1", "--gamma", "0.5"], "alpha"),
        (["--model", "SI", "--alpha", "0.3", "--gamma", "1.5"], "gamma"),
        (["--model", "SI", "--alpha", "abc", "--gamma", "0.5"], "alpha"),
        (["--model", "SI", "--alpha", "0.3", "--gamma", "0.5", "--n", "2"], "n"),
        (["--model", "SU", "--alpha", "0.3", "--gamma", "0.5", "--k", "0"], "k"),
        (["--model", "XX", "--alpha", "0.3", "--gamma", "0.5"], "model"),
        (["--model", "DI", "--alpha", "0.3", "--gamma", "0.5", "--k", "2"], "k"),
        (["--model", "SI", "--alpha", "0.3", "--gamma", "0.5", "--method", "magic"], "method"),
    ],
)
def test_bad_input_exits_2_naming_the_field(capsys, argv, field):
    code, out, err = run(capsys, "worst-case", *argv)
    assert code == 2 and out == "" and err.startswith(f"advcoord: error: {field}: ")


def test_bad_points(capsys):
    code, _, err = run(capsys, "curve", "--model", "SI", "--alpha", "0.5", "--points", "1")
    assert code == 2 and "points:" in err


def test_simulate_json_round_trip(capsys):
    code, out, _ = run(
        capsys,
        "simulate",
        "--model",
        "DI",
        "--alpha",
        "0.5",
        "--gamma",
        "0.6",
        "--n",
        "10",
        "--ties",
        "strict",
        "--steps",
        "100000",
        "--replicas",
        "3",
        "--json",
    )
    data = json.loads(out)
    assert code == 0 and data["attack"]["efficiency"]["exact"] == "17/30"
    assert abs(data["simulation"]["mean_efficiency"] - 17 / 30) < 1e-3 and data["simulation"]["replicas"] == 3


def test_simulate_bad_beta(capsys):
    code, _, err = run(
        capsys, "simulate", "--model", "SI", "--alpha", "0.5", "--gamma", "0.6", "--n", "10", "--beta", "0"
    )
    assert code == 2 and "beta: " in err


def test_table1_layout_and_exact_columns(capsys):
    code, out, err = run(capsys, "table1", "--replicas", "2", "--steps", "2000", "--json")
    cells = json.loads(out)
    assert code == 0 and len(cells) == 36 and "36/36" in err
    for c in cells:
        if c["model"] in ("SI", "DI") and not (c["model"] == "DI" and c["n"] == 20 and c["alpha"]["exact"] == "3/10"):
            assert abs(c["exact"]["value"] - c["paper"]) < 1e-4, c  # the paper's Table 1, 4 decimals


def test_not_proven_prints_so_and_exits_3(capsys):
    code, out, _ = run(
        capsys,
        "worst-case",
        "--model",
        "SI",
        "--alpha",
        "1234/9999",
        "--gamma",
        "5/9",
        "--method",
        "milp",
        "--time-limit",
        "0.000001",
    )
    assert code == 3 and out.startswith("NOT PROVEN") and "status time_limit" in out
    code, out, _ = run(
        capsys,
        "worst-case",
        "--model",
        "SI",
        "--alpha",
        "1234/9999",
        "--gamma",
        "5/9",
        "--method",
        "milp",
        "--time-limit",
        "0.000001",
        "--json",
    )
    data = json.loads(out)
    assert code == 3 and data["proven"] is False and data["certificate"]["status"] == "time_limit"


def test_large_denominator_headline_is_the_worst_case(capsys):
    code, out, _ = run(capsys, "worst-case", "--model", "SI", "--alpha", "1/999983", "--gamma", "0.6")
    assert code == 0 and "efficiency = 237496/312495" in out and "certificate: optimal" in out


def test_version(capsys):
    code, out, _ = run(capsys, "--version")
    assert code == 0 and out.startswith("advcoord ")


def test_realize_json_validates_through_the_pipe(capsys, monkeypatch):
    import io

    code, out, _ = run(
        capsys,
        "realize",
        "--model",
        "DI",
        "--alpha",
        "0.5",
        "--gamma",
        "0.6",
        "--n",
        "10",
        "--ties",
        "strict",
        "--json",
    )
    attack = json.loads(out)
    assert code == 0 and attack["placement_at_target"]["x_adversaries"] == [0, 1]
    monkeypatch.setattr("sys.stdin", io.StringIO(out))
    code, out, _ = run(capsys, "validate", "--alpha", "0.5", "--attack", "-", "--json")
    v = json.loads(out)
    assert code == 0 and v["target_unique"] and v["efficiency"]["exact"] == "17/30"


def test_validate_static_from_flags(capsys):
    code, out, _ = run(capsys, "validate", "--alpha", "1/2", "--profile", "xxyyyyyyyy", "--y-adversaries", "2,9")
    assert code == 0 and out.startswith("xxyyyyyyyy: NOT stable")  # 2 adversaries cannot hold 8 y agents
    code, _, err = run(capsys, "validate", "--alpha", "1/2", "--profile", "xxyy", "--y-adversaries", "a,b")
    assert code == 2 and err.startswith("advcoord: error: y_adversaries: ")


def test_figure_writes_the_format_of_the_suffix(capsys, tmp_path):
    out_file = tmp_path / "f.pdf"
    code, out, _ = run(capsys, "figure", "--alpha", "1/2", "--models", "SI,DI", "--n", "10", "--out", str(out_file))
    assert code == 0 and out_file.read_bytes().startswith(b"%PDF")
    code, _, err = run(capsys, "figure", "--alpha", "1/2", "--out", str(tmp_path / "f.gif"))
    assert code == 2 and err.startswith("advcoord: error: out: ")


def test_plain_curve_has_a_header_and_csv_help_names_its_columns(capsys):
    code, out, _ = run(capsys, "curve", "--model", "SI", "--alpha", "1/2", "--points", "3")
    assert code == 0 and out.splitlines()[0].split() == ["gamma", "efficiency", "exact"]
    assert main(["curve", "--help"]) == 0
    helptext = capsys.readouterr().out
    assert "gamma_exact" in helptext and "efficiency_exact" in helptext and "(default: 101)" in helptext


def test_progress_in_a_log_is_plain_lines(capsys):
    code, _, err = run(
        capsys,
        "simulate",
        "--model",
        "SI",
        "--alpha",
        "0.5",
        "--gamma",
        "0.6",
        "--n",
        "10",
        "--steps",
        "1000",
        "--replicas",
        "2",
    )
    assert code == 0 and "\r" not in err and "simulate: 2000/2000 steps (100 %)" in err


def test_argparse_errors_use_the_product_format(capsys):
    code, out, err = run(capsys, "worst-case", "--model", "si", "--alpha", "0.3", "--gamma", "0.5")
    assert code == 2 and err.startswith("advcoord: error: model: invalid choice: 'si'")


def test_graph_worst_case_picture_and_validation(capsys, tmp_path):
    pic = tmp_path / "attack.png"
    code, out, _ = run(
        capsys,
        "worst-case",
        "--model",
        "SI",
        "--alpha",
        "3/10",
        "--budget",
        "12",
        "--family",
        "ring",
        "--param",
        "n=20",
        "--picture",
        str(pic),
        "--json",
    )
    data = json.loads(out)
    assert code == 0 and data["efficiency"]["exact"] == "43/65" and pic.read_bytes().startswith(b"\x89PNG")
    (tmp_path / "wc.json").write_text(out)
    code, out, _ = run(
        capsys,
        "validate",
        "--alpha",
        "3/10",
        "--family",
        "ring",
        "--param",
        "n=20",
        "--attack",
        str(tmp_path / "wc.json"),
        "--json",
    )
    assert code == 0 and json.loads(out)["efficiency"]["exact"] == "43/65"


def test_graph_files_and_bad_graph_options(capsys, tmp_path):
    (tmp_path / "sq.txt").write_text("a b\nb c\nc d\nd a\na c\n")
    code, out, _ = run(
        capsys, "worst-case", "--model", "SI", "--alpha", "1/2", "--budget", "3", "--graph", str(tmp_path / "sq.txt")
    )
    assert code == 0 and "efficiency = 2/3" in out and "y-adversaries (3)" in out
    code, _, err = run(capsys, "worst-case", "--model", "SI", "--alpha", "1/2", "--budget", "3", "--family", "nope")
    assert code == 2 and err.startswith("advcoord: error: graph.family: ")
    code, _, err = run(
        capsys, "worst-case", "--model", "SI", "--alpha", "1/2", "--budget", "3", "--family", "ring", "--param", "n"
    )
    assert code == 2 and err.startswith("advcoord: error: param: ")


def test_simulate_on_a_graph(capsys):
    code, out, _ = run(
        capsys,
        "simulate",
        "--model",
        "SI",
        "--alpha",
        "1/2",
        "--gamma",
        "3/5",
        "--family",
        "ring",
        "--param",
        "n=15",
        "--ties",
        "strict",
        "--steps",
        "100000",
        "--json",
    )
    data = json.loads(out)
    assert code == 0 and abs(data["simulation"]["mean_efficiency"] - data["graph_attack"]["efficiency"]["value"]) < 1e-3


def test_an_unproven_graph_worst_case_prints_its_interval(capsys):
    code = main(
        [
            "worst-case",
            "--model",
            "SI",
            "--alpha",
            "3/10",
            "--gamma",
            "3/5",
            "--family",
            "grid",
            "--param",
            "rows=20",
            "--param",
            "cols=20",
            "--time-limit",
            "0.5",
        ]
    )
    out = capsys.readouterr().out
    assert code == 3 and "efficiency ∈ [" in out and "NOT PROVEN" in out


def test_weights_from_an_edge_list_file_with_weight(capsys, tmp_path):
    path = tmp_path / "w.txt"
    path.write_text("a b 3/2\nb c 1/2\nc a 2\nc d 1\n")
    assert (
        main(
            [
                "worst-case",
                "--model",
                "SI",
                "--alpha",
                "1/2",
                "--budget",
                "2",
                "--graph",
                str(path),
                "--weight",
                "weight",
                "--json",
            ]
        )
        == 0
    )
    out = json.loads(capsys.readouterr().out)
    assert out["graph"]["weighted"] and out["proven"]
    assert main(["worst-case", "--model", "SI", "--alpha", "1/2", "--budget", "2", "--graph", str(path)]) == 2
    assert "w.txt line 1" in capsys.readouterr().err


def test_grid_labels_can_be_named_one_flag_each_or_as_a_json_list(capsys):
    """Issue 21: a grid's agents are labelled "r,c"; --y-adversary takes one label each."""
    grid = ["--family", "grid", "--param", "rows=4", "--param", "cols=4"]
    code, out, _ = run(capsys, "worst-case", "--model", "SI", "--alpha", "3/10", "--budget", "8", *grid)
    assert code == 0 and 'y-adversaries (8): "0,1" "0,2" "1,0"' in out
    holders = [
        "--y-adversary",
        "0,1",
        "--y-adversary",
        "0,2",
        "--y-adversaries",
        '["1,0","1,1","1,2","1,3","2,1","2,2"]',
    ]
    code, out, _ = run(capsys, "validate", "--alpha", "3/10", "--profile", "y" * 16, *holders, *grid)
    assert code == 0 and out.startswith("y" * 16 + ": the unique stable state") and "η = 10/13" in out
    code, _, err = run(capsys, "validate", "--alpha", "3/10", "--profile", "y" * 16, "--y-adversary", "9,9", *grid)
    assert code == 2 and err.startswith("advcoord: error: y_adversary: no agent labelled '9,9'")


def test_long_profiles_are_abbreviated_and_printed_once(capsys):
    code, out, _ = run(
        capsys,
        "validate",
        "--alpha",
        "1/2",
        "--profile",
        "y" * 200,
        "--y-adversaries",
        ",".join(map(str, range(0, 200, 2))),
    )
    first, second = out.splitlines()[:2]
    assert code == 0 and first.startswith("y" * 60 + "… (200 agents; --json prints them all)")
    assert second.endswith("least-welfare stable state the same")


def test_a_closed_pipe_ends_the_command_quietly():
    """`advcoord ... | head` closes stdout early: no traceback, no 'Broken pipe' message."""
    import subprocess
    import sys

    cmd = f"{sys.executable} -m solvers.cli curve --model SI --alpha 1/2 --points 2001 --csv | head -c 20"
    done = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], capture_output=True, text=True)
    assert done.stdout.startswith("gamma,") and done.stderr == "" and done.returncode == 0


def test_simulate_lanes_are_the_library_run(capsys):
    from solvers.ring.realize import realize
    from solvers.ring.simulate import simulate

    args = ("--alpha", "1/2", "--gamma", "3/5", "--n", "30", "--ties", "strict", "--beta", "1", "--steps", "20000")
    code, out, _ = run(capsys, "simulate", "--model", "SI", *args, "--replicas", "2", "--lanes", "64", "--json")
    sim = json.loads(out)["simulation"]
    attack = realize("SI", alpha="1/2", gamma="3/5", n=30, ties="strict")
    lib = simulate(alpha="1/2", beta=1, n=30, policy=attack, steps=20000, replicas=2, lanes=64)
    assert code == 0 and sim["lanes"] == 64 and sim["replica_means"] == list(lib.replica_means)
    code, out, _ = run(capsys, "simulate", "--model", "SI", *args, "--lanes", "8")
    assert code == 0 and "1 × 8 lanes × 20000 steps" in out
    code, _, err = run(capsys, "simulate", "--model", "DI", *args, "--lanes", "2")
    assert code == 2 and err.startswith("advcoord: error: lanes: ")


def test_validate_a_di_policy_table_on_a_graph(capsys, tmp_path):
    from solvers.ring.stability import validate

    table = {"xxxx": [{"y_adversaries": ["a"]}], "yxxx": [{"y_adversaries": ["b"]}, {"y_adversaries": ["d"]}]}
    edges, policy = tmp_path / "sq.txt", tmp_path / "policy.json"
    edges.write_text("a b\nb c\nc d\nd a\n")
    policy.write_text(json.dumps({"table": table, "budget": 1}))
    args = ("validate", "--alpha", "1/2", "--graph", str(edges), "--profile", "yyyy", "--policy-file", str(policy))
    code, out, _ = run(capsys, *args, "--json")
    square = {"edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "a"]]}
    lib = validate(alpha="1/2", profile="yyyy", policy={"table": table, "budget": 1}, graph=square)
    data = json.loads(out)
    assert code == 0 and data["method"] == "resistance-trees" and data["efficiency"]["exact"] == str(lib.efficiency)
    assert data["target_stable"] == lib.target_stable
    code, _, err = run(capsys, *args, "--y-adversary", "a")  # was dropped silently
    assert code == 2 and err.startswith("advcoord: error: policy_file: --policy-file gives the adversaries"), err
    policy.write_text("[1, 2]")
    code, _, err = run(capsys, *args)
    assert code == 2 and err.startswith("advcoord: error: policy_file: ")


@pytest.mark.parametrize(
    "args",
    [
        ("--model", "SI", "--budget", "1", "--family", "path", "--param", "n=4"),
        ("--model", "DI", "--gamma", "1/2", "--n", "8"),
    ],
    ids=["SI on a graph", "DI on a ring"],
)
def test_deterministic_is_refused_where_it_does_not_apply_naming_the_flag(capsys, args):
    code, _, err = run(capsys, "worst-case", "--alpha", "1/2", *args, "--deterministic")
    assert code == 2 and err.startswith("advcoord: error: deterministic: --deterministic applies to DI on a graph"), err


def test_validate_reads_a_di_worst_case_answer_back(capsys, tmp_path):
    edges, answer = tmp_path / "p4.txt", tmp_path / "di.json"
    edges.write_text("a b\nb c\nc d\n")
    question = ("--model", "DI", "--alpha", "1/2", "--budget", "1", "--graph", str(edges), "--json")
    code, out, _ = run(capsys, "worst-case", *question)
    assert code == 0
    answer.write_text(out)
    wc = json.loads(out)
    code, out, _ = run(capsys, "validate", "--alpha", "1/2", "--graph", str(edges), "--attack", str(answer), "--json")
    data = json.loads(out)
    assert code == 0 and data["method"] == "resistance-trees" and data["target_stable"]
    assert data["efficiency"]["exact"] == wc["efficiency"]["exact"] == "4/9"
    for text in ('{"attack": {"profile": "xx"}}', "{not json", "[1]"):
        answer.write_text(text)
        code, _, err = run(capsys, "validate", "--alpha", "1/2", "--graph", str(edges), "--attack", str(answer))
        assert code == 2 and err.startswith("advcoord: error: attack: "), err
    code, _, err = run(capsys, "validate", "--alpha", "1/2", "--attack", str(tmp_path / "missing.json"))
    assert code == 2 and err.startswith("advcoord: error: attack: cannot read"), err


def test_di_past_16_agents_prints_the_interval_and_what_achieves_it(capsys):
    base = ["worst-case", "--model", "DI", "--alpha", "3/10", "--gamma", "3/5", "--family", "ring", "--param"]
    code, out, _ = run(capsys, *base, "n=20")
    assert code == 3 and out.startswith("NOT PROVEN")
    assert "efficiency ∈ [0, 31/52]" in out and "policy: aggressive" in out and "x^2 y^4" in out
    code, out, _ = run(capsys, *base[:-3], "--family", "path", "--param", "n=20")
    assert code == 3 and "DI on path n=20 (20 agents, 19 edges)" in out and "method: si-placement" in out
    code, _, err = run(capsys, *base, "n=20", "--picture", "x.png")
    assert code == 2 and "picture:" in err


def test_a_free_offensive_adversary_is_printed_beside_the_budget_not_in_it(capsys):
    from solvers import worst_case

    wc = worst_case("DI", alpha="1/2", gamma="3/5", n=20, offensive="free")
    assert wc.offensive_adversaries == 1
    code, out, _ = run(
        capsys, "worst-case", "--model", "DI", "--alpha", "1/2", "--gamma", "3/5", "--n", "20", "--offensive", "free"
    )
    assert code == 0
    assert f"uses {wc.adversaries_used - 1} of 12 adversaries, plus 1 offensive one given free" in out
    assert wc.adversaries_used - 1 <= 12


def test_one_stable_state_is_said_in_the_singular(capsys):
    code, out, _ = run(capsys, "validate", "--alpha", "1/2", "--profile", "xxxxxx")
    assert code == 0 and "(1 stochastically stable state, " in out
