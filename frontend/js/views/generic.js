// Fallback view for an analysis without a dedicated view: its scalars and every curve-like table.

import { COLORS, axis, missing, scalarTable } from "../plot_helpers.js";
import { findTables } from "../csv.js";
import { labelOf } from "../units.js";

export function panels(result) {
  const out = [
    missing("no-dedicated-view", "About this view", "This analysis has no dedicated view in this dashboard version; its numbers are listed and plotted generically below."),
    scalarTable("values", "Values", result),
  ];
  for (const table of findTables(result).filter((t) => t.name !== "scalars").slice(0, 6)) {
    const numeric = table.columns.filter((_, i) => table.rows.every((row) => typeof row[i] === "number"));
    if (numeric.length < 2) continue;
    const [x, ...ys] = numeric;
    const xi = table.columns.indexOf(x);
    out.push({
      type: "plot",
      id: `table-${table.name}`,
      title: table.name,
      data: ys.slice(0, 6).map((y, k) => ({ type: "scatter", mode: "lines+markers", name: labelOf(y), x: table.rows.map((r) => r[xi]), y: table.rows.map((r) => r[table.columns.indexOf(y)]), line: { color: COLORS.series[k % 10] } })),
      layout: { xaxis: axis(labelOf(x)), yaxis: axis("value") },
    });
  }
  return out;
}
