// The four adversary classes on the Any graph panel's graph: POST /v1/compare (the table) and
// POST /v1/compare-figure.png (the figure), the order of SI and DU and where it flips.

import { api, busy, el, isAbort, latest, showError } from "./api.js";

function cell(v) {
  if (!v.efficiency) return el("td", { class: "na", title: v.note, text: "—" });
  let text = v.efficiency.value.toFixed(4);
  if (v.interval && !v.proven) text += ` ± ${((v.interval[1] - v.interval[0]) / 2).toFixed(4)}`;
  else if (!v.proven && v.lower) text = `[${v.lower.value.toFixed(4)}, ${text}]`;
  return el("td", { title: `${v.efficiency.exact}${v.note ? " — " + v.note : ""}`, text });
}

/** "a and b", saying when points between them tie or are undecided (as the CLI does). */
function crossing(c, a, b) {
  const between = [...new Set(c.points.filter((p) => p.gamma.value > a.value && p.gamma.value < b.value)
    .map((p) => p.order))].sort();
  return `${a.exact} and ${b.exact}` + (between.length ? ` (${between.join(", ")} in between)` : "");
}

export function comparisonTable(c) {
  const head = el("tr", {}, ...["γ", "B", "SI", "DI", "SU (mean)", "DU (mean)", "order"].map((h) => el("th", { text: h })));
  const rows = c.points.map((p) => el("tr", { "data-order": p.order },
    el("td", { text: p.gamma.exact }), el("td", { text: String(p.budget) }),
    cell(p.si), cell(p.di), cell(p.su), cell(p.du), el("td", { class: "order", text: p.order })));
  const cross = c.crossings.length
    ? `SI and DU cross between γ = ${c.crossings.map(([a, b]) => crossing(c, a, b)).join("; ")}`
    : "SI and DU do not cross at these budgets";
  return [el("table", { class: "compare" }, el("thead", {}, head), el("tbody", {}, ...rows)),
    el("p", { class: "crossing", text: cross }),
    el("p", { class: "hint", text: "worst cases: a number is proven, [lower, found] is not; means: ± half the 95 % interval; "
      + "information: SI goes lower; sophistication: DU goes lower" + (c.note ? `; ${c.note}` : "") })];
}

/** The server's PNG figure, shown from memory (the page's policy allows blob: images only). */
function figureNode(png) {
  if (!png) return "";
  return el("img", { class: "compare-figure", alt: "SI, DI, SU and DU against γ", src: URL.createObjectURL(png) });
}

/** The comparison of ``body()`` (a /v1/compare body) drawn into ``out`` when ``button`` is pressed. */
export function setupCompare(panel, form, button, out, body) {
  const signal = latest();
  button.addEventListener("click", async () => {
    const request = body();
    try {
      const sig = signal();
      const [c, png] = await busy(panel, "Comparing the four adversaries along γ…", () => Promise.all([
        api("POST", "/v1/compare", request, { signal: sig }),
        fetch("/v1/compare-figure.png", { method: "POST", signal: sig, headers: { "Content-Type": "application/json" },
          body: JSON.stringify(request) }).then((r) => (r.ok ? r.blob() : null))]));
      out.querySelector("img")?.src && URL.revokeObjectURL(out.querySelector("img").src);
      out.replaceChildren(figureNode(png), ...comparisonTable(c));
    } catch (e) {
      if (!isAbort(e)) showError(form, e, { points: "compare", models: "compare", samples: "compare" });
    }
  });
}
