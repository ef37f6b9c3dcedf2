// The public /v1 API, its problem+json errors shown next to the fields they name, and a busy state.

export class ApiError extends Error {
  constructor(status, problem) {
    super(problem.detail || problem.title || `HTTP ${status}`);
    this.status = status;
    this.problem = problem;
  }
}

export async function api(method, path, body, { signal } = {}) {
  const init = { method, signal, headers: { Accept: "application/json, application/problem+json" } };
  if (body !== undefined) {
    init.headers["Content-Type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  const response = await fetch(path, init);
  const text = await response.text();
  let data = null;
  try { data = text ? JSON.parse(text) : null; } catch { data = { detail: text }; }
  if (!response.ok) throw new ApiError(response.status, data || { title: response.statusText });
  return data;
}

export function query(params) {
  const q = new URLSearchParams();
  for (const [key, value] of Object.entries(params)) if (value !== undefined && value !== null && value !== "") q.set(key, value);
  return q.toString();
}

/** Clear the errors a form shows. */
export function clearErrors(form) {
  for (const field of form.querySelectorAll(".field.invalid")) field.classList.remove("invalid");
  for (const p of form.querySelectorAll(".error")) p.textContent = "";
  for (const el of form.querySelectorAll("[aria-invalid]")) el.removeAttribute("aria-invalid");
}

/** The field of ``form`` an API field name points at: data-field equal to it, or to a prefix of it
 * (``aliases`` maps a name or a prefix to a data-field; ``"*"`` catches every other name). */
function fieldFor(form, name, aliases) {
  let key = aliases[name] ?? name;
  const fallback = aliases["*"] ? form.querySelector(`[data-field="${aliases["*"]}"]`) : null;
  while (key) {
    const el = form.querySelector(`[data-field="${CSS.escape(key)}"]`);
    if (el) return el;
    const cut = Math.max(key.lastIndexOf("."), key.lastIndexOf("["));
    key = cut > 0 ? key.slice(0, cut) : "";
    key = aliases[key] ?? key;
  }
  return fallback;
}

/** Show an error: each problem+json `errors` entry next to its field, the rest in the form's error line. */
export function showError(form, error, aliases = {}) {
  clearErrors(form);
  const general = form.querySelector(".form-error");
  if (!(error instanceof ApiError)) {
    general.textContent = `The request failed: ${error.message}`;
    return;
  }
  const entries = error.problem.errors?.length ? error.problem.errors
    : [{ field: (error.problem.detail || "").split(":")[0], message: null }];
  let placed = false;
  for (const entry of entries) {
    const field = fieldFor(form, entry.field, aliases);
    const slot = field?.querySelector(".error");
    if (!slot) continue;
    const detail = entry.message === null ? error.problem.detail : `${entry.field}: ${entry.message}`;
    slot.textContent = slot.textContent ? `${slot.textContent} ${detail}` : detail;
    field.classList.add("invalid");
    field.querySelector("input, select, textarea")?.setAttribute("aria-invalid", "true");
    placed = true;
  }
  if (!placed) general.textContent = `${error.problem.title || "Error"} (${error.status}): ${error.problem.detail}`;
}

/** Run ``work`` with the panel marked busy (after a short delay, so quick answers do not flicker). */
export async function busy(panel, label, work) {
  const line = panel.querySelector(".busy");
  const timer = setTimeout(() => { line.textContent = label; line.classList.add("on"); }, 150);
  panel.setAttribute("aria-busy", "true");
  for (const b of panel.querySelectorAll("button[type=submit]")) b.disabled = true;
  try {
    return await work();
  } finally {
    clearTimeout(timer);
    line.textContent = "";
    line.classList.remove("on");
    panel.removeAttribute("aria-busy");
    for (const b of panel.querySelectorAll("button[type=submit]")) b.disabled = false;
  }
}

export function debounce(fn, ms) {
  let timer = null;
  return (...args) => {
    clearTimeout(timer);
    timer = setTimeout(() => fn(...args), ms);
  };
}

/** Only the latest call counts: earlier requests are aborted. */
export function latest() {
  let controller = null;
  return () => {
    controller?.abort();
    controller = new AbortController();
    return controller.signal;
  };
}

export const isAbort = (e) => e?.name === "AbortError";

export function el(tag, attrs = {}, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") node.className = v;
    else if (k === "text") node.textContent = v;
    else node.setAttribute(k, v);
  }
  for (const c of children) node.append(c);
  return node;
}

/** A definition list of [term, value] pairs (value: text or a node). */
export function facts(pairs) {
  const dl = el("dl");
  for (const [term, value] of pairs) dl.append(el("dt", { text: term }), el("dd", { "data-term": term }, value));
  return dl;
}

export function badge(ok, yes, no) {
  return el("span", { class: ok ? "badge" : "badge no", text: ok ? yes : no });
}

/** The integer in an input, or the text as typed (the API names what is wrong with it). */
export function intOrText(value) {
  const t = value.trim();
  return /^-?\d+$/.test(t) ? Number(t) : t;
}

/** A number typed as a decimal, or the text as typed (the API names what is wrong with it). */
export function numberOrText(value) {
  const t = value.trim();
  return /^-?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i.test(t) ? Number(t) : t;
}
