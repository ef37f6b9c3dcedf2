"""The text of ``advcoord worst-case``: a ring's worst profile and its patterns, a graph's
static attack, or a DI policy found on a graph; each with its certificate and note."""

from __future__ import annotations

from .text import efficiency_text, shown_labels, shown_profile

__all__ = ["print_worst_case"]


def print_worst_case(wc, code: int) -> int:
    """Print ``wc`` (a :class:`~solvers.results.WorstCase`) and return ``code``."""
    if not wc.proven:
        print("NOT PROVEN: the worst case lies in the interval below; the attack shown reaches its upper end")
    if wc.dynamic is not None:
        return _print_graph_dynamic(wc, code)
    if wc.attack is not None:
        return _print_graph_worst_case(wc, code)
    return _print_ring_worst_case(wc, code)


def _print_ring_worst_case(wc, code: int) -> int:
    where = "n → ∞" if wc.n is None else f"n = {wc.n}, budget ⌊γn⌋ = {wc.budget}"
    if wc.graph is not None:
        where = f"on {wc.graph.name}, {wc.graph.agents} agents, budget {wc.budget}"
    print(f"{wc.model}  α = {wc.alpha}  γ = {wc.gamma}  ({where}, ties = {wc.ties})")
    print(f"{efficiency_text(wc.efficiency, wc.lower_bound, wc.proven)}   policy: {wc.policy}   method: {wc.method}")
    for p in wc.patterns:
        amount = f"share {p.share}" if p.share is not None else f"× {p.repetitions}"
        shape = f"x^{p.lx} y^{p.ly}" if p.kind == "pattern" else p.kind
        need = "" if p.adversaries is None else f", {p.adversaries} adversaries each"
        print(f"  {shape:<14} {amount}{need}")
    if wc.offensive_adversaries:
        print(f"  + {wc.offensive_adversaries} offensive adversary (Definition 3)")
    free = wc.offensive_adversaries if wc.offensive == "free" else 0  # given outside the budget
    used = (
        f"{wc.adversaries_used - free} of {wc.budget} adversaries"
        if wc.adversaries_used is not None
        else f"{wc.adversaries_per_agent} adversaries per agent"
    )
    print(f"uses {used}" + (f", plus {free} offensive one given free" if free else ""))
    cert = wc.certificate
    if cert is not None:
        exact_steps = sum(s.source == "exact" for r in cert.rounds for s in r.trace)
        check = "" if cert.cross_check is None else f", exact method: {cert.cross_check}"
        print(
            f"certificate: {cert.status.value} ({cert.solves} HiGHS solves, {exact_steps} exact pricing steps, "
            f"{len(cert.rounds)} rounds, {cert.nodes} nodes{check}) {cert.message}".rstrip()
        )
    return _with_note(wc, code)


def _with_note(wc, code: int) -> int:
    if wc.note:
        print(f"note: {wc.note}")
    return code


def _print_graph_worst_case(wc, code: int) -> int:
    g, att, cert = wc.graph, wc.attack, wc.certificate
    print(
        f"{wc.model} on {g.name} ({g.agents} agents, {g.edges} edges)  α = {wc.alpha}  budget {wc.budget}  "
        f"ties = {wc.ties}"
    )
    print(f"{efficiency_text(wc.efficiency, wc.lower_bound, wc.proven)}   method: {wc.method}")
    if wc.protected is not None:
        print(f"protected ({len(wc.protected)}): {shown_labels(wc.protected)}")
    print(f"x-adversaries ({len(att.x_adversaries)}): {shown_labels(att.x_adversaries)}")
    print(f"y-adversaries ({len(att.y_adversaries)}): {shown_labels(att.y_adversaries)}")
    ys = [g.labels[i] for i, c in enumerate(att.profile) if c == "y"]
    print(f"agents at y in the target ({len(ys)}): {shown_labels(ys)}")
    bound = "-" if cert.lower_bound is None else f"{cert.lower_bound} ≈ {float(cert.lower_bound):.6f}"
    print(
        f"certificate: {cert.status.value}, proven lower bound {bound}, {cert.nodes} nodes, "
        f"{cert.solve_seconds:.2f} s {cert.message}".rstrip()
    )
    return _with_note(wc, code)


def _print_graph_dynamic(wc, code: int) -> int:
    g, d, cert = wc.graph, wc.dynamic, wc.certificate
    kind = "randomized" if d.randomized else "deterministic"
    print(f"DI ({kind} policies) on {g.name} ({g.agents} agents, {g.edges} edges)  α = {wc.alpha}  budget {wc.budget}")
    print(f"{efficiency_text(wc.efficiency, wc.lower_bound, wc.proven)}   method: {wc.method}   ties = {wc.ties}")
    si = f"{d.si_efficiency}" + ("" if d.si_proven else " (not proven in time: an upper bound)")
    print(f"target {shown_profile(d.profile)}   static worst case (SI): {si}")
    at = d.table[d.profile]
    print(f"at the target: {'; '.join(_placement_text(pl) for pl in at)}")
    busy = sum(1 for support in d.table.values() if any(pl["x_adversaries"] or pl["y_adversaries"] for pl in support))
    shape = "one placement per state" if d.deterministic else "some states draw among several placements"
    print(f"the policy places adversaries in {busy} of {len(d.table)} states ({shape}; --json prints every state)")
    print(f"search: {d.targets_decided} targets decided, {d.cut_rounds} master solves, {cert.solve_seconds:.2f} s")
    return _with_note(wc, code)


def _placement_text(pl: dict) -> str:
    parts = [
        f"{kind} on {shown_labels(pl[key])}"
        for kind, key in (("x", "x_adversaries"), ("y", "y_adversaries"))
        if pl[key]
    ]
    return ", ".join(parts) or "no adversary"
