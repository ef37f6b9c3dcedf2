"""Graphs over HTTP (issue 10 item 6): worst-case, validate, attack pictures, limits."""

import pytest

from solvers.ring.policies import Policy

SQUARE = {"edges": [["a", "b"], ["b", "c"], ["c", "d"], ["d", "a"], ["a", "c"]]}


def test_worst_case_then_validate_then_draw(client):
    wc = client.post("/v1/worst-case", json={"model": "SI", "alpha": "1/2", "budget": 3, "graph": SQUARE}).json()
    att = wc["attack"]
    assert wc["proven"] and wc["graph"]["labels"] == ["a", "b", "c", "d"] and wc["efficiency"]["exact"] == "2/3"
    v = client.post(
        "/v1/validate",
        json={
            "alpha": "1/2",
            "profile": att["profile"],
            "graph": SQUARE,
            "policy": {"kind": "static", "x_adversaries": att["x_adversaries"], "y_adversaries": att["y_adversaries"]},
        },
    ).json()
    assert v["method"] == "min-cut" and v["target_stable"] and v["efficiency"] == wc["efficiency"]
    pic = client.post(
        "/v1/attack-figure.svg",
        json={"graph": SQUARE, "profile": att["profile"], "y_adversaries": att["y_adversaries"]},
    )
    assert pic.status_code == 200 and pic.content.startswith(b"<?xml")


def test_a_family_graph_equals_the_ring_solver(client):
    r = client.post(
        "/v1/worst-case", json={"model": "SI", "alpha": "1/2", "gamma": "3/5", "graph": {"family": "ring", "n": 15}}
    ).json()
    ring = client.post("/v1/worst-case", json={"model": "SI", "alpha": "1/2", "gamma": "3/5", "n": 15}).json()
    assert r["efficiency"] == ring["efficiency"] and r["budget"] == 9 and r["certificate"]["status"] == "optimal"


@pytest.mark.parametrize(
    "body, field",
    [
        ({"model": "SU", "alpha": "1/2", "gamma": "1/2", "graph": SQUARE}, "model"),
        (
            {"model": "DI", "alpha": "1/2", "gamma": "1/2", "graph": {"family": "ring", "n": 17}, "method": "exact"},
            "method",
        ),
        ({"model": "SI", "alpha": "1/2", "gamma": "1/2", "graph": {"family": "ring", "n": 10**6}}, "graph"),
        ({"model": "SI", "alpha": "1/2", "gamma": "1/2", "graph": {"edges": [[1, 1]]}}, "graph.edges[0]"),
        ({"model": "SI", "alpha": "1/2", "gamma": "1/2", "graph": {"family": "ring"}}, "graph.n"),
        ({"model": "SI", "alpha": "1/2", "gamma": "1/2", "graph": {}}, "graph"),
        ({"model": "SI", "alpha": "1/2", "graph": SQUARE}, "budget"),
        ({"model": "SI", "alpha": "1/2", "budget": 3}, "gamma"),
    ],
)
def test_bad_graph_requests_name_the_field(client, body, field):
    r = client.post("/v1/worst-case", json=body)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text


def test_ring_validation_refuses_labels(client):
    r = client.post(
        "/v1/validate", json={"alpha": "1/2", "profile": "xxyy", "policy": {"kind": "static", "y_adversaries": ["a"]}}
    )
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "policy.y_adversaries"


def test_simulate_on_a_graph(client):
    r = client.post(
        "/v1/simulate",
        json={
            "alpha": "1/2",
            "beta": 25,
            "steps": 10**6,
            "graph": {"family": "ring", "n": 15},
            "attack": {"model": "SI", "gamma": "3/5", "ties": "strict"},
        },
    ).json()
    assert abs(r["simulation"]["mean_efficiency"] - r["graph_attack"]["efficiency"]["value"]) < 1e-3
    r = client.post(
        "/v1/simulate",
        json={
            "alpha": "1/2",
            "beta": 1,
            "steps": 10**5,
            "graph": SQUARE,
            "policy": {"kind": "static", "y_adversaries": ["a"]},
        },
    )
    assert r.status_code == 200 and r.json()["attack"] is None and 0 < r.json()["simulation"]["mean_efficiency"] <= 1
    bad = client.post(
        "/v1/simulate", json={"alpha": "1/2", "steps": 10, "graph": SQUARE, "n": 4, "policy": {"kind": "static"}}
    )
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "n"


def test_the_worst_case_is_an_interval_one_point_when_proven(client):
    tree = client.post(
        "/v1/worst-case", json={"model": "SI", "alpha": "3/10", "budget": 12, "graph": {"family": "path", "n": 30}}
    ).json()
    assert tree["proven"] and tree["method"] == "exact" and tree["certificate"]["method"] == "path-dp"
    assert tree["interval"]["lower"] == tree["interval"]["upper"] == tree["efficiency"]
    cut = client.post(
        "/v1/worst-case",
        json={
            "model": "SI",
            "alpha": "3/10",
            "gamma": "3/5",
            "time_limit": 0.5,
            "graph": {"family": "grid", "rows": 20, "cols": 20},
        },
    ).json()
    assert not cut["proven"] and "NOT PROVEN" in cut["note"]
    assert cut["interval"] == {"lower": cut["lower_bound"], "upper": cut["efficiency"]}
    assert cut["interval"]["lower"]["value"] < cut["interval"]["upper"]["value"]


def test_weighted_edges_over_http(client):
    body = {
        "model": "SI",
        "alpha": "1/2",
        "budget": 2,
        "graph": {"edges": [["a", "b", "3/2"], ["b", "c", 0.5], ["c", "a", 2], ["c", "d", "1"]]},
    }
    r = client.post("/v1/worst-case", json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["graph"]["weighted"] and out["proven"]
    from solvers import worst_case

    assert out["efficiency"]["exact"] == str(worst_case(**{k: v for k, v in body.items()}).efficiency)
    bad = client.post("/v1/worst-case", json={**body, "graph": {"edges": [["a", "b", "-2"], ["b", "c", "1"]]}})
    assert bad.status_code == 422 and bad.json()["detail"].startswith("graph.edges[0]: weight must be positive")
    boolean = client.post("/v1/worst-case", json={**body, "graph": {"edges": [["a", "b", True], ["b", "c", 1]]}})
    assert boolean.status_code == 422 and boolean.json()["errors"][0]["field"].startswith("graph.edges"), boolean.text
    fam = client.post(
        "/v1/worst-case",
        json={"model": "SI", "alpha": "1/2", "budget": 8, "graph": {"family": "les-miserables", "weight": "weight"}},
    ).json()
    assert fam["graph"]["weighted"] and "does not use" not in fam["note"]
    plain = client.post(
        "/v1/worst-case", json={"model": "SI", "alpha": "1/2", "budget": 8, "graph": {"family": "les-miserables"}}
    ).json()
    assert (
        not plain["graph"]["weighted"] and "'weight' attribute that this unweighted call does not use" in plain["note"]
    )


def test_validate_takes_a_plain_static_placement(client):
    """Issue 21: {x_adversaries, y_adversaries} is a static placement; kind defaults to static."""
    grid = {"family": "grid", "rows": 4, "cols": 4}
    holders = ["0,1", "0,2", "1,0", "1,1", "1,2", "1,3", "2,1", "2,2"]
    v = client.post(
        "/v1/validate", json={"alpha": "3/10", "profile": "y" * 16, "graph": grid, "policy": {"y_adversaries": holders}}
    )
    assert v.status_code == 200, v.text
    assert v.json()["target_unique"] and v.json()["efficiency"]["exact"] == "10/13"


@pytest.mark.parametrize(
    "extra, words",
    [
        ({"n": 4}, "the graph gives the agents"),
        ({"k": 2}, "k is a ring's connectivity"),
        ({"offensive": "free"}, "offensive adversary of DI"),
        ({"cross_check": True}, "re-validated by a minimum cut"),
    ],
)
def test_each_ring_option_refused_on_a_graph_says_why(client, extra, words):
    r = client.post("/v1/worst-case", json={"model": "SI", "alpha": "1/2", "budget": 2, "graph": SQUARE, **extra})
    err = r.json()["errors"][0]
    assert r.status_code == 422 and err["field"] == next(iter(extra)) and words in err["message"], r.text


def test_a_graph_over_the_size_limit_names_the_setting_and_the_surfaces_that_take_more(client):
    torus = {"family": "torus", "rows": 50, "cols": 50}
    r = client.post("/v1/worst-case", json={"model": "SI", "alpha": "1/2", "budget": 2, "graph": torus})
    reason = r.json()["errors"][0]["message"]
    assert r.status_code == 422 and "ADVCOORD_MAX_GRAPH_MILP_AGENTS" in reason and "command line" in reason


def test_a_long_path_past_the_milp_limit_is_answered_by_its_segment_dp(client):
    body = {"model": "SI", "alpha": "3/10", "gamma": "3/5", "graph": {"family": "path", "n": 5000}}
    wc = client.post("/v1/worst-case", json=body).json()
    assert wc["proven"] and wc["certificate"]["method"] == "path-dp" and wc["efficiency"]["exact"] == "42987/64987"
    r = client.post("/v1/worst-case", json={**body, "protected": [0]})
    assert r.status_code == 422 and "ADVCOORD_MAX_GRAPH_MILP_AGENTS" in r.json()["errors"][0]["message"]


def test_a_long_cycle_past_the_milp_limit_is_answered_by_the_ring_dp(client):
    body = {"model": "SI", "alpha": "3/10", "gamma": "3/5", "graph": {"family": "ring", "n": 5000}}
    wc = client.post("/v1/worst-case", json=body).json()
    assert wc["proven"] and wc["certificate"]["method"] == "ring-dp" and wc["efficiency"]["exact"] == "43/65"


def test_worst_case_with_protected_agents_over_http(client):
    body = {"model": "SI", "alpha": "1/2", "budget": 5, "graph": {"family": "ring", "n": 12}}
    p = client.post(
        "/v1/protect", json={"alpha": "1/2", "budget": 5, "graph": {"family": "ring", "n": 12}, "protect": 3}
    ).json()
    wc = client.post("/v1/worst-case", json={**body, "protected": p["protected"]}).json()
    assert wc["proven"] and wc["protected"] == p["protected"] and wc["efficiency"] == p["efficiency"]
    plain = client.post("/v1/worst-case", json=body).json()
    assert plain["protected"] is None and plain["efficiency"]["exact"] == "13/18"
    r = client.post("/v1/worst-case", json={"model": "SI", "alpha": "1/2", "gamma": "1/2", "n": 10, "protected": [0]})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "protected"


EDGE_LISTS = [
    ("a b\nb c\n# a comment\n'c d' a  # quoted label\nloner\n", None),
    ("1 2\n2 3\n3 1\n", None),
    ("a b 3/2\nb c 0.5\n", "weight"),
]
BAD_EDGE_LISTS = [
    ("a b\nb c d e\n", None, "line 2: expected u v, got 4 entries"),
    ("a b\nb c 2\n", None, "line 2: expected u v (a third column is a weight only "),
    ("a b 1\nb c\n", "weight", "line 2: expected u v w"),
    ("a a\n", None, "line 1: self-loop at a"),
    ("a b\nb a\n", None, "line 2: edge b–a appears twice"),
    ("a 'b\n", None, "line 1: No closing quotation"),
]


@pytest.mark.parametrize("text, weight", EDGE_LISTS)
def test_http_text_and_a_cli_file_read_the_same_graph(client, tmp_path, text, weight):
    """Issue 21: one edge-list reader for the command line, HTTP and the page."""
    from solvers.graph.read.files import read_graph_file

    path = tmp_path / "net.edgelist"
    path.write_text(text)
    g = read_graph_file(path, weight=weight)
    body = {"graph": {"text": text, **({"weight": weight} if weight else {})}}
    lay = client.post("/v1/layout", json=body).json()
    assert lay["graph"]["labels"] == list(g.labels) and lay["graph"]["weighted"] == g.weighted
    assert sorted(map(tuple, lay["edges"])) == sorted(map(tuple, g.edges.tolist()))


@pytest.mark.parametrize("text, weight, message", BAD_EDGE_LISTS)
def test_http_text_and_a_cli_file_refuse_the_same_lines(client, tmp_path, text, weight, message):
    from solvers import InvalidInput
    from solvers.graph.read.files import read_graph_file

    path = tmp_path / "net.edgelist"
    path.write_text(text)
    with pytest.raises(InvalidInput) as cli:
        read_graph_file(path, weight=weight)
    r = client.post("/v1/layout", json={"graph": {"text": text, **({"weight": weight} if weight else {})}})
    err = r.json()["errors"][0]
    assert r.status_code == 422 and err["field"] == "graph.text" and err["message"].startswith(message), r.text
    assert cli.value.reason.startswith(f"net.edgelist {message.split(' (')[0]}")


@pytest.mark.parametrize(
    "where",
    [{"n": 30}, {"graph": {"family": "ring", "n": 30}}],
    ids=["ring", "graph"],
)
def test_simulate_lanes_over_http_are_the_library_run(client, where):
    from solvers.ring.simulate import simulate

    ys = [3, 9, 14, 20]
    kw = dict(alpha="1/2", beta=1, steps=5000, replicas=2, lanes=64, initial="random")
    if "n" in where:  # the library first: its compiled kernels are cached for the workers
        lib = simulate(**kw, n=30, policy=Policy("static", 30, y_adversaries=tuple(ys)))
    else:
        lib = simulate(**kw, graph=where["graph"], policy={"y_adversaries": ys})
    body = {**kw, **where, "policy": {"kind": "static", "y_adversaries": ys}}
    r = client.post("/v1/simulate", json=body)
    assert r.status_code == 200, r.text
    sim = r.json()["simulation"]
    assert sim["lanes"] == 64 and sim["replica_means"] == list(lib.replica_means)


@pytest.mark.parametrize(
    "body",
    [
        {"n": 10, "lanes": 2, "attack": {"model": "DI", "gamma": "3/5"}},
        {"n": 10, "lanes": 65, "attack": {"model": "SI", "gamma": "3/5"}},
        {"n": 10, "lanes": 0, "attack": {"model": "SI", "gamma": "3/5"}},
    ],
)
def test_bad_lanes_over_http_name_the_field(client, body):
    r = client.post("/v1/simulate", json={"alpha": "1/2", "beta": 1, "steps": 100, **body})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == "lanes", r.text


def test_a_di_policy_table_is_evaluated_over_http_as_in_the_library(client):
    from solvers.ring.stability import validate

    table = {"xxxx": [{"y_adversaries": ["a"]}], "yxxx": [{"y_adversaries": ["b"]}, {"y_adversaries": ["d"]}]}
    body = {"alpha": "1/2", "profile": "yyyy", "graph": {"edges": SQUARE["edges"][:4]}}
    r = client.post("/v1/validate", json={**body, "policy": {"kind": "table", "table": table, "budget": 1}})
    assert r.status_code == 200, r.text
    bare = client.post("/v1/validate", json={**body, "policy": {"table": table, "budget": 1}})  # the library's form
    assert bare.status_code == 200 and bare.json() == r.json(), bare.text
    lib = validate(alpha="1/2", profile="yyyy", policy={"table": table, "budget": 1}, graph=body["graph"])
    got = r.json()
    assert got["method"] == "resistance-trees" and got["efficiency"]["exact"] == str(lib.efficiency)
    assert (got["target_stable"], got["target_unique"], got["stable_states"]) == (
        lib.target_stable,
        lib.target_unique,
        lib.stable_states,
    )


@pytest.mark.parametrize(
    "policy, graph, field",
    [
        ({"kind": "table"}, True, "policy.table"),
        (
            {"kind": "table", "table": {"xxxx": [{"y_adversaries": ["q"]}]}},
            True,
            "policy.table.xxxx[0].y_adversaries[0]",
        ),
        (
            {"kind": "table", "table": {"xxxx": [{"y_adversaries": ["a", "b"]}]}, "budget": 1},
            True,
            "policy.table.xxxx[0]",
        ),
        ({"kind": "table", "table": {"xxxx": [{}]}}, False, "policy.table"),
        ({"kind": "aggressive", "target": "xxyy"}, True, "policy.kind"),
        ({"kind": "static", "table": {"xxxx": [{"y_adversaries": ["a"]}]}}, True, "policy.kind"),
    ],
)
def test_bad_di_tables_over_http_name_the_field(client, policy, graph, field):
    body = {"alpha": "1/2", "profile": "xxyy", "policy": policy}
    if graph:
        body["graph"] = {"edges": SQUARE["edges"][:4]}
    r = client.post("/v1/validate", json=body)
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text


@pytest.mark.parametrize("letters", [3, 5, 17])
def test_a_table_key_of_the_wrong_length_gets_the_librarys_message(client, letters):
    """A state of 17 letters on a 4-agent graph is answered as the library answers it, not
    with a schema's limit on the key's length."""
    key = "x" * letters
    policy = {"kind": "table", "table": {key: [{"y_adversaries": ["a"]}]}}
    body = {"alpha": "1/2", "profile": "xxyy", "policy": policy, "graph": {"edges": SQUARE["edges"][:4]}}
    r = client.post("/v1/validate", json=body)
    error = r.json()["errors"][0]
    assert r.status_code == 422 and error["field"] == f"policy.table.{key}", r.text
    assert "a state is 4 letters x or y" in r.text


def test_the_di_worst_case_on_a_graph_over_http_is_the_librarys(client):
    from solvers import worst_case

    path = {"family": "path", "n": 3}
    body = {"model": "DI", "alpha": "1/2", "budget": 1, "graph": path, "time_limit": 3}
    r = client.post("/v1/worst-case", json=body)
    assert r.status_code == 200, r.text
    got = r.json()
    lib = worst_case("DI", alpha="1/2", budget=1, graph=path, time_limit=30)
    assert got["efficiency"]["exact"] == str(lib.efficiency) == "1/3" and got["proven"]
    assert got["dynamic"]["profile"] == lib.dynamic.profile and len(got["dynamic"]["table"]) == 8
    assert got["dynamic"]["table"] == lib.dynamic.table
    bad = client.post(
        "/v1/worst-case", json={"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 10, "randomized": True}
    )
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"] == "randomized"


def test_an_edge_list_is_counted_by_its_agents_not_its_edges(client):
    """A 2000-agent star as 1999 edges is within the 2000-agent limit (it was refused as
    'up to 3998 agents'); one more leaf is over it."""
    star = {"model": "SI", "alpha": "1/2", "gamma": "1/5"}
    r = client.post("/v1/worst-case", json={**star, "graph": {"edges": [[0, j] for j in range(1, 2000)]}})
    assert r.status_code == 200, r.text
    assert r.json()["proven"] and r.json()["certificate"]["method"] == "forest-dp"
    chorded = {"edges": [[j, (j + 1) % 2001] for j in range(2001)] + [[0, 1000]]}  # no DP takes it
    r = client.post("/v1/worst-case", json={**star, "graph": chorded})
    assert r.status_code == 422 and "got up to 2001" in r.json()["errors"][0]["message"]


def test_a_forest_past_the_milp_limit_is_answered_by_its_dynamic_program(client):
    """No MILP runs on a forest the DP answers in time, so the MILP's agent limit does not
    apply to it (up to the service's graph limit); its answer equals the library's."""
    from solvers import worst_case

    tree = {"edges": [[0, j] for j in range(1, 2500)]}  # a star: its DP takes a tenth of a second
    r = client.post("/v1/worst-case", json={"model": "SI", "alpha": "1/2", "gamma": "1/5", "graph": tree})
    assert r.status_code == 200, r.text
    lib = worst_case("SI", alpha="1/2", gamma="1/5", graph=tree, time_limit=3)
    assert r.json()["proven"] and r.json()["efficiency"]["exact"] == str(lib.efficiency)
    milp = client.post(
        "/v1/worst-case", json={"model": "SI", "alpha": "1/2", "gamma": "1/5", "graph": tree, "method": "milp"}
    )
    assert milp.status_code == 422 and "got up to 2500" in milp.json()["errors"][0]["message"]


def test_di_past_16_agents_answers_an_interval(client):
    body = {"model": "DI", "alpha": "3/10", "gamma": "3/5", "graph": {"family": "ring", "n": 20}}
    r = client.post("/v1/worst-case", json=body).json()
    assert r["efficiency"]["exact"] == "31/52" and r["lower_bound"]["exact"] == "0" and not r["proven"]
    assert r["method"] == "ring-aggressive" and r["policy"] == "aggressive"
    from solvers import worst_case

    strict = client.post("/v1/worst-case", json={**body, "ties": "strict"}).json()
    lib = worst_case("DI", alpha="3/10", gamma="3/5", graph={"family": "ring", "n": 20}, ties="strict")
    assert strict["lower_bound"]["exact"] == str(lib.lower_bound) == "28/65" and not strict["proven"]
