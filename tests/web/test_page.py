"""The web page in a real browser (issue 13): it loads clean and stays on 127.0.0.1, the α
slider moves the curves to exactly what /v1/curve says, the ring and the graph attacks are
drawn as the API answers them, errors show the API's own message next to the field, the
simulation and jobs panels work, keyboard and narrow windows, a screenshot of every panel."""

from __future__ import annotations

import json
from fractions import Fraction
import re

import pytest
from playwright.sync_api import expect

TABLE_GAMMAS = ["0", "1/10", "1/5", "3/10", "2/5", "1/2", "3/5", "7/10", "4/5", "9/10", "1"]
PANELS = ["curves", "ring", "graph", "sim", "jobs"]


def _open(page, panel="curves"):
    page.goto(f"/#{panel}")
    page.wait_for_selector("body[data-ready=true]")
    return page.locator(f"#panel-{panel}")


def _post(page, path, body):
    r = page.request.post(path, data=body)
    assert r.ok, r.text()
    return r.json()


def _wait_idle(panel):
    expect(panel).not_to_have_attribute("aria-busy", "true", timeout=60_000)


def test_every_panel_loads_without_errors_or_outside_requests(page, screenshots):
    _open(page)
    page.wait_for_selector("#curves-plot polyline")
    for name in PANELS:
        page.click(f"#tab-{name}")
        panel = page.locator(f"#panel-{name}")
        expect(panel).to_be_visible()
        _wait_idle(panel)
    expect(page.locator("#sim-plot .trace")).to_have_count(1, timeout=60_000)
    hosts = {re.match(r"https?://([^/:]+)", u).group(1) for u in page.watch.requests if u.startswith("http")}
    assert hosts == {"127.0.0.1"}
    assert any("/v1/figure-data" in u for u in page.watch.requests)


def test_moving_the_alpha_slider_redraws_the_curves_with_the_apis_values(page):
    panel = _open(page)
    expect(panel).to_have_attribute("data-alpha", "1/2", timeout=30_000)
    before = page.locator("#curves-plot polyline[data-model=SI]").get_attribute("points")
    calls = []
    page.on("request", lambda r: "/v1/figure-data" in r.url and calls.append(r.url))
    slider = page.locator("#curves-alpha-slider")
    slider.focus()
    for _ in range(20):  # 0.50 → 0.30, one key press at a time
        page.keyboard.press("ArrowLeft")
    expect(page.locator("#curves-alpha")).to_have_value("0.3")
    expect(panel).to_have_attribute("data-alpha", "3/10", timeout=30_000)
    _wait_idle(panel)
    assert len(calls) < 5, calls  # debounced: not a request per key press
    assert page.locator("#curves-plot polyline[data-model=SI]").get_attribute("points") != before
    for model in ("SI", "DI", "SU", "DU"):
        curve = _post(page, "/v1/curve", {"model": model, "alpha": "3/10", "gammas": TABLE_GAMMAS})
        shown = page.locator(f"#curves-table td[data-model={model}]").all_inner_texts()
        assert shown == [p["efficiency"]["exact"] for p in curve["points"]], model


def test_hover_shows_the_exact_value_and_the_segment_patterns(page):
    panel = _open(page)
    expect(panel).to_have_attribute("data-alpha", "1/2", timeout=30_000)
    plot = page.locator("#curves-plot")
    box = plot.bounding_box()
    left, right, width = map(float, plot.get_attribute("data-gamma-axis").split())
    page.mouse.move(box["x"] + box["width"] * (left + 0.5 * (right - left)) / width, box["y"] + box["height"] / 2)
    si = page.locator("#curves-hover [data-model=SI]")
    expect(si).to_contain_text("η(1/2) = ")
    curve = _post(page, "/v1/curve", {"model": "SI", "alpha": "1/2", "gammas": ["1/2"]})
    expect(si).to_contain_text(f"η(1/2) = {curve['points'][0]['efficiency']['exact']}")
    wc = _post(page, "/v1/worst-case", {"model": "SI", "alpha": "1/2", "gamma": "1/2", "method": "exact"})
    kinds = {p["kind"] for p in wc["patterns"]}
    expect(si.locator(".patterns")).not_to_have_text("…", timeout=30_000)
    text = si.locator(".patterns").inner_text()
    assert all(k in text for k in kinds if k != "pattern") and text


@pytest.mark.parametrize(
    "model, alpha, gamma, n, ties", [("SI", "3/10", "1/2", 20, "adversary"), ("DI", "1/2", "3/5", 30, "strict")]
)
def test_the_ring_attack_is_drawn_with_its_agents_and_adversaries(page, model, alpha, gamma, n, ties):
    panel = _open(page, "ring")
    _wait_idle(panel)
    page.select_option("#ring-model", model)
    page.fill("#ring-alpha", alpha)
    page.fill("#ring-gamma", gamma)
    page.fill("#ring-n", str(n))
    page.select_option("#ring-ties", ties)
    page.click("#ring-form button[type=submit]")
    _wait_idle(panel)
    attack = _post(page, "/v1/realize", {"model": model, "alpha": alpha, "gamma": gamma, "n": n, "ties": ties})
    expect(page.locator("#ring-plot .agent")).to_have_count(n)
    actions = page.locator("#ring-plot .agent").evaluate_all("els => els.map(e => e.dataset.action).join('')")
    assert actions == attack["profile"]
    placed = attack["placement_at_target"]
    expect(page.locator("#ring-plot .adversary[data-kind=x]")).to_have_count(len(placed["x_adversaries"]))
    expect(page.locator("#ring-plot .adversary[data-kind=y]")).to_have_count(len(placed["y_adversaries"]))
    expect(page.locator("#ring-summary")).to_contain_text(attack["efficiency"]["exact"])
    expect(page.locator("#ring-summary")).to_contain_text("certificate optimal")


def test_a_bad_alpha_shows_the_apis_message_next_to_the_field(page):
    page.watch.allow_client_errors = True
    panel = _open(page)
    _wait_idle(panel)
    page.fill("#curves-alpha", "1")
    problem = page.request.get("/v1/figure-data?alpha=1").json()
    error = page.locator("#curves-alpha-error")
    expect(error).to_have_text(problem["detail"], timeout=30_000)
    assert problem["detail"].startswith("alpha: ")
    expect(page.locator("#curves-alpha")).to_have_attribute("aria-invalid", "true")
    page.fill("#curves-alpha", "2/5")
    expect(error).to_be_hidden(timeout=30_000)


def test_a_bad_ring_size_shows_the_apis_message(page):
    page.watch.allow_client_errors = True
    panel = _open(page, "ring")
    _wait_idle(panel)
    page.fill("#ring-n", "2")
    page.click("#ring-form button[type=submit]")
    problem = page.request.post(
        "/v1/realize", data={"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 2, "ties": "strict"}
    ).json()
    expect(page.locator("#ring-n-error")).to_have_text(problem["detail"], timeout=30_000)


def test_the_graph_attack_and_the_protected_agents_are_drawn(page):
    panel = _open(page, "graph")
    _wait_idle(panel)
    body = {"alpha": "1/2", "gamma": "1/5", "graph": {"family": "florentine"}, "ties": "adversary"}
    page.fill("#graph-alpha", body["alpha"])
    page.fill("#graph-gamma", body["gamma"])
    page.click("#graph-form button[type=submit]")
    _wait_idle(panel)
    wc = _post(page, "/v1/worst-case", {"model": "SI", **body})
    expect(page.locator("#graph-plot .agent")).to_have_count(15)
    expect(page.locator("#graph-plot .adversary")).to_have_count(
        len(wc["attack"]["y_adversaries"]) + len(wc["attack"]["x_adversaries"])
    )
    expect(page.locator("#graph-summary")).to_contain_text(wc["efficiency"]["exact"])
    page.fill("#graph-protect", "1")
    page.click("#graph-form button[type=submit]")
    _wait_idle(panel)
    prot = _post(page, "/v1/protect", {**body, "protect": 1})
    assert prot["protected"] == ["Salviati"]
    expect(page.locator("#graph-plot .protected")).to_have_count(1)
    assert page.locator("#graph-plot .protected").get_attribute("data-agent") == "Salviati"
    left = page.locator('#graph-summary dd[data-term="worst case left V(1)"]')
    expect(left).to_contain_text(f"{prot['efficiency']['exact']} ≈")
    expect(page.locator('#graph-summary dd[data-term="V(0), nobody protected"]')).to_have_text(
        prot["unprotected"]["exact"]
    )


def test_an_edge_list_with_a_bad_line_shows_the_apis_message(page):
    page.watch.allow_client_errors = True
    panel = _open(page, "graph")
    _wait_idle(panel)
    page.select_option("#graph-source", "edges")
    expect(page.locator("#graph-n")).to_be_hidden()
    page.fill("#graph-edges", "a b\nb c d e")  # four entries: neither an edge nor a weighted edge
    page.click("#graph-form button[type=submit]")
    slot = page.locator("[data-field='graph.text'] .error")
    expect(slot).to_contain_text("graph.text: line 2: expected u v, got 4 entries", timeout=30_000)


def test_the_ring_attack_is_simulated_against_its_exact_value(page):
    panel = _open(page, "ring")
    _wait_idle(panel)
    page.click("#ring-simulate")
    sim = page.locator("#panel-sim")
    expect(sim).to_be_visible()
    expect(page.locator("#sim-plot .trace")).to_have_attribute("data-windows", "100", timeout=60_000)
    attack = _post(page, "/v1/realize", {"model": "DI", "alpha": "1/2", "gamma": "3/5", "n": 30, "ties": "strict"})
    expect(page.locator("#sim-plot .eta")).to_have_attribute("data-eta", attack["efficiency"]["exact"])
    expect(page.locator("#sim-summary")).to_contain_text("time at the target")


def test_a_long_request_shows_a_busy_state(page):
    panel = _open(page, "sim")
    _wait_idle(panel)
    page.fill("#sim-beta", "0.5")
    page.fill("#sim-steps", "3000000")
    page.fill("#sim-replicas", "1")
    page.click("#sim-form button[type=submit]")
    expect(panel.locator(".busy")).to_have_class(re.compile(r"\bon\b"), timeout=5_000)
    expect(panel.locator("button[type=submit]")).to_be_disabled()
    _wait_idle(panel)
    expect(panel.locator(".busy")).not_to_have_class(re.compile(r"\bon\b"))


def test_jobs_are_listed_with_progress_and_can_be_cancelled_and_downloaded(page):
    panel = _open(page, "jobs")
    page.click("#jobs-form button[type=submit]")
    first = page.locator("#jobs-table tbody tr").first
    expect(first).to_have_attribute("data-state", "done", timeout=120_000)
    expect(first.locator("progress")).to_have_attribute("value", "12")
    job = first.get_attribute("data-job")
    csv = page.request.get(first.locator("a", has_text="CSV").get_attribute("href"))
    assert csv.ok and csv.headers["content-type"].startswith("text/csv") and csv.text().count("\n") == 13
    slow = {
        "operation": "worst-case",
        "cases": [
            {
                "model": "SI",
                "alpha": "3/10",
                "gamma": "1/2",
                "time_limit": 120,
                "graph": {"family": "grid", "rows": 2, "cols": 20},
            }
        ]
        * 3,
    }
    page.fill("#jobs-spec", json.dumps(slow))
    page.click("#jobs-form button[type=submit]")
    newest = page.locator("#jobs-table tbody tr").first
    expect(newest).not_to_have_attribute("data-job", job, timeout=30_000)
    newest.get_by_role("button", name=re.compile("cancel")).click()
    expect(newest).to_have_attribute("data-state", "cancelled", timeout=30_000)
    page.watch.allow_client_errors = True
    page.fill("#jobs-spec", '{"operation": "worst-case", "cases": [{"model": "SI", "alpha": 1}]}')
    page.click("#jobs-form button[type=submit]")
    expect(panel.locator("[data-field=spec] .error")).to_contain_text("cases[0].alpha", timeout=30_000)


def test_the_tabs_and_every_control_work_from_the_keyboard(page):
    _open(page)
    page.focus("#tab-curves")
    page.keyboard.press("ArrowRight")
    expect(page.locator("#panel-ring")).to_be_visible()
    expect(page.locator("#tab-ring")).to_be_focused()
    page.keyboard.press("End")
    expect(page.locator("#panel-jobs")).to_be_visible()
    unlabelled = page.evaluate("""() => [...document.querySelectorAll('input, select, textarea')]
        .filter(e => !e.labels?.length && !e.getAttribute('aria-label')).map(e => e.id || e.name)""")
    assert unlabelled == []


@pytest.mark.parametrize("viewport", ["desktop", "narrow"])
def test_a_screenshot_of_every_panel(request, viewport, screenshots):
    page = request.getfixturevalue("page" if viewport == "desktop" else "narrow_page")
    for name in PANELS:
        panel = _open(page, name)
        _wait_idle(panel)
        if name == "curves":
            expect(page.locator("#curves-hover .patterns").first).not_to_have_text("…", timeout=30_000)
        if name == "sim":
            expect(page.locator("#sim-plot .trace")).to_have_count(1, timeout=60_000)
        if name == "jobs":
            expect(page.locator("#jobs-table tbody tr").first).to_be_visible()
        overflow = page.evaluate("() => document.documentElement.scrollWidth - window.innerWidth")
        assert overflow <= 0, f"{name} scrolls sideways by {overflow} px"
        page.screenshot(path=str(screenshots / f"{viewport}-{name}.png"), full_page=True)
        assert (screenshots / f"{viewport}-{name}.png").stat().st_size > 10_000


def test_the_graph_attack_is_simulated_from_its_target(page):
    panel = _open(page, "graph")
    _wait_idle(panel)
    page.click("#graph-simulate")
    expect(page.locator("#panel-sim")).to_be_visible()
    expect(page.locator("#sim-attack")).to_contain_text("SI on florentine")
    expect(page.locator("#sim-plot .trace")).to_have_attribute("data-windows", "100", timeout=60_000)
    wc = _post(
        page, "/v1/worst-case", {"model": "SI", "alpha": "3/10", "gamma": "2/5", "graph": {"family": "florentine"}}
    )
    expect(page.locator("#sim-plot .eta")).to_have_attribute("data-eta", wc["attack"]["efficiency"]["exact"])


def test_jumps_are_drawn_as_jumps_and_gamma_sat_is_marked(page):
    panel = _open(page)
    expect(panel).to_have_attribute("data-alpha", "1/2", timeout=30_000)
    for model in ("SI", "SU"):
        expect(page.locator(f"#curves-plot [data-model={model}] .jump-value")).to_have_count(0)
    for model in ("DI", "DU"):
        group = page.locator(f"#curves-plot .series-group[data-model={model}]")
        value = float(group.locator(".jump-value").get_attribute("cy"))
        limit = float(group.locator(".jump-limit").get_attribute("cy"))
        first_y = float(group.locator("polyline").get_attribute("points").split()[0].split(",")[1])
        assert value < limit and abs(first_y - limit) < 0.01  # the line starts at the limit: no vertical segment
    sat = page.request.get("/v1/saturation?alpha=1/2").json()
    assert page.locator("#curves-plot .sat[data-model=SI]").get_attribute("data-gamma") == sat["gamma_sat_si"]["exact"]
    assert page.locator("#curves-plot .sat[data-model=DI]").get_attribute("data-gamma") == sat["gamma_sat_di"]["exact"]


def _crossing(c: dict, a: dict, b: dict) -> str:
    """The CLI's wording of one crossing (solvers/cli/compare.py): the orders of the points
    strictly between its two budgets, when there are any."""
    low, high = Fraction(a["exact"]), Fraction(b["exact"])
    between = sorted({p["order"] for p in c["points"] if low < Fraction(p["gamma"]["exact"]) < high})
    return f"{a['exact']} and {b['exact']}" + (f" ({', '.join(between)} in between)" if between else "")


def test_the_four_classes_are_compared_on_the_graph_as_the_api_answers(page, screenshots):
    panel = _open(page, "graph")
    _wait_idle(panel)
    page.select_option("#graph-source", "ring")
    page.fill("#graph-n", "8")
    page.click("#graph-compare")
    rows = page.locator("#graph-comparison table.compare tbody tr")
    expect(rows).to_have_count(6, timeout=60_000)
    body = {"alpha": "3/10", "graph": {"family": "ring", "n": 8}, "ties": "adversary", "points": 6, "samples": 100}
    c = _post(page, "/v1/compare", {**body, "models": ["SI", "SU", "DU"]})
    assert [rows.nth(i).get_attribute("data-order") for i in range(6)] == [p["order"] for p in c["points"]]
    expect(page.locator("#graph-comparison .crossing")).to_have_text(
        "SI and DU cross between γ = " + "; ".join(_crossing(c, a, b) for a, b in c["crossings"])
    )
    expect(page.locator("#graph-comparison img.compare-figure")).to_be_visible()
    panel.screenshot(path=str(screenshots / "desktop-graph-compare.png"))


def test_the_comparisons_budgets_are_chosen_on_the_page(page):
    panel = _open(page, "graph")
    _wait_idle(panel)
    page.select_option("#graph-source", "ring")
    page.fill("#graph-n", "8")
    page.fill("#graph-compare-points", "3")
    page.click("#graph-compare")
    rows = page.locator("#graph-comparison table.compare tbody tr")
    expect(rows).to_have_count(3, timeout=60_000)
    expect(rows.nth(1).locator("td").first).to_have_text("1/2")
    page.watch.allow_client_errors = True
    page.fill("#graph-compare-points", "1")
    page.click("#graph-compare")
    expect(panel.locator('[data-field="compare"] .error')).to_contain_text("points")
