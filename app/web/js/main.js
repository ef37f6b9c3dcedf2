// The page: tabs (arrow keys move between them, the URL's #hash opens one) and the five panels.

import { setupCurves } from "./curves.js";
import { setupGraph } from "./graph.js";
import { setupJobs } from "./jobs.js";
import { setupRing } from "./ring.js";
import { setupSimulation } from "./simulate.js";

const tabs = [...document.querySelectorAll("[role=tab]")];
const names = tabs.map((t) => t.id.replace("tab-", ""));
const panels = {};

function select(name, focus = false) {
  for (const tab of tabs) {
    const on = tab.id === `tab-${name}`;
    tab.setAttribute("aria-selected", String(on));
    tab.tabIndex = on ? 0 : -1;
    document.getElementById(tab.getAttribute("aria-controls")).hidden = !on;
    if (on && focus) tab.focus();
  }
  if (location.hash !== `#${name}`) history.replaceState(null, "", `#${name}`);
  panels[name]?.shown?.();
}

tabs.forEach((tab, i) => {
  tab.addEventListener("click", () => select(names[i]));
  tab.addEventListener("keydown", (ev) => {
    const move = { ArrowRight: 1, ArrowLeft: -1 }[ev.key];
    if (move) { ev.preventDefault(); select(names[(i + move + tabs.length) % tabs.length], true); }
    if (ev.key === "Home") { ev.preventDefault(); select(names[0], true); }
    if (ev.key === "End") { ev.preventDefault(); select(names[tabs.length - 1], true); }
  });
});

const simulate = (shown) => { panels.sim.simulate(shown); select("sim"); };
panels.sim = setupSimulation(document.getElementById("panel-sim"));
panels.curves = setupCurves(document.getElementById("panel-curves"));
panels.ring = setupRing(document.getElementById("panel-ring"), simulate);
panels.graph = setupGraph(document.getElementById("panel-graph"), simulate);
panels.jobs = setupJobs(document.getElementById("panel-jobs"));
window.addEventListener("hashchange", () => names.includes(location.hash.slice(1)) && select(location.hash.slice(1)));
select(names.includes(location.hash.slice(1)) ? location.hash.slice(1) : "curves");
document.body.dataset.ready = "true";
