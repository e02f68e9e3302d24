// The Result tab: open a job, render its view with an index of its sections, downloads. The
// shown job is the page's #job=<id>: opening one from the dashboard adds a history entry, and a
// pasted link, back and forward show the job their #job= names.

import { api } from "./api.js";
import { download, findTables, toCsv } from "./csv.js";
import { renderPanels } from "./plot_helpers.js";
import { showError } from "./notices.js";
import { viewFor } from "./views/index.js";

export async function loadJob(id) {
  const [job, spec] = await Promise.all([api.job(id), api.jobSpec(id)]);
  const result = job.status === "succeeded" ? await api.jobResult(id) : null;
  return { job, spec, result };
}

/** The job id in ``hash`` (``#job=<id>``), or null. */
export function jobInHash(hash = location.hash) {
  return /job=([\w-]+)/.exec(hash)?.[1] ?? null;
}

// A result with fewer sections than this needs no index.
const INDEX_MIN_SECTIONS = 3;

/** Links to every panel heading in ``view``; a click scrolls to the panel below ``index``. */
export function renderSectionIndex(index, view) {
  const headings = [...view.querySelectorAll(":scope > .panel > h4")].filter((h) => h.textContent);
  index.replaceChildren();
  index.hidden = headings.length < INDEX_MIN_SECTIONS;
  if (index.hidden) return;
  const list = document.createElement("ol");
  for (const heading of headings) {
    const box = heading.parentElement;
    box.id = `section-${box.dataset.panel}`;
    const link = document.createElement("a");
    link.href = `#${box.id}`;
    link.textContent = link.title = heading.textContent;
    link.dataset.section = box.dataset.panel;
    link.addEventListener("click", (event) => {
      event.preventDefault(); // the page's hash names the job, not the section
      box.style.scrollMarginTop = `${index.offsetHeight + 8}px`;
      box.scrollIntoView({ block: "start" });
    });
    const item = document.createElement("li");
    item.append(link);
    list.append(item);
  }
  index.append(list);
}

export function jobLabel(loaded) {
  return `${loaded.spec.design?.name || loaded.spec.design?.kind || "design"} · ${loaded.job.analysis} · ${loaded.job.id.slice(0, 6)}`;
}

export class ResultPanel {
  constructor(showTab) {
    this.showTab = showTab;
    this.el = {
      title: document.getElementById("result-title"),
      view: document.getElementById("result-view"),
      json: document.getElementById("download-json"),
      csv: document.getElementById("download-csv"),
      table: document.getElementById("csv-table"),
      index: document.getElementById("result-index"),
    };
    this.loaded = null;
    this.shownId = null;
    this.el.json.addEventListener("click", () => this.downloadJson());
    this.el.csv.addEventListener("click", () => this.downloadCsv());
  }

  /** Open job ``id`` from the dashboard: a new history entry, so that back returns here. */
  open(id) {
    if (jobInHash() !== id) history.pushState(null, "", `#job=${id}`);
    return this.show(id);
  }

  /** Show job ``id``; a job asked for while this one loads wins. */
  async show(id) {
    this.showTab("result");
    this.shownId = id;
    this.el.view.dataset.state = "loading";
    this.el.view.innerHTML = '<p class="muted">loading the result…</p>';
    this.el.index.hidden = true;
    this.el.title.textContent = `Job ${id}`;
    let loaded;
    try {
      loaded = await loadJob(id);
    } catch (error) {
      if (this.shownId !== id) return;
      this.el.view.dataset.state = "error";
      this.el.view.innerHTML = "";
      const note = document.createElement("div");
      note.className = "view-missing";
      note.textContent = `Cannot open job ${id}: ${error.message}`;
      this.el.view.append(note);
      showError("Cannot open the job", error);
      return;
    }
    if (this.shownId !== id) return;
    this.loaded = loaded;
    const { job, spec, result } = loaded;
    this.el.title.textContent = jobLabel(loaded);
    this.el.view.dataset.analysis = job.analysis;
    this.el.view.dataset.jobId = job.id;
    if (!result) {
      this.el.view.dataset.state = "no-result";
      this.el.view.innerHTML = "";
      const note = document.createElement("div");
      note.className = "view-missing";
      note.textContent = job.status === "failed" ? `The job failed: ${job.error ?? job.message}` : `The job is ${job.status}; it has no result.`;
      this.el.view.append(note);
      this.setDownloads([]);
      return;
    }
    this.tables = findTables(result);
    this.setDownloads(this.tables);
    let panels;
    try {
      panels = viewFor(job.analysis).panels(result, spec);
    } catch (error) {
      panels = [{ type: "missing", id: "view-error", title: "View error", message: `The view could not read this result: ${error.message}` }];
    }
    await renderPanels(this.el.view, panels);
    if (this.shownId !== id) return;
    renderSectionIndex(this.el.index, this.el.view);
    this.el.view.dataset.state = "rendered";
  }

  setDownloads(tables) {
    this.el.json.disabled = !this.loaded?.result;
    this.el.table.replaceChildren();
    tables.forEach((table, index) => {
      const option = document.createElement("option");
      option.value = String(index);
      option.textContent = `${table.name} (${table.rows.length} rows)`;
      this.el.table.append(option);
    });
    this.el.table.disabled = this.el.csv.disabled = !tables.length;
  }

  baseName() {
    return `${this.loaded.job.analysis}-${this.loaded.job.id.slice(0, 8)}`;
  }

  downloadJson() {
    if (this.loaded?.result) download(`${this.baseName()}.json`, JSON.stringify(this.loaded.result, null, 2), "application/json");
  }

  downloadCsv() {
    const table = this.tables?.[Number(this.el.table.value)];
    if (table) download(`${this.baseName()}-${table.name.replace(/[^\w.-]+/g, "_")}.csv`, toCsv(table), "text/csv");
  }
}
