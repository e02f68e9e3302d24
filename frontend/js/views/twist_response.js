// View of ``twist-response`` (Section 7.2.2): the result's warnings first, twist amplitude vs mesh
// frequency with stable/unstable branches, the linear solution and the backbone, and the fitted
// mesh-period mean twist stiffnesses k_pt, k_gt, k_ct vs γ.

import { COLORS, axis, linspace, missing, need, scalarTable } from "../plot_helpers.js";
import { warningsPanel } from "./warnings.js";

const STIFFNESSES = ["k_pt", "k_gt", "k_ct"];

/** The fixed points joined into continuous curves. ``branch`` only ranks the amplitudes at one
 * frequency, so where the number of coexisting solutions changes (at a fold) each point of the
 * smaller set continues the curve of nearest amplitude, and the others end or begin there. */
export function continuousCurves(curve) {
  const byFrequency = new Map();
  for (const point of curve) {
    if (!byFrequency.has(point.mesh_frequency_Hz)) byFrequency.set(point.mesh_frequency_Hz, []);
    byFrequency.get(point.mesh_frequency_Hz).push(point);
  }
  const curves = [];
  let open = [];
  for (const frequency of [...byFrequency.keys()].sort((a, b) => a - b)) {
    const points = byFrequency.get(frequency).sort((a, b) => a.twist_amplitude_deg - b.twist_amplitude_deg);
    const next = new Array(points.length).fill(null);
    if (points.length === open.length) points.forEach((_, i) => { next[i] = open[i]; });
    else {
      const [few, many] = points.length < open.length ? [points, open.map((c) => c.at(-1))] : [open.map((c) => c.at(-1)), points];
      const taken = new Set();
      few.forEach((point, i) => {
        let best = -1;
        many.forEach((other, j) => {
          if (!taken.has(j) && (best < 0 || Math.abs(other.twist_amplitude_deg - point.twist_amplitude_deg) < Math.abs(many[best].twist_amplitude_deg - point.twist_amplitude_deg))) best = j;
        });
        taken.add(best);
        if (points.length < open.length) next[i] = open[best];
        else next[best] = open[i];
      });
    }
    open = points.map((point, i) => {
      const path = next[i] ?? [];
      if (!next[i]) curves.push(path);
      path.push(point);
      return path;
    });
  }
  return curves;
}

/** The points of one stability verdict along the continuous curves, NaN between runs. */
function stabilityTrace(curves, stable) {
  const x = [];
  const y = [];
  for (const path of curves) {
    let run = false;
    for (const point of path) {
      if (point.stable === stable) {
        if (!run && x.length) {
          x.push(NaN);
          y.push(NaN);
        }
        x.push(point.mesh_frequency_Hz);
        y.push(point.twist_amplitude_deg);
        run = true;
      } else run = false;
    }
  }
  return { x, y };
}

function responsePanel(result) {
  const curve = result.curve;
  const linear = curve.filter((p) => p.branch === 0).sort((a, b) => a.mesh_frequency_Hz - b.mesh_frequency_Hz);
  const backbone = (result.backbone ?? []).filter((p) => typeof p.frequency_Hz === "number");
  const curves = continuousCurves(curve);
  const data = [
    { type: "scatter", mode: "lines", name: "stable", ...stabilityTrace(curves, true), line: { color: COLORS.stable, width: 2.5 } },
    { type: "scatter", mode: "lines", name: "unstable", ...stabilityTrace(curves, false), line: { color: COLORS.unstable, dash: "dot", width: 2 } },
    { type: "scatter", mode: "lines", name: "linear 2-DOF", x: linear.map((p) => p.mesh_frequency_Hz), y: linear.map((p) => p.linear_twist_amplitude_deg), line: { color: COLORS.linear, dash: "dash", width: 1.5 } },
    { type: "scatter", mode: "lines", name: "backbone", x: backbone.map((p) => p.frequency_Hz), y: backbone.map((p) => p.twist_amplitude_deg), line: { color: "#000000", dash: "dashdot", width: 1 } },
  ];
  if (typeof result.peak_frequency_Hz === "number") {
    data.push({ type: "scatter", mode: "markers", name: "peak", x: [result.peak_frequency_Hz], y: [result.peak_twist_amplitude_deg], marker: { symbol: "x", size: 10, color: COLORS.onset } });
  }
  const shapes = [];
  const range = result.multivalued_range_Hz;
  if (Array.isArray(range) && range.length === 2) {
    shapes.push({ type: "rect", xref: "x", yref: "paper", x0: range[0], x1: range[1], y0: 0, y1: 1, fillcolor: "rgba(214,39,40,0.07)", line: { width: 0 }, layer: "below" });
  }
  const frequencies = curve.map((p) => p.mesh_frequency_Hz);
  return {
    type: "plot",
    id: "twist-amplitude",
    title: `Twist amplitude vs mesh frequency (${result.stiffness} stiffness, ${result.excitation} excitation, ζ = ${result.damping_ratio})${shapes.length ? "; shaded: three coexisting branches" : ""}${curve.every((p) => p.stable) ? "; every solution in this range is stable" : ""}`,
    tall: true,
    data,
    layout: {
      xaxis: axis("mesh frequency [Hz]", { range: [Math.min(...frequencies), Math.max(...frequencies)] }),
      yaxis: axis("twist amplitude |γ| [deg]", { rangemode: "tozero" }),
      shapes,
    },
  };
}

/** Σ c_j γ^j (γ in rad). */
export function polynomial(coefficients, twistRad) {
  return coefficients.reduceRight((sum, c) => sum * twistRad + c, 0);
}

function stiffnessPanel(result) {
  const samples = result.samples;
  const twists = samples.map((s) => s.twist_deg);
  const fine = linspace(Math.min(...twists), Math.max(...twists), 81);
  const data = [];
  STIFFNESSES.forEach((name, i) => {
    const color = COLORS.series[i];
    data.push({ type: "scatter", mode: "markers", name: `${name} samples`, x: twists, y: samples.map((s) => s[`${name}_Nm_per_rad`]), marker: { color, size: 8, symbol: samples.map((s) => (s.converged ? "circle" : "x")) } });
    const fit = result.fits.find((f) => f.name === name);
    if (fit) data.push({ type: "scatter", mode: "lines", name: `${name} fit`, x: fine, y: fine.map((g) => polynomial(fit.coefficients_Nm_per_rad, (g * Math.PI) / 180)), line: { color } });
  });
  return {
    type: "plot",
    id: "stiffness",
    title: `Mesh-period mean twist stiffnesses vs relative twist: samples (static solutions; × not converged) and degree-${result.fits[0]?.coefficients_Nm_per_rad.length - 1} fits; vertical line: static twist γ_s`,
    data,
    layout: {
      xaxis: axis("relative twist γ = θp − θg [deg]"),
      yaxis: axis("twist stiffness [N·m/rad]"),
      shapes: typeof result.static_twist_deg === "number" ? [{ type: "line", xref: "x", yref: "paper", x0: result.static_twist_deg, x1: result.static_twist_deg, y0: 0, y1: 1, line: { color: COLORS.linear, dash: "dot", width: 1 } }] : [],
    },
  };
}

export function panels(result) {
  const absent = need(result, ["curve", "samples", "fits"]);
  const out = [];
  if (result?.warnings?.length) out.push(warningsPanel("warnings", "Warnings — read before using these curves", result.warnings));
  if (absent) return [...out, missing("twist-amplitude", "Twist response", absent)];
  out.push(responsePanel(result), stiffnessPanel(result));
  out.push(scalarTable("values", "Frequencies, peak and nonlinear coefficients", result));
  out.push({
    type: "table", id: "fits", title: "Polynomial fits k(γ) = Σ c_j γ^j (γ in rad; errors relative to max |k|)",
    columns: [{ key: "name", label: "Stiffness" }, { key: "coefficients", label: "c_0, c_1, … [N·m/rad^(j+1)]" }, { key: "rms_relative_error", label: "RMS error" }, { key: "max_relative_error", label: "max error" }],
    rows: result.fits.map((f) => ({ ...f, coefficients: f.coefficients_Nm_per_rad.map((c) => c.toExponential(4)).join(", ") })),
  });
  if (result.excitation_harmonics?.length) {
    out.push({
      type: "table", id: "excitation", title: "Excitation: fluctuating twist moments per mesh order",
      columns: ["order", "pinion_real_Nm", "pinion_imag_Nm", "gear_real_Nm", "gear_imag_Nm", "modal_force_Nm"].map((key) => ({ key, label: key.replace(/_Nm$/, " [N·m]").replace(/_/g, " ") })),
      rows: result.excitation_harmonics,
    });
  }
  return out;
}
