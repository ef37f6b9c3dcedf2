// Simulation panel: POST /v1/simulate with trace windows on the attack shown; efficiency over time against the exact η.

import { api, busy, clearErrors, el, facts, intOrText, isAbort, latest, numberOrText, showError } from "./api.js";
import { clear, frame, polyline, s, scale, ticks } from "./plot.js";

const W = 760, H = 380, M = { left: 72, right: 28, top: 14, bottom: 44 };
export const TRACE = 100;
export const DEFAULT_ATTACK = { kind: "ring", model: "DI", alpha: "1/2", gamma: "3/5", n: 30, ties: "strict",
  label: "DI, α = 1/2, γ = 3/5 on a 30-ring (strict ties)" };

export function simulationBody(form, attack) {
  const common = { alpha: attack.alpha, beta: numberOrText(form.beta.value), steps: intOrText(form.steps.value),
    replicas: intOrText(form.replicas.value), seed: intOrText(form.seed.value), trace: TRACE };
  const initial = form.initial.value || undefined;
  if (attack.kind === "ring") {
    return { ...common, n: attack.n, initial, attack: { model: attack.model, gamma: attack.gamma, ties: attack.ties } };
  }
  return { ...common, graph: attack.graph, initial: initial ?? attack.attack.profile,
    policy: { kind: "static", x_adversaries: attack.attack.x_adversaries, y_adversaries: attack.attack.y_adversaries } };
}

export function drawTrace(svg, sim, eta) {
  clear(svg);
  const values = sim.trace.map((w) => w.efficiency).concat([eta.value]);
  let lo = Math.min(...values), hi = Math.max(...values);
  const padY = Math.max(0.01, (hi - lo) * 0.15);
  lo = Math.max(0, lo - padY); hi = Math.min(1, hi + padY);
  const x = scale(0, sim.steps, M.left, W - M.right), y = scale(lo, hi, H - M.bottom, M.top);
  frame(svg, { width: W, height: H, margin: M, x, y, xLabel: "revision step", yLabel: "efficiency W/W_opt",
    xTicks: ticks(0, sim.steps, 6), yTicks: ticks(lo, hi, 5) });
  const pts = [];
  for (const w of sim.trace) pts.push([x(w.start), y(w.efficiency)], [x(w.end), y(w.efficiency)]);
  svg.append(polyline(pts, { class: "series trace", stroke: "var(--SI)", "data-windows": sim.trace.length }));
  svg.append(s("line", { x1: M.left, x2: W - M.right, y1: y(eta.value), y2: y(eta.value), stroke: "var(--DI)",
    "stroke-dasharray": "6 4", "stroke-width": 1.5, class: "eta", "data-eta": eta.exact }));
  svg.append(s("text", { x: W - M.right - 4, y: y(eta.value) - 6, "text-anchor": "end", fill: "var(--DI)" }, `exact η = ${eta.exact}`));
}

export function setupSimulation(panel) {
  const form = panel.querySelector("#sim-form"), svg = panel.querySelector("#sim-plot");
  const out = panel.querySelector("#sim-summary"), label = panel.querySelector("#sim-attack");
  const signal = latest();
  let attack = DEFAULT_ATTACK, ran = false;

  async function run() {
    ran = true;
    const body = simulationBody(form, attack);
    try {
      const answer = await busy(panel, "Simulating log-linear learning…", () => api("POST", "/v1/simulate", body, { signal: signal() }));
      clearErrors(form);
      const eta = answer.attack ? answer.attack.efficiency : attack.attack.efficiency;
      const sim = answer.simulation;
      drawTrace(svg, sim, eta);
      out.replaceChildren(facts([
        ["mean efficiency", `${sim.mean_efficiency.toFixed(5)}${sim.stderr === null ? "" : ` ± ${sim.stderr.toExponential(2)}`}`],
        ["exact η of the attack", el("code", { text: `${eta.exact} ≈ ${eta.value.toFixed(5)}` })],
        ["time at the target", sim.time_at_target === null ? "—" : `${(100 * sim.time_at_target).toFixed(2)} %`],
        ["steps × replicas", `${sim.steps.toLocaleString("en")} × ${sim.replicas}`],
        ["flips", sim.flips.toLocaleString("en")],
        ["speed", `${sim.steps_per_second.toExponential(2)} steps/s (idle steps skipped exactly)`],
      ]));
    } catch (e) {
      if (!isAbort(e)) showError(form, e, { n: "steps", graph: "steps", attack: "steps", policy: "steps" });
    }
  }
  form.addEventListener("submit", (ev) => { ev.preventDefault(); run(); });
  return {
    shown() {
      if (!ran) run();
    },
    simulate(shown) {
      attack = shown;
      label.textContent = shown.label;
      run();
    },
  };
}
