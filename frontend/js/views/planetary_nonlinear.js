// Panels of the nonlinear planetary sweep (``nonlinear_points`` of ``planetary-response``): per
// mesh the RMS dynamic transmission error and the contact-loss fraction against mesh frequency
// (linear points dashed, up sweep solid, down sweep dotted; points that did not reach a steady
// state drawn as crosses), the participation of each linear mode type and the largest ratio of a
// cancelled to a surviving net load (log scale: the Chapter 6 rules hold at round-off). Per
// harmonic p of the mesh frequency (``harmonics`` of each point): the share of each linear mode
// type at that harmonic, the amplitude leaking into the types the rules exclude, and the net
// loads on sun, ring and carrier (those the rules cancel marked in the legend). Then the motions,
// loads and detail frequencies (planetary_nonlinear_dynamics.js).

import { COLORS, axis } from "../plot_helpers.js";
import { dynamicsPanels } from "./planetary_nonlinear_dynamics.js";
import { SWEEPS, meshNames, pointsOf, sweepSeries, sweepTrace } from "./planetary_nonlinear_traces.js";

function perMeshPanel(result, id, title, yaxis, field) {
  const names = meshNames(result.nonlinear_points[0][field].length);
  const data = [];
  for (const [sweep, mode, dash] of SWEEPS) {
    const points = pointsOf(result, sweep);
    if (!points.length) continue;
    names.forEach((name, i) => {
      data.push(sweepTrace(points, sweep, mode, dash, name, COLORS.series[i % COLORS.series.length], (p) => p[field][i]));
    });
  }
  return {
    type: "plot", id, title, data,
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis, legend: { orientation: "h", y: -0.3, font: { size: 10 } } },
  };
}

function participationPanel(result) {
  const types = [...new Set(result.nonlinear_points.flatMap((p) => Object.keys(p.mode_type_participation)))];
  const data = [];
  for (const [sweep, mode, dash] of SWEEPS) {
    const points = pointsOf(result, sweep);
    if (!points.length) continue;
    types.forEach((type, i) => {
      data.push(sweepTrace(points, sweep, mode, dash, type, COLORS.series[i], (p) => p.mode_type_participation[type] ?? 0));
    });
  }
  return {
    type: "plot", id: "nonlinear-participation",
    title: "Nonlinear sweep: share Σ|η_r|² of each linear mode type in the response (one colour per type; linear dashed, up solid, down dotted)",
    data,
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis: axis("participation share [–]", { type: "log", exponentformat: "power" }) },
  };
}

function cancellationPanel(result) {
  const data = SWEEPS.filter(([sweep]) => sweep !== "linear")
    .map(([sweep, mode, dash]) => [sweep, mode, dash, pointsOf(result, sweep).filter((p) => p.max_cancellation_ratio !== null)])
    .filter(([, , , points]) => points.length)
    .map(([sweep, mode, dash, points]) => sweepTrace(points, sweep, mode, dash, "largest cancelled / surviving", COLORS[sweep], (p) => p.max_cancellation_ratio));
  return {
    type: "plot", id: "nonlinear-cancellation",
    title: "Nonlinear sweep: largest net load the Chapter 6 rules cancel over the largest surviving one, harmonics 1 … 4 (the linear model cancels to round-off)",
    data,
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis: axis("max cancellation ratio [–]", { type: "log", exponentformat: "power" }) },
  };
}

const LOAD_GROUPS = [
  ["radial_force_N", "radial force"],
  ["tilting_moment_Nm", "tilting moment"],
  ["axial_thrust_N", "axial thrust"],
  ["torque_Nm", "torque"],
];
const MEMBERS = ["sun", "ring", "carrier"];

const seriesTraces = (result, series) => sweepSeries(result, series, "harmonics");

const logAxis = (title) => axis(title, { type: "log", exponentformat: "power" });

function harmonicSharePanel(result, row, basis) {
  const first = result.nonlinear_points[0].harmonics[row];
  const series = Object.keys(first.mode_type_share).map((type) => [type, (p) => p.harmonics[row].mode_type_share[type]]);
  return {
    type: "plot", id: `nonlinear-harmonic-shares-p${first.harmonic}`,
    title: `Nonlinear sweep, harmonic ${first.harmonic} (${first.category}: the rules excite ${first.excitable_mode_types.join(", ")}): share of each mode type (${basis})`,
    data: seriesTraces(result, series),
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis: logAxis("participation share [–]") },
  };
}

function leakPanel(result) {
  const series = result.nonlinear_points[0].harmonics.map((h, row) => [`p = ${h.harmonic}`, (p) => p.harmonics[row].leak_amplitude_ratio]);
  return {
    type: "plot", id: "nonlinear-leak",
    title: "Nonlinear sweep: amplitude in the mode types the Chapter 6 rules exclude over that in the excited ones, per harmonic (√ of the share ratio)",
    data: seriesTraces(result, series),
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis: logAxis("leaked / excited amplitude [–]") },
  };
}

function netLoadPanel(result, row) {
  const first = result.nonlinear_points[0].harmonics[row];
  const series = MEMBERS.flatMap((member) => LOAD_GROUPS.map(([field, label]) => [
    `${member} ${label}${first.cancelled[member].includes(field) ? " (cancelled)" : ""}`,
    (p) => p.harmonics[row].net_loads[member][field],
  ]));
  return {
    type: "plot", id: `nonlinear-net-loads-p${first.harmonic}`,
    title: `Nonlinear sweep, harmonic ${first.harmonic} (${first.category}): net loads of the planets on sun, ring and carrier; “cancelled”: Table 6.1/6.2 cancels it`,
    data: seriesTraces(result, series),
    layout: {
      xaxis: axis("mesh frequency [Hz]"), yaxis: logAxis("net load [N, N·m]"),
      legend: { orientation: "h", y: -0.3, font: { size: 10 } },
    },
  };
}

function harmonicPanels(result) {
  const harmonics = result.nonlinear_points[0].harmonics;
  if (!harmonics) return [];
  const basis = result.nonlinear_points[0].mode_basis === "own" ? "the set's own modes" : "modes of the tuned, equally spaced counterpart";
  return [
    ...harmonics.map((_, row) => harmonicSharePanel(result, row, basis)),
    leakPanel(result),
    ...harmonics.map((_, row) => netLoadPanel(result, row)),
  ];
}

export function nonlinearPanels(result) {
  const points = result.nonlinear_points;
  const unsteady = points.filter((p) => !p.steady_state).length;
  const note = `linear dashed, up sweep solid, down sweep dotted; ${unsteady} of ${points.length} points not steady (crosses)`;
  const out = [
    perMeshPanel(result, "nonlinear-dte", `Nonlinear sweep: RMS dynamic transmission error per mesh (${note})`, axis("RMS DTE [µm]"), "rms_dte_um"),
    perMeshPanel(result, "nonlinear-contact-loss", `Nonlinear sweep: fraction of the steps with zero mesh force per mesh (${note})`, axis("contact-loss fraction [–]", { rangemode: "tozero" }), "contact_loss_fraction"),
    participationPanel(result),
  ];
  const cancellation = cancellationPanel(result);
  if (cancellation.data.length) out.push(cancellation);
  return [...out, ...harmonicPanels(result), ...dynamicsPanels(result)];
}
