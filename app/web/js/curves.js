// Curves panel: GET /v1/figure-data for the α chosen, drawn; exact values on hover and in a table;
// the worst profile's segment patterns at the hovered γ from POST /v1/worst-case (method exact).

import { api, busy, clearErrors, debounce, el, isAbort, latest, query, showError } from "./api.js";
import { clear, frame, polyline, s, scale, ticks } from "./plot.js";

const W = 760, H = 430, M = { left: 60, right: 22, top: 14, bottom: 44 };
const x = scale(0, 1, M.left, W - M.right);
const y = scale(0, 1.05, H - M.bottom, M.top);
const COLOR = { SI: "var(--SI)", DI: "var(--DI)", SU: "var(--SU)", DU: "var(--DU)" };
export const TABLE_GAMMAS = ["0", "1/10", "1/5", "3/10", "2/5", "1/2", "3/5", "7/10", "4/5", "9/10", "1"];

const frac = (t) => { const [p, q] = t.split("/"); return Number(p) / Number(q ?? 1); };

/** The sample of ``series`` shown at γ: the step holding γ, or the nearest sample; at γ = 0 a jump's value. */
export function sampleAt(series, gamma) {
  if (series.jump && gamma === 0) return { gamma: { exact: "0", value: 0 }, efficiency: series.jump.value };
  const pts = series.points;
  if (series.steps) {
    let best = pts[0];
    for (const p of pts) if (p.gamma.value <= gamma + 1e-12) best = p;
    return best;
  }
  let best = pts[0];
  for (const p of pts) if (Math.abs(p.gamma.value - gamma) < Math.abs(best.gamma.value - gamma)) best = p;
  return best;
}

function drawSeries(svg, series, index) {
  const g = s("g", { class: "series-group", "data-model": series.model, stroke: COLOR[series.model], fill: COLOR[series.model] });
  const pts = series.points.map((p) => [x(p.gamma.value), y(p.efficiency.value)]);
  if (series.steps) {
    series.points.forEach((p, i) => {
      const next = i + 1 < pts.length ? pts[i + 1][0] : x(1);
      g.append(s("line", { class: "series", x1: pts[i][0], x2: next, y1: pts[i][1], y2: pts[i][1] }));
      g.append(s("circle", { cx: pts[i][0], cy: pts[i][1], r: pts.length > 60 ? 1.6 : 2.8, stroke: "none" }));
    });
  } else {
    g.append(polyline(pts, { class: "series", "data-model": series.model }));
  }
  if (series.jump) {  // concentric when two curves jump at the same point (DI and DU)
    const r = 6.5 - 1.6 * index;
    g.append(s("circle", { cx: x(0), cy: y(series.jump.value.value), r, class: "jump-value" }));
    g.append(s("circle", { cx: x(0), cy: y(series.jump.limit.value), r, fill: "#fff", "stroke-width": 1.5, class: "jump-limit" }));
  }
  svg.append(g);
}

function drawSaturation(svg, data, models) {
  if (!data.saturation) return;
  const marks = [["SI", data.saturation.gamma_sat_si], ["DI", data.saturation.gamma_sat_di]];
  marks.forEach(([model, g], i) => {
    if (!models.includes(model) || g.value > 1) return;
    svg.append(s("line", { class: "sat", x1: x(g.value), x2: x(g.value), y1: M.top, y2: H - M.bottom, stroke: COLOR[model],
      "data-model": model, "data-gamma": g.exact }));
    const right = g.value > 0.7;  // label on the side with room
    svg.append(s("text", { x: x(g.value) + (right ? -4 : 4), y: H - M.bottom - 8 - 22 * i, fill: COLOR[model], class: "tick",
      "text-anchor": right ? "end" : "start" },
      `γsat ${model} = ${g.exact}`));
  });
}

/** The legend, in HTML below the plot (readable at any width). */
export function fillLegend(box, series) {
  box.replaceChildren(...series.map((se) => el("span", { class: `line m-${se.model}`, text: se.label })));
}

export function draw(svg, data) {
  clear(svg);
  svg.dataset.gammaAxis = `${M.left} ${W - M.right} ${W}`;  // where γ = 0 and γ = 1 sit, of the width
  frame(svg, { width: W, height: H, margin: M, x, y, xLabel: "γ (fraction of agents the adversary influences)",
    yLabel: "worst-case efficiency η", xTicks: ticks(0, 1, 10), yTicks: ticks(0, 1, 5) });
  drawSaturation(svg, data, data.series.map((se) => se.model));
  data.series.forEach((se, i) => drawSeries(svg, se, i));
  svg.append(s("line", { class: "cursor", x1: -10, x2: -10, y1: M.top, y2: H - M.bottom, visibility: "hidden" }));
}

export function fillTable(table, data) {
  const head = table.tHead, body = table.tBodies[0];
  head.replaceChildren(el("tr", {}, el("th", { scope: "col", text: "γ" }),
    ...data.series.map((se) => el("th", { scope: "col", text: se.model }))));
  body.replaceChildren(...TABLE_GAMMAS.map((g) => {
    const cells = data.series.map((se) => {
      const p = se.steps || se.jump ? sampleAt(se, frac(g)) : se.points.find((pt) => pt.gamma.exact === g);
      return el("td", { "data-model": se.model, text: p ? p.efficiency.exact : "—" });
    });
    return el("tr", { "data-gamma": g }, el("th", { scope: "row", text: g }), ...cells);
  }));
}

function patternText(p) {
  const share = !p.share ? (p.repetitions ? ` ×${p.repetitions}` : "")
    : p.share.exact === "1" ? " on every agent" : ` on a share ${p.share.exact} of the agents`;
  if (p.kind !== "pattern") return `${p.kind}${share}`;
  return `x${p.lx} y${p.ly} with ${p.adversaries} adversaries (${p.x_adversaries} x, ${p.y_adversaries} y)${share}`;
}

/** The worst profile's patterns at each readout row's γ, fetched (and kept) once per question. */
function patternFetcher() {
  const seen = new Map(), signal = latest();
  return debounce(async (data, rows) => {
    const sig = signal();
    for (const { model, gamma, slot } of rows) {
      const body = { model, alpha: data.alpha.exact, gamma, ties: data.ties, method: "exact", k: model[1] === "U" ? data.k : 1 };
      if (data.n !== null && model[1] === "I") body.n = data.n;
      const key = JSON.stringify(body);
      try {
        if (!seen.has(key)) seen.set(key, await api("POST", "/v1/worst-case", body, { signal: sig }));
        const wc = seen.get(key);
        slot.textContent = wc.patterns.map(patternText).join(" + ") || wc.policy;
      } catch (e) {
        if (!isAbort(e)) slot.textContent = e.message;
      }
    }
  }, 200);
}

/** The hover readout: a cursor at γ, each curve's exact sample there and its patterns. */
function hover(svg, readout) {
  const fetchPatterns = patternFetcher();
  let data = null, cursor = 0;
  function showAt(gamma) {
    if (!data) return;
    cursor = Math.min(1, Math.max(0, gamma));
    const line = svg.querySelector(".cursor");
    line.setAttribute("x1", x(cursor)); line.setAttribute("x2", x(cursor)); line.setAttribute("visibility", "visible");
    const where = data.n ? `, n = ${data.n}` : ", n → ∞";
    readout.replaceChildren(el("div", { text: `γ ≈ ${cursor.toFixed(3)}  (α = ${data.alpha.exact}${where})` }));
    const rows = data.series.map((se) => {
      const p = sampleAt(se, cursor), slot = el("span", { class: "patterns", text: "…" });
      readout.append(el("div", { "data-model": se.model }, el("b", { text: `${se.model}: ` }),
        el("code", { text: `η(${p.gamma.exact}) = ${p.efficiency.exact}` }), " ≈ ", p.efficiency.value.toFixed(4), " — ", slot));
      return { model: se.model, gamma: p.gamma.exact, slot };
    });
    fetchPatterns(data, rows);
  }
  svg.setAttribute("tabindex", "0");
  svg.addEventListener("mousemove", (ev) => {
    const box = svg.getBoundingClientRect();
    showAt(x.invert(((ev.clientX - box.left) / box.width) * W));
  });
  svg.addEventListener("keydown", (ev) => {
    if (ev.key !== "ArrowRight" && ev.key !== "ArrowLeft") return;
    ev.preventDefault();
    const step = data?.n ? 1 / data.n : 1 / 200;
    showAt(cursor + (ev.key === "ArrowRight" ? step : -step));
  });
  return { update(next) { data = next; showAt(cursor); } };
}

export function setupCurves(panel) {
  const form = panel.querySelector("#curves-form");
  const slider = form.querySelector("#curves-alpha-slider"), alpha = form.querySelector("#curves-alpha");
  const svg = panel.querySelector("#curves-plot"), table = panel.querySelector("#curves-table");
  const legend = panel.querySelector("#curves-legend");
  const readout = hover(svg, panel.querySelector("#curves-hover")), signal = latest();

  async function load() {
    const p = { alpha: alpha.value.trim(), n: form.n.value.trim(), k: form.k.value.trim(), ties: form.ties.value,
      models: [...form.querySelectorAll("input[name=models]:checked")].map((c) => c.value).join(",") };
    try {
      const data = await busy(panel, "Solving the curves…", () => api("GET", `/v1/figure-data?${query(p)}`, undefined, { signal: signal() }));
      clearErrors(form);
      panel.dataset.alpha = data.alpha.exact;
      draw(svg, data);
      fillLegend(legend, data.series);
      fillTable(table, data);
      readout.update(data);
    } catch (e) {
      if (!isAbort(e)) showError(form, e);
    }
  }
  const reload = debounce(load, 250);
  slider.addEventListener("input", () => { alpha.value = slider.value; reload(); });
  alpha.addEventListener("input", () => {
    const v = alpha.value.includes("/") ? frac(alpha.value) : Number(alpha.value);
    if (Number.isFinite(v) && v >= 0 && v < 1) slider.value = v;
    reload();
  });
  for (const input of form.querySelectorAll("input:not([type=range]), select")) {
    if (input !== alpha) input.addEventListener(input.type === "checkbox" || input.tagName === "SELECT" ? "change" : "input", reload);
  }
  form.addEventListener("submit", (ev) => { ev.preventDefault(); load(); });
  load();
}
