// Jobs panel: GET /v1/jobs (polled while a job runs and the panel is shown), submit, cancel, download results.

import { api, busy, clearErrors, el, isAbort, showError } from "./api.js";

const ACTIVE = new Set(["queued", "running"]);
const POLL_MS = 1500;

function row(job, onCancel) {
  const p = job.progress;
  const bar = el("progress", { max: String(p.total), value: String(p.done), "aria-label": `job ${job.id} progress` });
  const actions = el("td", { class: "actions" });
  if (ACTIVE.has(job.state)) {
    const cancel = el("button", { type: "button", text: "Cancel", "aria-label": `cancel job ${job.id}` });
    cancel.addEventListener("click", () => onCancel(job.id));
    actions.append(cancel);
  }
  for (const fmt of ["csv", "jsonl", "json"]) {
    actions.append(el("a", { href: `${job.results_url}?format=${fmt}`, download: `${job.id}.${fmt}`, text: fmt.toUpperCase() }));
  }
  const live = job.live ? ` (live: ${job.live.bound?.toFixed(4) ?? "?"} ≤ η ≤ ${job.live.incumbent?.toFixed(4) ?? "?"})` : "";
  return el("tr", { "data-job": job.id, "data-state": job.state },
    el("td", {}, el("code", { text: job.id })), el("td", { text: job.operation }),
    el("td", { text: job.state + (job.error ? `: ${job.error}` : "") }),
    el("td", {}, bar, ` ${p.done}/${p.total}${p.failed ? `, ${p.failed} failed` : ""}`),
    el("td", { text: (job.best ? job.best.efficiency.exact : "—") + live }),
    el("td", { text: `${job.elapsed_s.toFixed(1)} s${job.eta_s ? `, ${job.eta_s.toFixed(0)} s left` : ""}` }), actions);
}

export function setupJobs(panel) {
  const form = panel.querySelector("#jobs-form"), body = panel.querySelector("#jobs-table tbody");
  let timer = null;

  async function refresh() {
    clearTimeout(timer);
    try {
      const list = await api("GET", "/v1/jobs?limit=50");
      body.replaceChildren(...list.jobs.map((j) => row(j, cancel)));
      if (!list.jobs.length) body.append(el("tr", {}, el("td", { colspan: "7", text: "No jobs yet." })));
      if (list.jobs.some((j) => ACTIVE.has(j.state)) && !panel.hidden) timer = setTimeout(refresh, POLL_MS);
    } catch (e) {
      if (!isAbort(e)) showError(form, e);
    }
  }

  async function cancel(id) {
    try {
      await api("DELETE", `/v1/jobs/${id}`);
    } catch (e) {
      if (e.status !== 409) showError(form, e);
    }
    refresh();
  }

  form.addEventListener("submit", async (ev) => {
    ev.preventDefault();
    let spec;
    try {
      spec = JSON.parse(form.spec.value);
    } catch (e) {
      clearErrors(form);
      form.querySelector("[data-field=spec] .error").textContent = `spec: not JSON (${e.message})`;
      return;
    }
    try {
      await busy(panel, "Submitting…", () => api("POST", "/v1/jobs", spec));
      clearErrors(form);
      refresh();
    } catch (e) {
      if (!isAbort(e)) showError(form, e, { "*": "spec" });
    }
  });
  panel.querySelector("#jobs-refresh").addEventListener("click", refresh);
  return { shown: refresh };
}
