// Any graph panel: a family or an edge list → POST /v1/layout (positions from the server) and
// POST /v1/worst-case (SI on the graph), or POST /v1/protect with K > 0; the attack drawn as SVG.

import { api, badge, busy, clearErrors, el, facts, intOrText, isAbort, latest, showError } from "./api.js";
import { setupCompare } from "./compare.js";
import { clear, s } from "./plot.js";

export const FAMILIES = {
  florentine: [], karate: [], davis: [], "les-miserables": [], tutte: [], ring: ["n"], "k-ring": ["n", "k"],
  path: ["n"], grid: ["rows", "cols"], torus: ["rows", "cols"], "random-regular": ["n", "d", "seed"],
  "erdos-renyi": ["n", "p", "seed"], "watts-strogatz": ["n", "k", "p", "seed"], "barabasi-albert": ["n", "m", "seed"],
  edges: ["edges"],
};
const COLORS = { x: "var(--x)", y: "var(--y)" };

export function graphBody(form) {
  const source = form.source.value;
  if (source === "edges") {
    // The server reads the text as the command line reads an edge-list file (one parser, the same
    // messages); a third column on some line asks for weights, as --weight does there.
    const text = form.edges.value;
    const weighted = text.split("\n").some((l) => (l.replace(/#.*/, "").match(/"[^"]*"|'[^']*'|\S+/g) || []).length === 3);
    return weighted ? { text, weight: "weight" } : { text };
  }
  const graph = { family: source };
  for (const p of FAMILIES[source]) graph[p] = p === "p" ? form.p.value.trim() : intOrText(form[p].value);
  return graph;
}

/** Agents at the server's positions, coloured by action; adversaries as diamonds pushed outwards; protected ringed. */
export function drawGraph(svg, layout, attack, protectedLabels = []) {
  clear(svg);
  const pos = layout.positions, labels = layout.graph.labels, n = pos.length;
  const xs = pos.map((p) => p[0]), ys = pos.map((p) => p[1]);
  const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
  const span = Math.max(x1 - x0, y1 - y0) || 1, pad = 10;
  const X = (v) => pad + ((v - (x0 + x1) / 2) / span + 0.5) * (100 - 2 * pad);
  const Y = (v) => pad + ((-(v - (y0 + y1) / 2)) / span + 0.5) * (100 - 2 * pad);
  const r = Math.max(0.4, Math.min(1.9, 14 / Math.sqrt(n)));
  const index = new Map(labels.map((l, i) => [String(l), i]));
  const cx = xs.reduce((a, b) => a + b, 0) / n, cy = ys.reduce((a, b) => a + b, 0) / n;
  for (const [u, v] of layout.edges) {
    svg.append(s("line", { x1: X(pos[u][0]), y1: Y(pos[u][1]), x2: X(pos[v][0]), y2: Y(pos[v][1]), stroke: "#aaa",
      "stroke-width": Math.max(0.08, r / 5), class: "edge" }));
  }
  for (const lab of protectedLabels) {
    const i = index.get(String(lab));
    svg.append(s("circle", { cx: X(pos[i][0]), cy: Y(pos[i][1]), r: r * 1.7, fill: "none", stroke: "var(--protected)",
      "stroke-width": r / 2.5, class: "protected", "data-agent": lab }));
  }
  for (const [kind, agents] of [["x", attack.x_adversaries], ["y", attack.y_adversaries]]) {
    for (const lab of agents) {
      const i = index.get(String(lab));
      const ax = X(pos[i][0]), ay = Y(pos[i][1]);
      let dx = ax - X(cx), dy = ay - Y(cy);
      const len = Math.hypot(dx, dy) || 1;
      dx = (dx / len) * 3 * r; dy = (dy / len) * 3 * r;
      svg.append(s("line", { x1: ax, y1: ay, x2: ax + dx, y2: ay + dy, stroke: "#555", "stroke-width": r / 6 }));
      const d = r * 0.9, px = ax + dx, py = ay + dy;
      svg.append(s("polygon", { points: `${px},${py - d} ${px + d},${py} ${px},${py + d} ${px - d},${py}`, fill: COLORS[kind],
        stroke: "#000", "stroke-width": r / 8, class: "adversary", "data-kind": kind, "data-agent": lab }));
    }
  }
  [...attack.profile].forEach((action, i) => {
    const dot = s("circle", { cx: X(pos[i][0]), cy: Y(pos[i][1]), r, fill: COLORS[action], stroke: "#000",
      "stroke-width": r / 8, class: "agent", "data-action": action, "data-agent": labels[i] });
    dot.append(s("title", {}, `${labels[i]}: plays ${action}`));
    svg.append(dot);
  });
}

function summary(layout, wc, prot) {
  const attack = prot ? prot.attack : wc.attack;
  const rows = [
    ["graph", `${layout.graph.name}: ${layout.graph.agents} agents, ${layout.graph.edges} edges`],
    ["adversaries", `${attack.x_adversaries.length + attack.y_adversaries.length} (budget ${prot ? prot.budget : wc.budget})`],
    ["y-adversaries on", attack.y_adversaries.join(", ") || "—"],
    ["x-adversaries on", attack.x_adversaries.join(", ") || "—"],
  ];
  if (prot) {
    rows.push(["protected", prot.protected.join(", ") || "nobody (protection does not help)"],
      [`worst case left V(${prot.protect})`, el("code", { text: `${prot.efficiency.exact} ≈ ${prot.efficiency.value.toFixed(4)}` })],
      ["V(0), nobody protected", el("code", { text: prot.unprotected.exact })],
      ["proven", badge(prot.proven, `yes — ${prot.status}`, `no — ${prot.status}; at most ${prot.upper_bound.exact}`)]);
    if (prot.note) rows.push(["note", prot.note]);
  } else {
    const eta = wc.proven ? `${wc.efficiency.exact} ≈ ${wc.efficiency.value.toFixed(4)}`
      : `∈ [${wc.lower_bound ? wc.lower_bound.exact : "0"}, ${wc.efficiency.exact}] ≈ [${(wc.lower_bound ? wc.lower_bound.value : 0).toFixed(4)}, ${wc.efficiency.value.toFixed(4)}]`;
    rows.push([wc.proven ? "worst case η" : "worst case η (not proven)", el("code", { text: eta })],
      ["proven bound", el("code", { text: wc.lower_bound ? wc.lower_bound.exact : "—" })],
      ["proven", badge(wc.proven, `yes — ${wc.method}, ${wc.certificate?.status ?? ""}`, `no — ${wc.note}`)],
      ["η of the attack (min cut)", el("code", { text: attack.efficiency.exact })],
      ["unique stable state", attack.unique ? "yes" : "no (ties counted)"]);
    if (wc.note) rows.push(["note", wc.note]);
  }
  const legend = el("div", { class: "legend" }, el("span", { class: "lx", text: "plays x" }), el("span", { class: "ly", text: "plays y" }),
    el("span", { class: "ax", text: "x-adversary" }), el("span", { class: "ay", text: "y-adversary" }),
    el("span", { class: "lp", text: "protected" }));
  return [legend, facts(rows)];
}

export function setupGraph(panel, onAttack) {
  const form = panel.querySelector("#graph-form"), svg = panel.querySelector("#graph-plot");
  const out = panel.querySelector("#graph-summary"), simulate = panel.querySelector("#graph-simulate");
  const signal = latest();
  let shown = null;
  form.source.replaceChildren(...Object.keys(FAMILIES).map((f) => el("option", { value: f, text: f === "edges" ? "edge list…" : f })));
  const showParams = () => {
    for (const field of form.querySelectorAll(".param")) field.hidden = !FAMILIES[form.source.value].includes(field.dataset.params);
  };
  form.source.addEventListener("change", showParams);
  showParams();

  let solved = false;
  async function solve() {
    solved = true;
    const graph = graphBody(form), K = intOrText(form.protect.value);
    const base = { alpha: form.alpha.value.trim(), gamma: form.gamma.value.trim(), graph, ties: form.ties.value };
    try {
      const sig = signal();
      const [layout, wc, prot] = await busy(panel, "Solving the bilevel MILP…", () => Promise.all([
        api("POST", "/v1/layout", { graph }, { signal: sig }),
        K === 0 ? api("POST", "/v1/worst-case", { model: "SI", ...base }, { signal: sig }) : null,
        K === 0 ? null : api("POST", "/v1/protect", { ...base, protect: K }, { signal: sig })]));
      clearErrors(form);
      const attack = prot ? prot.attack : wc.attack;
      drawGraph(svg, layout, attack, prot ? prot.protected : []);
      out.replaceChildren(...summary(layout, wc, prot));
      shown = { kind: "graph", graph, alpha: base.alpha, attack, label: `SI on ${layout.graph.name}, α = ${base.alpha}, γ = ${base.gamma}`
        + (prot ? `, ${prot.protected.length} protected` : "") };
      simulate.disabled = false;
    } catch (e) {
      if (!isAbort(e)) showError(form, e, { protect: "protect" });
    }
  }
  form.addEventListener("submit", (ev) => { ev.preventDefault(); solve(); });
  setupCompare(panel, form, panel.querySelector("#graph-compare"), panel.querySelector("#graph-comparison"), () => ({
    alpha: form.alpha.value.trim(), graph: graphBody(form), ties: form.ties.value, points: Number(form.compare_points.value), samples: 100,
    models: form.compare_di.checked ? ["SI", "DI", "SU", "DU"] : ["SI", "SU", "DU"] }));
  simulate.addEventListener("click", () => shown && onAttack(shown));
  form.source.value = "florentine";
  showParams();
  return { shown() { if (!solved) solve(); } };
}
