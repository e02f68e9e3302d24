// Launching analyses (options form from each analysis's JSON Schema) and the live job list.

import { api, ApiError } from "./api.js";
import { SchemaForm } from "./schema_form.js";
import { showError } from "./notices.js";
import { formatDuration, jobTimes } from "./time_format.js";

const TERMINAL = new Set(["succeeded", "failed", "cancelled"]);
// A failed job opens too: the result tab then says why it has no result.
const OPENABLE = new Set(["succeeded", "failed"]);

export class JobsPanel {
  constructor({ analyses, editor, onOpen, onDesignErrors }) {
    this.analyses = new Map(analyses.map((analysis) => [analysis.name, analysis]));
    this.editor = editor;
    this.onOpen = onOpen;
    this.onDesignErrors = onDesignErrors;
    this.options = {};
    this.rows = new Map();
    this.names = new Map();
    this.autoOpen = new Set();
    this.checked = new Set();
    this.timer = null;
    this.el = {
      analysis: document.getElementById("launch-analysis"),
      force: document.getElementById("launch-force"),
      run: document.getElementById("launch-run"),
      summary: document.getElementById("launch-summary"),
      errors: document.getElementById("launch-errors"),
      options: document.getElementById("options-form"),
      body: document.querySelector("#jobs-table tbody"),
    };
    for (const name of this.analyses.keys()) {
      const option = document.createElement("option");
      option.value = option.textContent = name;
      this.el.analysis.append(option);
    }
    this.el.analysis.addEventListener("change", () => this.setLaunch(this.el.analysis.value, {}));
    this.el.run.addEventListener("click", () => this.launch());
    if (this.analyses.size) this.setLaunch(this.el.analysis.value, {});
  }

  /** Select ``analysis`` with ``options`` (e.g. from an example) in the launch form. */
  setLaunch(name, options) {
    const analysis = this.analyses.get(name);
    this.clearErrors();
    if (!analysis) {
      this.el.summary.textContent = "";
      this.el.options.innerHTML = `<p class="view-missing">Analysis “${name}” is not registered in this service (yet); pick another one.</p>`;
      this.el.run.disabled = true;
      return;
    }
    this.el.run.disabled = false;
    this.el.analysis.value = name;
    this.el.summary.textContent = analysis.summary;
    const schema = analysis.options_schema;
    this.form = new SchemaForm(schema, (structural) => structural && this.renderOptions());
    this.options = { ...this.form.defaultValue(schema), ...JSON.parse(JSON.stringify(options ?? {})) };
    this.renderOptions();
  }

  renderOptions() {
    const schema = this.analyses.get(this.el.analysis.value).options_schema;
    this.el.options.replaceChildren();
    if (!Object.keys(schema.properties ?? {}).length) {
      this.el.options.innerHTML = '<p class="muted">This analysis takes no options.</p>';
      return;
    }
    const box = document.createElement("fieldset");
    box.className = "group";
    box.dataset.group = "options";
    const legend = document.createElement("legend");
    legend.textContent = "Options";
    box.append(legend);
    this.form.fields.clear();
    this.form.renderObjectFields(box, schema, this.options, []);
    this.el.options.append(box);
  }

  clearErrors() {
    this.el.errors.hidden = true;
    this.el.errors.replaceChildren();
    this.form?.clearErrors();
  }

  async launch() {
    const design = this.editor.current();
    this.clearErrors();
    if (!design) {
      this.showLaunchError("Open or create a design first (Design tab).");
      return;
    }
    const spec = { analysis: this.el.analysis.value, design, options: this.options, force: this.el.force.checked };
    this.el.run.disabled = true;
    try {
      const job = await api.submitJob(spec);
      this.autoOpen.add(job.id);
      this.names.set(job.id, design.name || design.kind);
      this.upsert(job);
      if (job.status === "succeeded") this.open(job.id);
      this.poll();
    } catch (error) {
      this.reject(error);
    } finally {
      this.el.run.disabled = false;
    }
  }

  reject(error) {
    if (!(error instanceof ApiError) || error.status !== 422) {
      this.showLaunchError(`The job was not accepted: ${error.message}`);
      return;
    }
    const designErrors = error.detail.filter((item) => item.loc?.[1] === "design");
    const optionErrors = error.detail
      .filter((item) => item.loc?.[1] === "options")
      .map((item) => ({ ...item, loc: item.loc.slice(2) }));
    if (designErrors.length) this.onDesignErrors(designErrors);
    if (optionErrors.length) this.form.showErrors(optionErrors);
    const list = document.createElement("ul");
    for (const item of error.detail) {
      const li = document.createElement("li");
      li.textContent = `${(item.loc ?? []).slice(1).join(".")}: ${item.msg}`;
      list.append(li);
    }
    this.el.errors.replaceChildren(
      `The service rejected the job${designErrors.length ? " (design problems are marked in the Design tab)" : ""}:`,
      list,
    );
    this.el.errors.hidden = false;
  }

  showLaunchError(message) {
    this.el.errors.textContent = message;
    this.el.errors.hidden = false;
  }

  async refresh() {
    let jobs;
    try {
      jobs = await api.jobs();
    } catch (error) {
      if (!this.listFailed) showError("Cannot list jobs", error);
      this.listFailed = true;
      return [];
    }
    this.listFailed = false;
    const seen = new Set();
    jobs.forEach((job, index) => {
      seen.add(job.id);
      this.upsert(job, index);
    });
    for (const [id, row] of this.rows) {
      if (!seen.has(id)) {
        row.tr.remove();
        this.rows.delete(id);
      }
    }
    return jobs;
  }

  poll() {
    clearTimeout(this.timer);
    const tick = async () => {
      const jobs = await this.refresh();
      const active = jobs.some((job) => !TERMINAL.has(job.status));
      this.timer = setTimeout(tick, active ? 400 : 4000);
    };
    tick();
  }

  upsert(job, index = 0) {
    let row = this.rows.get(job.id);
    if (!row) {
      row = this.createRow(job);
      this.rows.set(job.id, row);
      const reference = this.el.body.children[index] ?? null;
      this.el.body.insertBefore(row.tr, reference);
    }
    const previous = row.job?.status;
    row.job = job;
    const { elapsed, remaining } = jobTimes(job);
    row.tr.dataset.status = job.status;
    row.status.textContent = job.status;
    row.status.className = `status status-${job.status}`;
    row.progress.value = job.progress;
    row.percent.textContent = `${Math.round(job.progress * 100)} %`;
    row.elapsed.textContent = formatDuration(elapsed);
    row.remaining.textContent = job.status === "running" || job.status === "queued" ? formatDuration(remaining) : "—";
    row.message.textContent = job.message ?? "";
    row.message.title = job.message ?? "";
    row.error.textContent = job.error ? `Error: ${job.error}` : "";
    row.error.hidden = !job.error;
    row.open.hidden = !OPENABLE.has(job.status);
    row.cancel.hidden = TERMINAL.has(job.status);
    row.select.disabled = job.status !== "succeeded";
    row.design.textContent = this.names.get(job.id) ?? "…";
    if (!this.names.has(job.id)) this.loadName(job.id, row);
    if (OPENABLE.has(job.status) && previous && !OPENABLE.has(previous) && this.autoOpen.has(job.id)) {
      this.autoOpen.delete(job.id);
      this.open(job.id);
    }
  }

  async loadName(id, row) {
    this.names.set(id, "…");
    try {
      const spec = await api.jobSpec(id);
      this.names.set(id, spec.design?.name || spec.design?.kind || "(design)");
    } catch (error) {
      this.names.set(id, `(spec unavailable: ${error.message})`);
    }
    row.design.textContent = this.names.get(id);
  }

  createRow(job) {
    const tr = document.createElement("tr");
    tr.dataset.jobId = job.id;
    const cell = (child) => {
      const td = document.createElement("td");
      if (child) td.append(child);
      tr.append(td);
      return td;
    };
    const select = document.createElement("input");
    select.type = "checkbox";
    select.title = "tick to compare";
    select.className = "compare-select";
    select.addEventListener("change", () => (select.checked ? this.checked.add(job.id) : this.checked.delete(job.id)));
    cell(select);
    cell(document.createTextNode(job.analysis)).title = job.id;
    const design = cell();
    const status = document.createElement("span");
    cell(status);
    const progress = document.createElement("progress");
    progress.max = 1;
    const percent = document.createElement("span");
    percent.className = "percent";
    const progressCell = cell(progress);
    progressCell.append(" ", percent);
    const elapsed = cell();
    elapsed.className = "elapsed";
    const remaining = cell();
    remaining.className = "remaining";
    const messageCell = cell();
    messageCell.className = "message";
    const message = document.createElement("span");
    const error = document.createElement("div");
    error.className = "job-error";
    messageCell.append(message, error);
    const open = document.createElement("button");
    open.textContent = "Open";
    open.className = "open-job";
    open.addEventListener("click", () => this.open(job.id));
    const cancel = document.createElement("button");
    cancel.textContent = "Cancel";
    cancel.className = "cancel-job danger";
    cancel.addEventListener("click", () => this.cancel(job.id));
    const actions = cell(open);
    actions.append(cancel);
    return { tr, select, design, status, progress, percent, elapsed, remaining, message, error, open, cancel };
  }

  async cancel(id) {
    try {
      this.upsert(await api.cancelJob(id));
    } catch (error) {
      showError("Cannot cancel the job", error);
    }
  }

  open(id) {
    this.highlight(id);
    this.onOpen(id);
  }

  /** Mark the row of job ``id`` as the one shown. */
  highlight(id) {
    for (const [rowId, row] of this.rows) row.tr.classList.toggle("selected", rowId === id);
  }

  selectedForComparison() {
    return [...this.checked].filter((id) => this.rows.get(id)?.job.status === "succeeded").map((id) => this.rows.get(id).job);
  }
}
