// Traces shared by the nonlinear planetary panels: one per sweep (linear dashed, up solid, down
// dotted) against mesh frequency, points that did not reach a steady state drawn as crosses.

import { COLORS } from "../plot_helpers.js";

export const SWEEPS = [
  ["linear", "lines", "dash"],
  ["up", "lines+markers", "solid"],
  ["down", "lines+markers", "dot"],
];

/** Mesh names in the result's order: the N sun-planet meshes, then the N ring-planet meshes. */
export function meshNames(count) {
  const planets = count / 2;
  return Array.from({ length: count }, (_, i) => `${i < planets ? "sun" : "ring"}-planet P${(i % planets) + 1}`);
}

export const pointsOf = (result, sweep) => result.nonlinear_points.filter((p) => p.sweep === sweep);

export function sweepTrace(points, sweep, mode, dash, name, color, y) {
  return {
    type: "scatter", mode, name: `${name}, ${sweep}`, legendgroup: name,
    x: points.map((p) => p.mesh_frequency_Hz), y: points.map(y),
    line: { color, dash, width: 1.6 },
    marker: { color, size: 7, symbol: points.map((p) => (p.steady_state ? "circle" : "x-thin-open")) },
  };
}

/** Traces of ``series`` ([name, value(point)]) for every sweep, one colour per series, over the
 * points that carry ``field``. */
export function sweepSeries(result, series, field) {
  const data = [];
  for (const [sweep, mode, dash] of SWEEPS) {
    const points = pointsOf(result, sweep).filter((p) => p[field]);
    if (!points.length) continue;
    series.forEach(([name, value], i) => {
      data.push(sweepTrace(points, sweep, mode, dash, name, COLORS.series[i % COLORS.series.length], value));
    });
  }
  return data;
}
