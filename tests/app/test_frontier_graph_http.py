"""The DI frontier policy simulated on a graph over HTTP (issue 22, item 4): the library's run."""

import networkx as nx
import pytest

from solvers import simulate

RUN = {"alpha": "3/10", "beta": 1, "steps": 20000, "replicas": 2, "seed": 3, "initial": "all-x"}


def test_the_frontier_policy_over_http_is_the_library_run(client):
    policy = {"kind": "frontier", "budget": 4}
    r = client.post("/v1/simulate", json={**RUN, "graph": {"family": "karate"}, "policy": policy})
    assert r.status_code == 200, r.text
    lib = simulate(graph=nx.karate_club_graph(), policy={"kind": "frontier", "budget": 4}, **RUN)
    sim = r.json()["simulation"]
    assert sim["flips"] == lib.flips > 0 and sim["mean_efficiency"] == lib.mean_efficiency
    assert sim["time_at_target"] == lib.time_at_target


def test_the_frontier_policy_aimed_at_a_target_over_http_is_the_library_run(client):
    target = "xy" * 17
    policy = {"kind": "frontier", "budget": 4, "target": target}
    r = client.post("/v1/simulate", json={**RUN, "graph": {"family": "karate"}, "policy": policy})
    assert r.status_code == 200, r.text
    lib = simulate(graph=nx.karate_club_graph(), policy=policy, **RUN)
    sim = r.json()["simulation"]
    assert sim["flips"] == lib.flips > 0 and sim["time_at_target"] == lib.time_at_target


@pytest.mark.parametrize(
    "policy, field",
    [
        ({"kind": "frontier"}, "policy.budget"),
        ({"kind": "frontier", "budget": 35}, "policy.budget"),
        ({"kind": "frontier", "budget": 1, "y_adversaries": [0]}, "policy.y_adversaries"),
        ({"kind": "aggressive"}, "policy.kind"),
        ({"kind": "frontier", "budget": 1, "target": "xy"}, "policy.target"),
    ],
)
def test_bad_graph_policies_name_the_field(client, policy, field):
    r = client.post("/v1/simulate", json={**RUN, "graph": {"family": "karate"}, "policy": policy})
    assert r.status_code == 422 and r.json()["errors"][0]["field"] == field, r.text
    assert r.headers["content-type"].startswith("application/problem+json")


def test_a_policy_table_over_http_is_the_library_run(client):
    """kind table on a graph (the DI worst case's form, here randomized in two states)."""
    table = {"xxxx": [{"y_adversaries": [1]}, {"y_adversaries": [2]}], "yyxx": [{"x_adversaries": [2]}, {}]}
    policy = {"kind": "table", "table": table, "target": "yyyy", "budget": 1}
    body = {**RUN, "graph": {"family": "path", "n": 4}, "policy": policy}
    r = client.post("/v1/simulate", json=body)
    assert r.status_code == 200, r.text
    lib = simulate(graph=nx.path_graph(4), policy={"table": table, "target": "yyyy", "budget": 1}, **RUN)
    sim = r.json()["simulation"]
    assert sim["flips"] == lib.flips > 0 and sim["mean_efficiency"] == lib.mean_efficiency
    bad = client.post("/v1/simulate", json={**body, "policy": {**policy, "budget": 0}})
    assert bad.status_code == 422 and bad.json()["errors"][0]["field"].startswith("policy.table.")
