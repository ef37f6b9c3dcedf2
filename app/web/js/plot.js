// Small SVG drawing helpers: elements, linear scales, axes with ticks.

const NS = "http://www.w3.org/2000/svg";

export function s(tag, attrs = {}, text) {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, v);
  if (text !== undefined) node.textContent = text;
  return node;
}

export function clear(svg) {
  while (svg.firstChild) svg.firstChild.remove();
}

export function scale(d0, d1, r0, r1) {
  const f = (v) => r0 + ((v - d0) / (d1 - d0 || 1)) * (r1 - r0);
  f.invert = (p) => d0 + ((p - r0) / (r1 - r0 || 1)) * (d1 - d0);
  return f;
}

export function ticks(lo, hi, count = 5) {
  const span = hi - lo || 1;
  const raw = span / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((v) => v >= raw);
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(Number(v.toPrecision(12)));
  return out;
}

export function formatTick(v) {
  if (Math.abs(v) >= 1e6) return v.toExponential(0).replace("+", "");
  return String(Number(v.toPrecision(6)));
}

/** A frame: plot area inside ``margin`` of a ``width`` × ``height`` viewBox, axes and labels. */
export function frame(svg, { width, height, margin, x, y, xLabel, yLabel, xTicks, yTicks }) {
  const g = s("g", { class: "frame" });
  for (const v of yTicks) {
    g.append(s("line", { class: "grid", x1: margin.left, x2: width - margin.right, y1: y(v), y2: y(v) }));
    g.append(s("text", { class: "tick", x: margin.left - 6, y: y(v) + 4, "text-anchor": "end" }, formatTick(v)));
  }
  for (const v of xTicks) {
    g.append(s("line", { class: "grid", x1: x(v), x2: x(v), y1: margin.top, y2: height - margin.bottom }));
    g.append(s("text", { class: "tick", x: x(v), y: height - margin.bottom + 16, "text-anchor": "middle" }, formatTick(v)));
  }
  g.append(s("line", { class: "axis", x1: margin.left, x2: width - margin.right, y1: height - margin.bottom, y2: height - margin.bottom }));
  g.append(s("line", { class: "axis", x1: margin.left, x2: margin.left, y1: margin.top, y2: height - margin.bottom }));
  g.append(s("text", { x: (margin.left + width - margin.right) / 2, y: height - 6, "text-anchor": "middle" }, xLabel));
  g.append(s("text", { x: 14, y: (margin.top + height - margin.bottom) / 2, "text-anchor": "middle",
    transform: `rotate(-90 14 ${(margin.top + height - margin.bottom) / 2})` }, yLabel));
  svg.append(g);
}

export function polyline(points, attrs) {
  return s("polyline", { points: points.map(([a, b]) => `${a.toFixed(2)},${b.toFixed(2)}`).join(" "), ...attrs });
}
