// Dashboard start-up: load analyses, examples, schemas and stored designs; wire the tabs and the
// #job=<id> links.

import { api } from "./api.js";
import { compareJobs } from "./compare.js";
import { DesignEditor } from "./design_form.js";
import { SavedDesigns, renderExamples } from "./designs.js";
import { JobsPanel } from "./jobs.js";
import { notify, showError } from "./notices.js";
import { ResultPanel, jobInHash } from "./results.js";

function showTab(name) {
  for (const button of document.querySelectorAll(".tabs button")) button.classList.toggle("active", button.dataset.tab === name);
  for (const panel of document.querySelectorAll(".tab-panel")) panel.hidden = panel.dataset.panel !== name;
  document.body.dataset.tab = name;
}

function renderAnalyses(analyses) {
  const list = document.getElementById("analyses-list");
  list.replaceChildren();
  if (!analyses.length) list.innerHTML = '<li class="muted">no analyses registered</li>';
  for (const analysis of analyses) {
    const item = document.createElement("li");
    item.dataset.analysis = analysis.name;
    const name = document.createElement("span");
    name.className = "analysis-name";
    name.textContent = analysis.name;
    const summary = document.createElement("span");
    summary.className = "analysis-summary";
    summary.textContent = analysis.summary;
    item.append(name, summary);
    list.append(item);
  }
}

async function checkHealth() {
  const badge = document.getElementById("health");
  try {
    const health = await api.health();
    badge.textContent = `service ${health.status} · solver ${health.version}`;
    badge.className = "health ok";
  } catch (error) {
    badge.textContent = `service unavailable: ${error.message}`;
    badge.className = "health bad";
  }
}

async function start() {
  for (const button of document.querySelectorAll(".tabs button")) button.addEventListener("click", () => showTab(button.dataset.tab));
  checkHealth();
  let analyses;
  let examples;
  let openapi;
  try {
    [analyses, examples, openapi] = await Promise.all([api.analyses(), api.examples(), api.openapi()]);
  } catch (error) {
    document.getElementById("analyses-list").innerHTML = "";
    showError("The dashboard could not load the service's analyses", error);
    return;
  }
  renderAnalyses(analyses);
  const editor = new DesignEditor({ openapi });
  const saved = new SavedDesigns(editor);
  const result = new ResultPanel(showTab);
  const jobs = new JobsPanel({
    analyses,
    editor,
    onOpen: (id) => result.open(id),
    onDesignErrors: (detail) => editor.showErrors(detail, "The job's design was rejected"),
  });
  const registered = new Set(analyses.map((analysis) => analysis.name));
  renderExamples(examples, (example) => {
    try {
      editor.load(example.spec.design, { origin: `example ${example.name}` });
    } catch (error) {
      showError(`Cannot open example ${example.name}`, error);
      return;
    }
    if (registered.has(example.analysis)) jobs.setLaunch(example.analysis, example.spec.options ?? {});
    else notify(`Example ${example.name} is for analysis “${example.analysis}”, which this service does not offer.`, "error");
  });
  document.getElementById("compare-run").addEventListener("click", () => {
    compareJobs(document.getElementById("compare-view"), jobs.selectedForComparison()).catch((error) => showError("Comparison failed", error));
  });
  saved.refresh();
  jobs.poll();
  // A job link pasted into the tab, back and forward: show the job the hash names.
  const route = () => {
    const id = jobInHash();
    if (!id) return;
    jobs.highlight(id);
    if (id === result.shownId) showTab("result");
    else result.show(id);
  };
  window.addEventListener("hashchange", route);
  window.addEventListener("popstate", route);
  document.body.dataset.ready = "true";
  route();
}

window.addEventListener("unhandledrejection", (event) => showError("Unexpected error", event.reason));
window.addEventListener("error", (event) => showError("Unexpected error", event.error ?? event.message));
start();
