// CSV export of the curves in a result: every array of flat records and every group of
// equal-length number arrays found in it becomes a table.

function isScalar(value) {
  return value === null || ["number", "string", "boolean"].includes(typeof value);
}

/** Tables in ``result``: [{name, columns, rows}] (rows are arrays, one per point). */
export function findTables(result) {
  const tables = [];
  const walk = (node, path) => {
    if (Array.isArray(node)) {
      if (node.length && node.every((item) => item && typeof item === "object" && !Array.isArray(item))) {
        const columns = [...new Set(node.flatMap((item) => Object.keys(item).filter((key) => isScalar(item[key]))))];
        if (columns.length) tables.push({ name: path.join(".") || "result", columns, rows: node.map((item) => columns.map((key) => item[key])) });
        node.forEach((item, index) => walk(item, [...path, index]));
      }
      return;
    }
    if (!node || typeof node !== "object") return;
    const byLength = new Map();
    for (const [key, value] of Object.entries(node)) {
      if (Array.isArray(value) && value.length > 1 && value.every((v) => typeof v === "number")) {
        if (!byLength.has(value.length)) byLength.set(value.length, []);
        byLength.get(value.length).push(key);
      } else if (value && typeof value === "object") walk(value, [...path, key]);
    }
    for (const [length, keys] of byLength) {
      tables.push({
        name: `${path.join(".") || "result"} (${keys.length} × ${length})`,
        columns: keys,
        rows: Array.from({ length }, (_, i) => keys.map((key) => node[key][i])),
      });
    }
  };
  walk(result, []);
  const scalars = Object.entries(result ?? {}).filter(([, value]) => typeof value === "number" || typeof value === "string" || typeof value === "boolean");
  if (scalars.length) tables.push({ name: "scalars", columns: ["quantity", "value"], rows: scalars });
  return tables;
}

function cell(value) {
  if (value === null || value === undefined) return "";
  const text = String(value);
  return /[",\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

export function toCsv(table) {
  return [table.columns, ...table.rows].map((row) => row.map(cell).join(",")).join("\n") + "\n";
}

export function download(filename, text, type) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = document.createElement("a");
  link.href = url;
  link.download = filename;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
