"""``advcoord`` command line: worst-case, saturation, curve.  Bad input exits with status 2."""

from __future__ import annotations

import argparse
import json
import sys
from fractions import Fraction

from .api import MAX_CURVE_POINTS, curve, worst_case
from .milp import DEFAULT_TIME_LIMIT
from .closed_form import saturation
from .errors import InvalidInput
from .realize import realize
from .report import curve_json, ring_attack_json, saturation_json, simulation_json, table1_cell_json, worst_case_json
from .simulate import simulate
from .table1 import render_table1, table1

__all__ = ["main", "build_parser", "EXIT_INVALID", "EXIT_NOT_PROVEN"]

EXIT_INVALID = 2  # bad input: the message names the argument
EXIT_NOT_PROVEN = 3  # method=milp stopped before proving optimality (time limit, failure)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="advcoord", description="Exact worst cases of adversarial "
                                     "influence on log-linear learning in ring coordination games.")
    sub = parser.add_subparsers(dest="command", required=True)

    wc = sub.add_parser("worst-case", help="least efficiency an adversary can force")
    _common(wc)
    wc.add_argument("--gamma", required=True, help="budget fraction γ ∈ [0,1], e.g. 3/5 or 0.6")
    wc.add_argument("--json", action="store_true", help="print the result as JSON")
    wc.add_argument("--time-limit", type=float, default=DEFAULT_TIME_LIMIT, help="seconds for a MILP solve")
    wc.add_argument("--cross-check", action="store_true", help="also run the exact method (milp)")

    sat = sub.add_parser("saturation", help="Theorem 3.4: ℓ*, value, γ_sat for SI and DI")
    sat.add_argument("--alpha", required=True)
    sat.add_argument("--json", action="store_true")

    cv = sub.add_parser("curve", help="worst-case efficiency along γ = 0, 1/(P−1), …, 1")
    _common(cv)
    cv.add_argument("--points", type=int, default=101, help=f"grid points, 2..{MAX_CURVE_POINTS}")
    fmt = cv.add_mutually_exclusive_group()
    fmt.add_argument("--csv", action="store_true", help="print gamma,efficiency rows")
    fmt.add_argument("--json", action="store_true")
    sim = sub.add_parser("simulate", help="realize the worst-case attack on an n-ring and simulate it")
    sim.add_argument("--model", required=True, help="SI, DI, SU or DU")
    sim.add_argument("--alpha", required=True)
    sim.add_argument("--gamma", required=True)
    sim.add_argument("--n", type=int, required=True)
    sim.add_argument("--ties", default="adversary", choices=["adversary", "strict"])
    _simulation_options(sim)
    sim.add_argument("--replicas", type=int, default=1)
    sim.add_argument("--initial", default=None, help="target (default; DU: random), random, all-x, all-y or a profile")
    sim.add_argument("--json", action="store_true")

    tab = sub.add_parser("table1", help="the paper's Table 1: simulated vs exact, four models")
    tab.add_argument("--gamma", default="0.6")
    tab.add_argument("--reps", type=int, default=30)
    tab.add_argument("--ties", default="strict", choices=["adversary", "strict"])
    _simulation_options(tab)
    tab.add_argument("--json", action="store_true")
    return parser


def _simulation_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--beta", type=float, default=25.0)
    p.add_argument("--steps", type=int, default=1_000_000)
    p.add_argument("--seed", type=int, default=0)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", required=True, help="SI, DI, SU or DU")
    p.add_argument("--alpha", required=True, help="α ∈ [0,1), e.g. 3/10 or 0.3")
    p.add_argument("--n", type=int, default=None, help="ring size (SI/DI; default: n → ∞)")
    p.add_argument("--k", type=int, default=1, help="ring connectivity (SU/DU)")
    p.add_argument("--ties", default="adversary", choices=["adversary", "strict"])
    p.add_argument("--method", default=None, help="milp (worst-case default) or exact (curve default)")


def _print_worst_case(args) -> int:
    wc = worst_case(args.model, alpha=args.alpha, gamma=args.gamma, k=args.k, n=args.n,
                    ties=args.ties, method=args.method or "auto", time_limit=args.time_limit,
                    cross_check=args.cross_check)
    if args.json:
        print(json.dumps(worst_case_json(wc), indent=2))
        return 0 if wc.proven else EXIT_NOT_PROVEN
    if not wc.proven:
        print("NOT PROVEN: the number below is the best attack found, not the worst case")
    where = "n → ∞" if wc.n is None else f"n = {wc.n}, budget {wc.budget}"
    print(f"{wc.model}  α = {wc.alpha}  γ = {wc.gamma}  ({where}, ties = {wc.ties})")
    print(f"efficiency = {wc.efficiency}  ≈ {float(wc.efficiency):.6f}   policy: {wc.policy}")
    for p in wc.patterns:
        amount = f"share {p.share}" if p.share is not None else f"× {p.repetitions}"
        shape = f"x^{p.lx} y^{p.ly}" if p.kind == "pattern" else p.kind
        need = "" if p.adversaries is None else f", {p.adversaries} adversaries each"
        print(f"  {shape:<14} {amount}{need}")
    cert = wc.certificate
    if cert is not None:
        check = "" if cert.cross_check is None else f", exact method: {cert.cross_check}"
        print(f"certificate: {cert.status.value} ({cert.solves} HiGHS solves, {len(cert.rounds)} rounds, "
              f"{cert.nodes} nodes{check}) {cert.message}".rstrip())
    if wc.note:
        print(f"note: {wc.note}")
    return 0 if wc.proven else EXIT_NOT_PROVEN


def _print_saturation(args) -> None:
    s = saturation(args.alpha)
    if args.json:
        print(json.dumps(saturation_json(s), indent=2))
        return
    print(f"α = {s.alpha}: ℓ* = {s.ell_star}, value = {s.value} ≈ {float(s.value):.6f}")
    print(f"γ_sat SI = {s.gamma_sat_si} ≈ {float(s.gamma_sat_si):.6f}, "
          f"γ_sat DI = {s.gamma_sat_di} ≈ {float(s.gamma_sat_di):.6f}")


def _print_curve(args) -> None:
    if not 2 <= args.points <= MAX_CURVE_POINTS:
        raise InvalidInput("points", f"must be between 2 and {MAX_CURVE_POINTS}, got {args.points}")
    grid = [Fraction(i, args.points - 1) for i in range(args.points)]
    c = curve(args.model, alpha=args.alpha, gammas=grid, k=args.k, n=args.n, ties=args.ties,
              method=args.method or "exact")
    if args.json:
        print(json.dumps(curve_json(c), indent=2))
        return
    if args.csv:
        print("gamma,gamma_exact,efficiency,efficiency_exact")
    for g, e in zip(c.gammas, c.efficiencies):
        print(f"{float(g)},{g},{float(e)},{e}" if args.csv else f"{str(g):>10}  {float(e):.6f}  {e}")


def _print_simulation(args) -> None:
    attack = realize(args.model, alpha=args.alpha, gamma=args.gamma, n=args.n, ties=args.ties)
    initial = args.initial or ("random" if attack.model == "DU" else "target")
    res = simulate(alpha=args.alpha, beta=args.beta, n=args.n, policy=attack, steps=args.steps,
                   replicas=args.replicas, seed=args.seed, initial=initial)
    if args.json:
        print(json.dumps({"attack": ring_attack_json(attack), "simulation": simulation_json(res)}, indent=2))
        return
    print(f"{attack.model}  α = {attack.alpha}  γ = {attack.gamma}  n = {attack.n}  ({attack.policy.kind}, "
          f"{attack.adversaries_used} of {attack.budget} adversaries)")
    print(f"target {attack.profile}   exact η = {attack.efficiency} ≈ {float(attack.efficiency):.4f}")
    err = "" if res.stderr is None else f" ± {res.stderr:.4f}"
    at = "" if res.time_at_target is None else f", at target {res.time_at_target:.4f} of the time"
    print(f"simulated η = {res.mean_efficiency:.4f}{err} (β = {res.beta:g}, {res.replicas} × {res.steps} steps{at}; "
          f"{res.updates_per_second:.3g} updates/s)")


def _progress(done: int, total: int, label: str) -> None:
    width = 30
    filled = width * done // total
    print(f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {label:<24}", end="", file=sys.stderr,
          flush=True)
    if done == total:
        print(file=sys.stderr)


def _print_table1(args) -> None:
    cells = table1(gamma=args.gamma, reps=args.reps, steps=args.steps, beta=args.beta, ties=args.ties,
                   seed=args.seed, progress=_progress)
    if args.json:
        print(json.dumps([table1_cell_json(c) for c in cells], indent=2))
        return
    print(render_table1(cells, args))


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    handler = {"worst-case": _print_worst_case, "saturation": _print_saturation, "curve": _print_curve,
               "simulate": _print_simulation, "table1": _print_table1}
    try:
        return handler[args.command](args) or 0
    except InvalidInput as err:
        print(f"advcoord: error: {err}", file=sys.stderr)
        return EXIT_INVALID


if __name__ == "__main__":
    sys.exit(main())
