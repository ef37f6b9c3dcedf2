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
    code, out, _ = run(capsys, "worst-case", "--model", "DI", "--alpha", "3/10", "--gamma", "3/5",
                       "--method", "milp", "--cross-check", "--json")
    cert = json.loads(out)["certificate"]
    assert code == 0 and cert["status"] == "optimal" and cert["cross_check"]["exact"] == "37/65"
    trace = cert["dinkelbach_trace"]
    assert trace[-1]["F"]["exact"] == "0" and cert["solves"] >= len(trace) and cert["mip_gap"] == 0


def test_worst_case_exact_method_has_no_certificate(capsys):
    code, out, _ = run(capsys, "worst-case", "--model", "SI", "--alpha", "0.3", "--gamma", "0.6", "--method",
                       "exact", "--json")
    assert code == 0 and json.loads(out)["certificate"] is None


def test_worst_case_finite_text(capsys):
    code, out, _ = run(capsys, "worst-case", "--model", "DI", "--alpha", "0.5", "--gamma", "0.6", "--n", "10",
                       "--ties", "strict")
    assert code == 0 and "efficiency = 17/30" in out and "budget 6" in out


def test_saturation(capsys):
    code, out, _ = run(capsys, "saturation", "--alpha", "1/2", "--json")
    data = json.loads(out)
    assert code == 0 and data["ell_star"] == 5 and data["gamma_sat_di"]["exact"] == "4/7"  # defended at the tie α = 1/2


def test_curve_csv(capsys):
    code, out, _ = run(capsys, "curve", "--model", "SI", "--alpha", "1/2", "--points", "5", "--csv")
    rows = out.strip().splitlines()
    assert code == 0 and len(rows) == 6 and rows[-1].endswith(",11/21")


@pytest.mark.parametrize("argv, field", [
    (["--model", "SI", "--alpha", "1", "--gamma", "0.5"], "alpha"),
    (["--model", "SI", "--alpha", "-0.1", "--gamma", "0.5"], "alpha"),
    (["--model", "SI", "--alpha", "0.3", "--gamma", "1.5"], "gamma"),
    (["--model", "SI", "--alpha", "abc", "--gamma", "0.5"], "alpha"),
    (["--model", "SI", "--alpha", "0.3", "--gamma", "0.5", "--n", "2"], "n"),
    (["--model", "SU", "--alpha", "0.3", "--gamma", "0.5", "--k", "0"], "k"),
    (["--model", "XX", "--alpha", "0.3", "--gamma", "0.5"], "model"),
    (["--model", "DI", "--alpha", "0.3", "--gamma", "0.5", "--k", "2"], "k"),
    (["--model", "SI", "--alpha", "0.3", "--gamma", "0.5", "--method", "magic"], "method"),
])
def test_bad_input_exits_2_naming_the_field(capsys, argv, field):
    code, out, err = run(capsys, "worst-case", *argv)
    assert code == 2 and out == "" and err.startswith(f"advcoord: error: {field}: ")


def test_bad_points(capsys):
    code, _, err = run(capsys, "curve", "--model", "SI", "--alpha", "0.5", "--points", "1")
    assert code == 2 and "points:" in err


def test_simulate_json_round_trip(capsys):
    code, out, _ = run(capsys, "simulate", "--model", "DI", "--alpha", "0.5", "--gamma", "0.6", "--n", "10",
                       "--ties", "strict", "--steps", "100000", "--replicas", "3", "--json")
    data = json.loads(out)
    assert code == 0 and data["attack"]["efficiency"]["exact"] == "17/30"
    assert abs(data["simulation"]["mean_efficiency"] - 17 / 30) < 1e-3 and data["simulation"]["replicas"] == 3


def test_simulate_bad_beta(capsys):
    code, _, err = run(capsys, "simulate", "--model", "SI", "--alpha", "0.5", "--gamma", "0.6", "--n", "10",
                       "--beta", "0")
    assert code == 2 and "beta: " in err


def test_table1_layout_and_exact_columns(capsys):
    code, out, err = run(capsys, "table1", "--reps", "2", "--steps", "2000", "--json")
    cells = json.loads(out)
    assert code == 0 and len(cells) == 36 and "36/36" in err
    for c in cells:
        if c["model"] in ("SI", "DI") and not (c["model"] == "DI" and c["n"] == 20 and c["alpha"]["exact"] == "3/10"):
            assert abs(c["exact"]["value"] - c["paper"]) < 1e-4, c  # the paper's Table 1, 4 decimals


def test_not_proven_prints_so_and_exits_3(capsys):
    code, out, _ = run(capsys, "worst-case", "--model", "SI", "--alpha", "1234/9999", "--gamma", "5/9",
                       "--method", "milp", "--time-limit", "0.000001")
    assert code == 3 and out.startswith("NOT PROVEN") and "status time_limit" in out
    code, out, _ = run(capsys, "worst-case", "--model", "SI", "--alpha", "1234/9999", "--gamma", "5/9",
                       "--method", "milp", "--time-limit", "0.000001", "--json")
    data = json.loads(out)
    assert code == 3 and data["proven"] is False and data["certificate"]["status"] == "time_limit"


def test_large_denominator_headline_is_the_worst_case(capsys):
    code, out, _ = run(capsys, "worst-case", "--model", "SI", "--alpha", "1/999983", "--gamma", "0.6")
    assert code == 0 and "efficiency = 237496/312495" in out and "certificate: optimal" in out
