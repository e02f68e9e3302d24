// Continuation panels of ``pair-response`` with ``method: continuation``: RMS DTE of the traced
// periodic orbits against mesh frequency (stable solid, unstable dashed, period-2 branches apart,
// bifurcation markers by type), their largest Floquet multiplier modulus with |μ| = 1, and per
// surveyed motion the Poincaré section and the DTE spectral lines with the motion's label.

import { COLORS, axis, missing } from "../plot_helpers.js";
import { formatNumber } from "../units.js";

const PERIOD_COLORS = { 1: COLORS.stable, 2: COLORS.numerical };
const BIFURCATION_STYLE = {
  fold: { symbol: "diamond", color: COLORS.onset },
  "period-doubling": { symbol: "square", color: COLORS.numerical },
  "neimark-sacker": { symbol: "star", color: COLORS.artefact },
  "branch-point": { symbol: "cross", color: "#000000" },
};
const SWEEP_MARKERS = {
  up: { name: "speed-up", symbol: "triangle-up", color: COLORS.up },
  down: { name: "speed-down", symbol: "triangle-down", color: COLORS.down },
};

function periodColor(period) {
  return PERIOD_COLORS[period] ?? COLORS.series[(period + 3) % COLORS.series.length];
}

/** Runs of equal stability along ``points`` (arc-length order); each run ends on the first point
 * of the next run, so that the drawn line is continuous. */
function stabilityRuns(points) {
  const runs = [];
  for (let i = 0; i < points.length; i += 1) {
    if (i === 0 || points[i].stable !== points[i - 1].stable) {
      if (runs.length) runs[runs.length - 1].points.push(points[i]);
      runs.push({ stable: points[i].stable, points: [] });
    }
    runs[runs.length - 1].points.push(points[i]);
  }
  return runs;
}

/** The runs of one stability of a branch as one trace, NaN between runs. */
function runTrace(branch, stable, key) {
  const x = [];
  const y = [];
  for (const run of stabilityRuns(branch.points).filter((r) => r.stable === stable)) {
    if (x.length) {
      x.push(NaN);
      y.push(NaN);
    }
    x.push(...run.points.map((p) => p.mesh_frequency_Hz));
    y.push(...run.points.map((p) => p[key]));
  }
  return { x, y };
}

/** Stable (solid) and unstable (dashed) traces of every branch; one legend entry per period and
 * stability. */
function branchTraces(branches) {
  const named = new Set();
  const data = [];
  branches.forEach((branch, index) => {
    for (const stable of [true, false]) {
      const trace = runTrace(branch, stable, "rms_dte_um");
      if (!trace.x.length) continue;
      const name = `period ${branch.period_cycles}, ${stable ? "stable" : "unstable"}`;
      data.push({
        type: "scatter", mode: "lines", name, ...trace, legendgroup: name, showlegend: !named.has(name),
        line: { color: periodColor(branch.period_cycles), dash: stable ? "solid" : "dash", width: branch.period_cycles === 1 ? 2.5 : 2 },
        hovertemplate: `branch ${index} (${name})<br>%{x:.1f} Hz, %{y:.4g} µm<extra></extra>`,
      });
      named.add(name);
    }
  });
  return data;
}

/** One marker trace per bifurcation type present. */
function bifurcationTraces(bifurcations) {
  const data = [];
  for (const [kind, style] of Object.entries(BIFURCATION_STYLE)) {
    const chosen = bifurcations.filter((b) => b.type === kind);
    if (!chosen.length) continue;
    data.push({
      type: "scatter", mode: "markers", name: kind,
      x: chosen.map((b) => b.mesh_frequency_Hz), y: chosen.map((b) => b.rms_dte_um),
      hovertext: chosen.map((b) => `${kind} at ${b.mesh_frequency_Hz.toFixed(1)} Hz (branch ${b.branch}), ${formatNumber(b.rms_dte_um)} µm`),
      hoverinfo: "text",
      marker: { symbol: style.symbol, size: 11, color: style.color, line: { width: 1, color: "#000" } },
    });
  }
  return data;
}

/** Time-sweep points of the same result as markers over the branches. */
function sweepTraces(points) {
  const data = [];
  for (const [sweep, style] of Object.entries(SWEEP_MARKERS)) {
    const chosen = points.filter((p) => p.sweep === sweep).sort((a, b) => a.mesh_frequency_Hz - b.mesh_frequency_Hz);
    if (!chosen.length) continue;
    data.push({
      type: "scatter", mode: "markers", name: style.name,
      x: chosen.map((p) => p.mesh_frequency_Hz), y: chosen.map((p) => p.rms_dte_um),
      marker: { symbol: style.symbol, size: 7, color: style.color },
    });
  }
  return data;
}

function convergenceNote(result) {
  return result.converged === false ? ` — not converged: ${result.reason || "no reason given"}` : "";
}

function orbitPlot(result) {
  return {
    type: "plot",
    id: "orbit-dte",
    title: `RMS DTE of the periodic orbits (stable solid, unstable dashed)${convergenceNote(result)}`,
    tall: true,
    data: [...branchTraces(result.branches), ...bifurcationTraces(result.bifurcations ?? []), ...sweepTraces(result.points ?? [])],
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis: axis("RMS DTE [µm]", { rangemode: "tozero" }) },
  };
}

function multiplierPlot(branches) {
  return {
    type: "plot",
    id: "orbit-multiplier",
    title: "Largest Floquet multiplier modulus (unstable above |μ| = 1)",
    data: branches.map((branch, index) => ({
      type: "scatter", mode: "lines+markers", name: `period ${branch.period_cycles} (branch ${index})`,
      x: branch.points.map((p) => p.mesh_frequency_Hz), y: branch.points.map((p) => p.max_multiplier_abs),
      line: { color: periodColor(branch.period_cycles), width: 1.5 }, marker: { size: 3, color: periodColor(branch.period_cycles) },
    })),
    layout: {
      xaxis: axis("mesh frequency [Hz]"),
      yaxis: axis("max |μ| [–]"),
      shapes: [{ type: "line", xref: "paper", x0: 0, x1: 1, y0: 1, y1: 1, line: { color: COLORS.linear, dash: "dot", width: 1 } }],
    },
  };
}

function branchTable(branches) {
  const rows = branches.map((branch, index) => ({
    branch: index, period: branch.period_cycles, points: branch.points.length,
    unstable: branch.points.filter((p) => !p.stable).length, converged: branch.converged ? "yes" : "no", reason: branch.reason,
  }));
  return {
    type: "table", id: "orbit-branches", title: "Traced branches",
    columns: [
      { key: "branch", label: "Branch" }, { key: "period", label: "Period [mesh cycles]" }, { key: "points", label: "Points" },
      { key: "unstable", label: "Unstable points" }, { key: "converged", label: "Reached the range end" }, { key: "reason", label: "Why it stopped" },
    ],
    rows,
  };
}

function motionTag(motion) {
  return `${formatNumber(motion.mesh_frequency_Hz)} Hz, ${motion.label}`;
}

function sectionPlot(motion, id) {
  return {
    type: "plot",
    id: `${id}-section`,
    title: `Poincaré section at ${motionTag(motion)}`,
    data: [{
      type: "scatter", mode: "markers", name: "section", x: motion.section_dte_um, y: motion.section_dte_quarter_um,
      marker: { size: 4, color: motion.label === "periodic" ? COLORS.stable : COLORS.unstable },
    }],
    layout: { showlegend: false, xaxis: axis("DTE at mesh phase 0 [µm]"), yaxis: axis("DTE a quarter mesh cycle later [µm]") },
  };
}

function linesPlot(motion, id) {
  const stems = { x: [], y: [] };
  for (const line of motion.lines) {
    stems.x.push(line.order, line.order, NaN);
    stems.y.push(0, line.amplitude_um, NaN);
  }
  return {
    type: "plot",
    id: `${id}-lines`,
    title: `DTE spectral lines at ${motionTag(motion)}`,
    data: [
      { type: "scatter", mode: "lines", name: "stems", ...stems, line: { color: COLORS.up, width: 1.5 }, hoverinfo: "skip", showlegend: false },
      {
        type: "scatter", mode: "markers", name: "DTE lines", x: motion.lines.map((l) => l.order), y: motion.lines.map((l) => l.amplitude_um),
        marker: { size: 7, color: COLORS.up }, hovertemplate: "order %{x:.4f}: %{y:.4g} µm<extra></extra>",
      },
    ],
    layout: { showlegend: false, xaxis: axis("order of the mesh frequency [–]"), yaxis: axis("DTE amplitude [µm]", { rangemode: "tozero" }) },
  };
}

function motionTable(motion, id) {
  const exponents = motion.lyapunov_exponents_per_cycle;
  const rows = [
    ["label", motion.label],
    ["period [mesh cycles]", motion.period_cycles ?? "— (no repeat)"],
    ["repeat residual [–]", motion.repeat_residual],
    ["largest Lyapunov exponent [1/cycle]", exponents[0]],
    ["Lyapunov exponents [1/cycle]", exponents.map(formatNumber).join(", ")],
    ["started from a stable orbit", motion.orbit_stable ? "yes" : "no"],
    ["orbit max |μ| [–]", motion.orbit_max_multiplier_abs],
    ["contact loss fraction [–]", motion.contact_loss_fraction],
  ].map(([quantity, value]) => ({ quantity, value }));
  return {
    type: "table", id: `${id}-summary`, title: `Motion at ${motionTag(motion)}`,
    columns: [{ key: "quantity", label: "Quantity" }, { key: "value", label: "Value" }], rows,
  };
}

/** Panels of a continuation result (``branches`` present). */
export function continuationPanels(result) {
  const out = [];
  if (result.branches.length) out.push(orbitPlot(result), multiplierPlot(result.branches), branchTable(result.branches));
  else out.push(missing("orbit-dte", "Periodic orbits", `no branch was traced${convergenceNote(result)}`));
  (result.motions ?? []).forEach((motion, index) => {
    const id = `motion-${index + 1}`;
    out.push(motionTable(motion, id), sectionPlot(motion, id), linesPlot(motion, id));
  });
  return out;
}
