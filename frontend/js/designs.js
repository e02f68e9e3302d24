// Sidebar lists (examples, saved designs) and the editor's save / duplicate / delete actions.

import { api, ApiError } from "./api.js";
import { notify, showError } from "./notices.js";

function listItem(label, title, onClick, attributes = {}) {
  const item = document.createElement("li");
  const button = document.createElement("button");
  button.type = "button";
  button.textContent = label;
  button.title = title;
  Object.assign(button.dataset, attributes);
  button.addEventListener("click", onClick);
  item.append(button);
  return item;
}

export function renderExamples(examples, onOpen) {
  const list = document.getElementById("examples-list");
  list.replaceChildren();
  if (!examples.length) list.innerHTML = '<li class="muted">no examples shipped</li>';
  for (const example of examples) {
    list.append(listItem(example.name, example.spec?.design?.name ?? example.name, () => onOpen(example), { example: example.name }));
  }
}

export class SavedDesigns {
  constructor(editor) {
    this.editor = editor;
    this.list = document.getElementById("designs-list");
    editor.el.save.addEventListener("click", () => this.save());
    editor.el.duplicate.addEventListener("click", () => this.duplicate());
    editor.el.remove.addEventListener("click", () => this.remove());
    import("./rexs_import.js").then((module) => module.installRexsImport(this));
  }

  async refresh() {
    try {
      const designs = await api.designs();
      this.list.replaceChildren();
      if (!designs.length) this.list.innerHTML = '<li class="muted">none yet — open an example and save it</li>';
      for (const stored of designs) {
        this.list.append(listItem(stored.name || stored.id, `${stored.kind}, updated ${stored.updated_at}`, () => this.open(stored.id), { designId: stored.id }));
      }
    } catch (error) {
      this.list.innerHTML = "";
      showError("Cannot list saved designs", error);
    }
  }

  async open(id) {
    try {
      const stored = await api.design(id);
      this.editor.load(stored.design, { storedId: stored.id, origin: `saved design ${stored.id.slice(0, 8)}` });
    } catch (error) {
      showError("Cannot open the design", error);
    }
  }

  async save() {
    const doc = this.editor.current();
    if (!doc) return;
    this.editor.clearErrors();
    try {
      const stored = this.editor.storedId ? await api.replaceDesign(this.editor.storedId, doc) : await api.createDesign(doc);
      this.editor.load(stored.design, { storedId: stored.id, origin: `saved design ${stored.id.slice(0, 8)}` });
      notify(`Saved “${stored.name || stored.id}”`, "info");
      await this.refresh();
    } catch (error) {
      this.reject(error);
    }
  }

  async duplicate() {
    const doc = this.editor.current();
    if (!doc) return;
    doc.name = `${doc.name || "design"} (copy)`;
    this.editor.clearErrors();
    try {
      const stored = await api.createDesign(doc);
      this.editor.load(stored.design, { storedId: stored.id, origin: `saved design ${stored.id.slice(0, 8)}` });
      notify(`Duplicated as “${stored.name}”`, "info");
      await this.refresh();
    } catch (error) {
      this.reject(error);
    }
  }

  async remove() {
    const id = this.editor.storedId;
    if (!id) return;
    try {
      await api.deleteDesign(id);
      this.editor.storedId = null;
      this.editor.el.origin.textContent = "unsaved (deleted from the store)";
      this.editor.updateButtons();
      notify("Design deleted", "info");
      await this.refresh();
    } catch (error) {
      showError("Cannot delete the design", error);
    }
  }

  reject(error) {
    if (error instanceof ApiError && error.status === 422) this.editor.showErrors(error.detail);
    else showError("Cannot save the design", error);
  }
}
