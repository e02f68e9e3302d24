// A panel listing a result's warnings in a red box, so that a caveat is read before the plots.

export function warningsPanel(id, title, warnings) {
  const box = document.createElement("div");
  box.className = "form-errors";
  box.dataset.warnings = String(warnings.length);
  const list = document.createElement("ul");
  for (const warning of warnings) {
    const item = document.createElement("li");
    item.textContent = typeof warning === "string" ? warning : warning.message ?? JSON.stringify(warning);
    list.append(item);
  }
  box.append(list);
  return { type: "node", id, title, node: box };
}
