// CSV export of the curves in a result: every array of flat records and every group of
// equal-length number arrays found in it becomes a table. Records that each carry number arrays
// (contact-pattern frames, mode shapes) also give one long table, a row per array entry; only
// short lists of records are opened record by record, so 64 frames do not give 64 tables.

const MAX_TABLES_PER_LIST = 8;

function isScalar(value) {
  return value === null || ["number", "string", "boolean"].includes(typeof value);
}

function isNumberArray(value) {
  return Array.isArray(value) && value.length > 0 && value.every((v) => typeof v === "number");
}

/** One row per array entry of every record: [record index, record scalars…, array values…]. */
function longTable(records, scalarKeys, name) {
  const common = Object.keys(records[0]).filter((key) => records.every((r) => isNumberArray(r[key])));
  if (!common.length) return null;
  const arrayKeys = common.filter((key) => records.every((r) => r[key].length === r[common[0]].length));
  const rows = records.flatMap((record, index) => record[arrayKeys[0]].map((_, j) => [index, ...scalarKeys.map((key) => record[key]), ...arrayKeys.map((key) => record[key][j])]));
  return { name: `${name} (one row per entry)`, columns: ["item", ...scalarKeys, ...arrayKeys], rows };
}

/** Tables in ``result``: [{name, columns, rows}] (rows are arrays, one per point). */
export function findTables(result) {
  const tables = [];
  const walk = (node, path) => {
    if (Array.isArray(node)) {
      if (node.length && node.every((item) => item && typeof item === "object" && !Array.isArray(item))) {
        const columns = [...new Set(node.flatMap((item) => Object.keys(item).filter((key) => isScalar(item[key]))))];
        const name = path.join(".") || "result";
        if (columns.length) tables.push({ name, columns, rows: node.map((item) => columns.map((key) => item[key])) });
        const long = longTable(node, columns, name);
        if (long) tables.push(long);
        if (node.length <= MAX_TABLES_PER_LIST) node.forEach((item, index) => walk(item, [...path, index]));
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
