// User-visible notices: every error ends up here (or at a form field), never only in the console.

const box = () => document.getElementById("notices");

export function notify(message, kind = "error") {
  const item = document.createElement("div");
  item.className = `notice ${kind}`;
  item.dataset.kind = kind;
  const text = document.createElement("span");
  text.textContent = message;
  const close = document.createElement("button");
  close.textContent = "×";
  close.title = "dismiss";
  close.addEventListener("click", () => item.remove());
  item.append(text, close);
  box().append(item);
  if (kind !== "error") setTimeout(() => item.remove(), 4000);
  return item;
}

export function showError(context, error) {
  return notify(`${context}: ${error?.message ?? error}`, "error");
}
