// The Result tab: open a job (also after a reload, from #job=<id>), render its view, downloads.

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
    };
    this.loaded = null;
    this.el.json.addEventListener("click", () => this.downloadJson());
    this.el.csv.addEventListener("click", () => this.downloadCsv());
  }

  async open(id) {
    this.showTab("result");
    this.el.view.dataset.state = "loading";
    this.el.view.innerHTML = '<p class="muted">loading the result…</p>';
    this.el.title.textContent = `Job ${id}`;
    try {
      this.loaded = await loadJob(id);
    } catch (error) {
      this.el.view.dataset.state = "error";
      this.el.view.innerHTML = "";
      const note = document.createElement("div");
      note.className = "view-missing";
      note.textContent = `Cannot open job ${id}: ${error.message}`;
      this.el.view.append(note);
      showError("Cannot open the job", error);
      return;
    }
    history.replaceState(null, "", `#job=${id}`);
    const { job, spec, result } = this.loaded;
    this.el.title.textContent = jobLabel(this.loaded);
    this.el.view.dataset.analysis = job.analysis;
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
