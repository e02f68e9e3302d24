// Rendering of view panels (Plotly plots, tables, messages) and the shared colour scheme.
// Every plot sets data-rendered="true" once Plotly has drawn it; every failure is shown in place.

import { formatNumber, labelOf } from "./units.js";

export const COLORS = {
  linear: "#555555",
  nonlinear: "#d62728",
  up: "#d62728",
  down: "#1f77b4",
  stable: "#1f77b4",
  unstable: "#d62728",
  artefact: "#9467bd",
  numerical: "#2ca02c",
  onset: "#ff7f0e",
  pinion: "#1f77b4",
  gear: "#d62728",
  contactLoss: "rgba(255, 165, 0, 0.18)",
  series: ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf", "#7f7f7f", "#bcbd22"],
};

export const BASE_LAYOUT = {
  margin: { l: 70, r: 20, t: 36, b: 56 },
  font: { size: 12 },
  legend: { orientation: "h", y: -0.2 },
  hovermode: "closest",
};

export function axis(title, extra = {}) {
  return { title: { text: title }, automargin: true, zeroline: false, ...extra };
}

/** A panel saying why it has nothing to show (a missing field, an analysis that failed). */
export function missing(id, title, message) {
  return { type: "missing", id, title, message };
}

export function need(result, fields) {
  const absent = fields.filter((field) => result?.[field] === undefined || result?.[field] === null);
  return absent.length ? `the result has no ${absent.map((f) => `“${f}”`).join(", ")}` : null;
}

function panelBox(panel) {
  const box = document.createElement("div");
  box.className = "panel";
  box.dataset.panel = panel.id;
  if (panel.title) {
    const heading = document.createElement("h4");
    heading.textContent = panel.title;
    box.append(heading);
  }
  return box;
}

function missingBox(box, message) {
  const note = document.createElement("div");
  note.className = "view-missing";
  note.textContent = message;
  box.append(note);
}

async function renderPlot(box, panel) {
  if (typeof window.Plotly === "undefined") {
    missingBox(box, "Plotly did not load (/vendor/plotly.min.js); plots cannot be drawn.");
    return;
  }
  if (panel.controls) box.append(panel.controls);
  const div = document.createElement("div");
  div.className = `plot${panel.tall ? " tall" : ""}`;
  div.dataset.plotId = panel.id;
  box.append(div);
  const layout = { ...BASE_LAYOUT, ...panel.layout };
  await window.Plotly.newPlot(div, panel.data, layout, { responsive: true, displaylogo: false, ...panel.config });
  if (panel.frames) await window.Plotly.addFrames(div, panel.frames);
  div.dataset.rendered = "true";
  panel.after?.(div);
}

function renderTable(box, panel) {
  const table = document.createElement("table");
  table.className = "values";
  table.dataset.table = panel.id;
  const head = document.createElement("tr");
  for (const column of panel.columns) {
    const th = document.createElement("th");
    th.textContent = column.label;
    head.append(th);
  }
  const thead = document.createElement("thead");
  thead.append(head);
  const tbody = document.createElement("tbody");
  for (const row of panel.rows) {
    const tr = document.createElement("tr");
    for (const column of panel.columns) {
      const td = document.createElement("td");
      const value = row[column.key];
      td.textContent = value === undefined || value === null ? "—" : typeof value === "number" ? formatNumber(value) : String(value);
      if (typeof value === "number") td.className = "num";
      tr.append(td);
    }
    tbody.append(tr);
  }
  table.append(thead, tbody);
  box.append(table);
}

/** Render ``panels`` into ``container``; resolves when every plot has been drawn. */
export async function renderPanels(container, panels) {
  container.replaceChildren();
  if (!panels.length) {
    const box = panelBox({ id: "empty", title: "" });
    missingBox(box, "This view has nothing to show for this result.");
    container.append(box);
  }
  const pending = [];
  for (const panel of panels) {
    const box = panelBox(panel);
    container.append(box);
    try {
      if (panel.type === "plot") pending.push(renderPlot(box, panel).catch((error) => missingBox(box, `Plot failed: ${error.message}`)));
      else if (panel.type === "table") renderTable(box, panel);
      else if (panel.type === "missing") missingBox(box, panel.message);
      else if (panel.type === "node") box.append(panel.node);
    } catch (error) {
      missingBox(box, `Panel failed: ${error.message}`);
    }
  }
  await Promise.all(pending);
}

/** A table panel of every scalar (number, string, boolean) field of ``object``. */
export function scalarTable(id, title, object, skip = []) {
  const rows = Object.entries(object ?? {})
    .filter(([key, value]) => !skip.includes(key) && ["number", "string", "boolean"].includes(typeof value))
    .map(([key, value]) => ({ quantity: labelOf(key), value }));
  if (!rows.length) return missing(id, title, "the result has no scalar values");
  return { type: "table", id, title, columns: [{ key: "quantity", label: "Quantity" }, { key: "value", label: "Value" }], rows };
}

/** Evenly spaced numbers. */
export function linspace(start, stop, count) {
  return Array.from({ length: count }, (_, i) => start + ((stop - start) * i) / Math.max(1, count - 1));
}

export function circle(cx, cy, radius, count = 181) {
  const t = linspace(0, 2 * Math.PI, count);
  return { x: t.map((a) => cx + radius * Math.cos(a)), y: t.map((a) => cy + radius * Math.sin(a)) };
}
