// Ring attack panel: POST /v1/realize (the attack on the n-ring) and POST /v1/worst-case (its proof), drawn as SVG.

import { api, badge, busy, clearErrors, el, facts, intOrText, isAbort, latest, showError } from "./api.js";
import { clear, s } from "./plot.js";

const COLORS = { x: "var(--x)", y: "var(--y)" };

function diamond(cx, cy, r, fill, kind, agent) {
  const pts = [[cx, cy - r], [cx + r, cy], [cx, cy + r], [cx - r, cy]].map((p) => p.join(",")).join(" ");
  return s("polygon", { points: pts, fill, stroke: "#000", "stroke-width": r / 6, class: "adversary", "data-kind": kind,
    "data-agent": agent });
}

/** The ring: agents on a circle coloured by action at the target, each adversary a diamond outside its agent. */
export function drawRing(svg, attack) {
  clear(svg);
  const n = attack.profile.length;
  const r = Math.min(0.09, (0.42 * 2 * Math.PI) / n);
  const at = (i, radius) => {
    const t = (2 * Math.PI * i) / n - Math.PI / 2;
    return [radius * Math.cos(t), radius * Math.sin(t)];
  };
  svg.append(s("circle", { cx: 0, cy: 0, r: 1, fill: "none", stroke: "#999", "stroke-width": 0.008 }));
  const kinds = [["x", attack.placement_at_target.x_adversaries], ["y", attack.placement_at_target.y_adversaries]];
  for (const [kind, agents] of kinds) {
    for (const i of agents) {
      const [ax, ay] = at(i, 1), [dx, dy] = at(i, 1 + 2.6 * r);
      svg.append(s("line", { x1: ax, y1: ay, x2: dx, y2: dy, stroke: "#555", "stroke-width": r / 8 }));
      svg.append(diamond(dx, dy, r * 0.85, COLORS[kind], kind, i));
    }
  }
  [...attack.profile].forEach((action, i) => {
    const [cx, cy] = at(i, 1);
    const dot = s("circle", { cx, cy, r, fill: COLORS[action], stroke: "#000", "stroke-width": r / 8, class: "agent",
      "data-action": action, "data-agent": i });
    dot.append(s("title", {}, `agent ${i}: plays ${action}`));
    svg.append(dot);
  });
  if (n <= 60) {
    for (let i = 0; i < n; i += n <= 30 ? 1 : 5) {
      const [tx, ty] = at(i, 1 - 2.4 * r);
      svg.append(s("text", { x: tx, y: ty + r * 0.35, "text-anchor": "middle", "font-size": r * 0.9, class: "index" }, String(i)));
    }
  }
}

function legend() {
  return el("div", { class: "legend" }, el("span", { class: "lx", text: "agent playing x" }),
    el("span", { class: "ly", text: "agent playing y" }), el("span", { class: "ax", text: "x-adversary" }),
    el("span", { class: "ay", text: "y-adversary" }));
}

function summary(attack, wc, dynamic) {
  const cert = wc.certificate;
  const proof = wc.method === "milp" ? `MILP, certificate ${cert?.status ?? "—"}` : `${wc.method} method`;
  const where = wc.n ? `n = ${wc.n}` : "n → ∞";
  return [
    legend(),
    facts([
      ["attack", `${attack.model}: ${attack.policy.kind} policy${dynamic ? " (drawn: where it stands at the target)" : ""}`],
      ["η of this attack", el("code", { text: `${attack.efficiency.exact} ≈ ${attack.efficiency.value.toFixed(4)}` })],
      [`worst case (${where})`, el("code", { text: `${wc.efficiency.exact} ≈ ${wc.efficiency.value.toFixed(4)}` })],
      ["proven", badge(wc.proven, `yes — ${proof}`, `no — ${proof}`)],
      ["lower bound", wc.lower_bound ? wc.lower_bound.exact : "—"],
      ["budget ⌊γn⌋", String(attack.budget)],
      ["adversaries used", String(attack.adversaries_used)],
      ["target profile", el("code", { class: "profile", text: attack.profile })],
      ...(wc.note ? [["note", wc.note]] : []),
    ]),
  ];
}

export function setupRing(panel, onAttack) {
  const form = panel.querySelector("#ring-form"), svg = panel.querySelector("#ring-plot");
  const out = panel.querySelector("#ring-summary"), simulate = panel.querySelector("#ring-simulate");
  const signal = latest();
  let shown = null;

  let solved = false;
  async function solve() {
    solved = true;
    const body = { model: form.model.value, alpha: form.alpha.value.trim(), gamma: form.gamma.value.trim(),
      n: intOrText(form.n.value), ties: form.ties.value };
    const informed = body.model.endsWith("I");
    const wcBody = informed ? { ...body, method: "auto" } : { model: body.model, alpha: body.alpha, gamma: body.gamma, ties: body.ties };
    try {
      const sig = signal();
      const [attack, wc] = await busy(panel, "Solving the worst case…", () => Promise.all([
        api("POST", "/v1/realize", body, { signal: sig }), api("POST", "/v1/worst-case", wcBody, { signal: sig })]));
      clearErrors(form);
      drawRing(svg, attack);
      out.replaceChildren(...summary(attack, wc, attack.policy.kind !== "static"));
      shown = { kind: "ring", ...body, efficiency: attack.efficiency, label: `${body.model}, α = ${attack.alpha.exact}, `
        + `γ = ${attack.gamma.exact} on a ${attack.n}-ring (${body.ties} ties)` };
      simulate.disabled = false;
    } catch (e) {
      if (!isAbort(e)) showError(form, e);
    }
  }
  form.addEventListener("submit", (ev) => { ev.preventDefault(); solve(); });
  simulate.addEventListener("click", () => shown && onAttack(shown));
  return { shown() { if (!solved) solve(); } };
}
