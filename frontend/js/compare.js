// Comparison: the same view for two or more jobs overlaid — 2-D curves of a plot id merged
// (one colour per job, the view's dash styles kept), tables side by side.

import { loadJob, jobLabel } from "./results.js";
import { COLORS, renderPanels } from "./plot_helpers.js";
import { showError } from "./notices.js";
import { viewFor } from "./views/index.js";

function mergePlots(id, items) {
  const first = items[0].panel;
  const data = [];
  items.forEach(({ label, panel }, jobIndex) => {
    const color = COLORS.series[jobIndex % COLORS.series.length];
    for (const trace of panel.data) {
      if (trace.type && !["scatter", "bar", "scattergl"].includes(trace.type)) continue;
      const merged = { ...trace, name: `${label}: ${trace.name ?? ""}`, legendgroup: label, showlegend: trace.showlegend !== false };
      if (trace.type === "bar") merged.marker = { ...(trace.marker ?? {}), color };
      else merged.line = { ...(trace.line ?? {}), color };
      if (merged.marker && trace.type !== "bar") merged.marker = { ...merged.marker, color };
      if (trace.fillcolor) merged.fillcolor = trace.fillcolor;
      data.push(merged);
    }
  });
  return { ...first, id, title: `${first.title} — ${items.length} jobs`, data, frames: undefined, controls: undefined, after: undefined, layout: { ...first.layout, barmode: "group" } };
}

function mergeTables(id, items) {
  const first = items[0].panel;
  const key = first.columns[0].key;
  const rows = new Map();
  items.forEach(({ panel }, jobIndex) => {
    for (const row of panel.rows) {
      const name = row[key];
      if (!rows.has(name)) rows.set(name, { [key]: name });
      const valueKey = panel.columns[1]?.key;
      rows.get(name)[`job${jobIndex}`] = row[valueKey];
    }
  });
  return {
    type: "table",
    id,
    title: `${first.title} — ${items.length} jobs`,
    columns: [first.columns[0], ...items.map(({ label }, jobIndex) => ({ key: `job${jobIndex}`, label }))],
    rows: [...rows.values()],
  };
}

export async function compareJobs(container, jobs) {
  container.replaceChildren();
  if (jobs.length < 2) {
    await renderPanels(container, [{ type: "missing", id: "compare-help", title: "Comparison", message: "Tick at least two succeeded jobs in the Jobs tab." }]);
    return;
  }
  const analyses = new Set(jobs.map((job) => job.analysis));
  if (analyses.size > 1) {
    await renderPanels(container, [{ type: "missing", id: "compare-help", title: "Comparison", message: `The ticked jobs are of different analyses (${[...analyses].join(", ")}); compare jobs of one analysis.` }]);
    return;
  }
  let loaded;
  try {
    loaded = await Promise.all(jobs.map((job) => loadJob(job.id)));
  } catch (error) {
    showError("Cannot load the jobs to compare", error);
    await renderPanels(container, [{ type: "missing", id: "compare-error", title: "Comparison", message: error.message }]);
    return;
  }
  const view = viewFor(jobs[0].analysis);
  const byId = new Map();
  for (const item of loaded) {
    const label = jobLabel(item);
    for (const panel of view.panels(item.result, item.spec)) {
      if (!byId.has(panel.id)) byId.set(panel.id, []);
      byId.get(panel.id).push({ label, panel });
    }
  }
  const panels = [];
  for (const [id, items] of byId) {
    const kinds = new Set(items.map((item) => item.panel.type));
    if (kinds.size !== 1) continue;
    const kind = items[0].panel.type;
    if (kind === "plot" && items[0].panel.compare !== false) panels.push(mergePlots(id, items));
    else if (kind === "table" && items[0].panel.columns.length === 2) panels.push(mergeTables(id, items));
  }
  if (!panels.length) panels.push({ type: "missing", id: "compare-empty", title: "Comparison", message: "This view has no curves that can be overlaid." });
  container.dataset.state = "loading";
  await renderPanels(container, panels);
  container.dataset.state = "rendered";
}
