// REXS import on the dashboard: a .rexs, .rexsj or .rexsz file dropped on the "Saved designs"
// section (or picked with its button) is sent to POST /api/v1/designs/import?save=true; the
// stored designs appear in the list, the first opens in the editor, and what was estimated is
// listed under the drop zone.

import { ApiError } from "./api.js";
import { notify, showError } from "./notices.js";

const CONTENT_TYPES = { rexs: "application/xml", rexsj: "application/json", rexsz: "application/zip" };

function contentType(file) {
  const suffix = file.name.split(".").pop().toLowerCase();
  return CONTENT_TYPES[suffix] ?? "application/octet-stream";
}

function apiKeyHeader() {
  try {
    const key = localStorage.getItem("gearvib.apiKey");
    return key ? { authorization: `Bearer ${key}` } : {};
  } catch {
    return {};
  }
}

async function importFile(file) {
  const response = await fetch("/api/v1/designs/import?save=true", {
    method: "POST",
    headers: { accept: "application/json", "content-type": contentType(file), ...apiKeyHeader() },
    body: await file.arrayBuffer(),
  });
  const data = await response.json().catch(() => null);
  if (!response.ok) throw new ApiError(response.status, data?.detail ?? `HTTP ${response.status}`);
  return data;
}

function dropZone() {
  const zone = document.createElement("div");
  zone.id = "rexs-drop";
  zone.className = "muted";
  zone.dataset.state = "idle";
  zone.innerHTML = `<p>Drop a REXS file (.rexs, .rexsj, .rexsz) here to import it, or
    <label class="link">choose one<input type="file" id="rexs-file" accept=".rexs,.rexsj,.rexsz" hidden></label>.</p>
    <ul id="rexs-warnings" class="plain-list"></ul>`;
  return zone;
}

function showWarnings(zone, warnings) {
  const list = zone.querySelector("#rexs-warnings");
  list.replaceChildren(
    ...warnings.map((text) => {
      const item = document.createElement("li");
      item.textContent = text;
      return item;
    }),
  );
}

export function installRexsImport(saved) {
  const zone = dropZone();
  saved.list.closest("section").append(zone);
  const accept = async (file) => {
    if (!file) return;
    zone.dataset.state = "importing";
    try {
      const imported = await importFile(file);
      showWarnings(zone, imported.warnings);
      await saved.refresh();
      if (imported.design_ids.length) await saved.open(imported.design_ids[0]);
      notify(`Imported ${imported.designs.length} design(s) from ${file.name} (${imported.warnings.length} estimates and notes)`, "info");
      zone.dataset.state = "imported";
    } catch (error) {
      zone.dataset.state = "failed";
      showError(`Cannot import ${file.name}`, error);
    }
  };
  const section = zone.closest("section");
  section.addEventListener("dragover", (event) => {
    event.preventDefault();
    zone.classList.add("dragging");
  });
  section.addEventListener("dragleave", () => zone.classList.remove("dragging"));
  section.addEventListener("drop", (event) => {
    event.preventDefault();
    zone.classList.remove("dragging");
    accept(event.dataTransfer?.files?.[0]);
  });
  zone.querySelector("#rexs-file").addEventListener("change", (event) => accept(event.target.files[0]));
}
