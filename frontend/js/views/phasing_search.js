// View of ``phasing-search``: ranked table of the matching planetary sets (ratio, N, spacing,
// what cancels, the phase category of every scored harmonic), Z_s versus Z_r coloured by N, and
// the gear ratio versus rank against the target.

import { COLORS, axis, missing, need } from "../plot_helpers.js";

const CATEGORY_CODES = { "in-phase": "I", "sequential-phase": "S", "counter-phase": "C", "out-of-phase": "O" };

function targetText(target) {
  if (!Array.isArray(target) || !target.length) return "any phasing (no target)";
  return target.map((t) => `${t.quantities.map((q) => q.replace("_", " ")).join(" + ")} at p = ${t.harmonics.join(", ")}`).join("; ");
}

function rankTable(result, target) {
  const cancels = targetText(target);
  return {
    type: "table",
    id: "matches",
    title: `Matching sets, best first (${result.matches.length} shown of ${result.matches_found} matches; ${result.assemblable} assemblable of ${result.candidates} candidates). Categories of p = 1…${result.score_harmonics}: I in-phase, S sequential-phase, C counter-phase, O out-of-phase`,
    columns: [
      { key: "rank", label: "Rank" }, { key: "sun_teeth", label: "Z_s" }, { key: "planet_teeth", label: "Z_p" }, { key: "ring_teeth", label: "Z_r" },
      { key: "planet_count", label: "N" }, { key: "planet_spacing", label: "Spacing" }, { key: "gear_ratio", label: "Ratio" },
      { key: "ratio_error", label: "Ratio error" }, { key: "suppression_score", label: "Suppression score" },
      { key: "cancels", label: "Cancels (target met)" }, { key: "codes", label: "Categories p = 1…S" },
    ],
    rows: result.matches.map((m, i) => ({ ...m, rank: i + 1, cancels, codes: m.categories.map((c) => CATEGORY_CODES[c] ?? "?").join("") })),
  };
}

function teethPlot(matches) {
  const counts = [...new Set(matches.map((m) => m.planet_count))].sort((a, b) => a - b);
  return {
    type: "plot",
    id: "teeth",
    title: "Matching sets: sun versus ring teeth, coloured by planet number N (label: rank; ◆ diametrically opposed spacing)",
    data: counts.map((count, i) => {
      const chosen = matches.map((m, rank) => ({ ...m, rank: rank + 1 })).filter((m) => m.planet_count === count);
      return {
        type: "scatter", mode: "markers+text", name: `N = ${count}`, x: chosen.map((m) => m.sun_teeth), y: chosen.map((m) => m.ring_teeth),
        text: chosen.map((m) => String(m.rank)), textposition: "top center", textfont: { size: 9 },
        marker: { size: 10, color: COLORS.series[i % COLORS.series.length], symbol: chosen.map((m) => (m.planet_spacing === "equal" ? "circle" : "diamond")) },
        hovertemplate: chosen.map((m) => `rank ${m.rank}: Z_s ${m.sun_teeth}, Z_p ${m.planet_teeth}, Z_r ${m.ring_teeth}, N ${m.planet_count} (${m.planet_spacing}), ratio ${m.gear_ratio.toFixed(4)}<extra></extra>`),
      };
    }),
    layout: { xaxis: axis("sun teeth Z_s [–]"), yaxis: axis("ring teeth Z_r [–]") },
  };
}

function ratioPlot(matches, options) {
  const ranks = matches.map((_, i) => i + 1);
  const data = [{
    type: "scatter", mode: "markers", name: "matching set", x: ranks, y: matches.map((m) => m.gear_ratio),
    marker: { size: 8, color: COLORS.series[0] },
  }];
  const shapes = [];
  if (typeof options?.gear_ratio === "number") {
    const tolerance = options.ratio_tolerance ?? 0;
    data.push({ type: "scatter", mode: "lines", name: `target ${options.gear_ratio} ± ${(100 * tolerance).toFixed(1)} %`, x: [0.5, matches.length + 0.5], y: [options.gear_ratio, options.gear_ratio], line: { color: COLORS.linear, dash: "dash" } });
    shapes.push({ type: "rect", xref: "paper", x0: 0, x1: 1, y0: options.gear_ratio * (1 - tolerance), y1: options.gear_ratio * (1 + tolerance), fillcolor: "rgba(85,85,85,0.08)", line: { width: 0 }, layer: "below" });
  }
  return {
    type: "plot",
    id: "ratio-rank",
    title: `Gear ratio (${options?.ratio_kind ?? "sun-to-carrier"}) versus rank`,
    data,
    layout: { xaxis: axis("rank [–]"), yaxis: axis("gear ratio [–]"), shapes },
  };
}

export function panels(result, spec) {
  const absent = need(result, ["matches"]);
  if (absent) return [missing("matches", "Matching sets", absent)];
  if (!result.matches.length) return [missing("matches", "Matching sets", `no set of the ${result.assemblable} assemblable candidates meets the target (${targetText(spec?.options?.target)})`)];
  return [rankTable(result, spec?.options?.target), teethPlot(result.matches), ratioPlot(result.matches, spec?.options)];
}
