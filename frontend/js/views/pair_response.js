// View of ``pair-response``: RMS DTE and twist versus mesh frequency (linear vs nonlinear
// speed-up/down), total-contact-loss bands shaded; at selected frequencies time histories,
// spectrum and dynamic contact pattern; a continuation result (``branches``) its periodic orbits
// and surveyed motions (pair_continuation.js).

import { COLORS, axis, missing, need } from "../plot_helpers.js";
import { contactPatternPanels } from "./mesh.js";
import { continuationPanels } from "./pair_continuation.js";

const SWEEP_STYLE = {
  linear: { color: COLORS.linear, dash: "dash", name: "linear (Eq. 3.19)" },
  up: { color: COLORS.up, dash: "solid", name: "nonlinear, speed-up" },
  down: { color: COLORS.down, dash: "dot", name: "nonlinear, speed-down" },
};

function lossBands(points) {
  const shapes = [];
  const nonlinear = points.filter((p) => p.sweep !== "linear").sort((a, b) => a.mesh_frequency_Hz - b.mesh_frequency_Hz);
  let start = null;
  let previous = null;
  for (const p of nonlinear) {
    if (p.total_contact_loss && start === null) start = p.mesh_frequency_Hz;
    if (!p.total_contact_loss && start !== null) {
      shapes.push([start, previous.mesh_frequency_Hz]);
      start = null;
    }
    previous = p;
  }
  if (start !== null) shapes.push([start, previous.mesh_frequency_Hz]);
  return shapes.map(([x0, x1]) => ({ type: "rect", xref: "x", yref: "paper", x0, x1: x1 === x0 ? x0 + 1 : x1, y0: 0, y1: 1, fillcolor: COLORS.contactLoss, line: { width: 0 }, layer: "below" }));
}

function rmsPlot(points, id, title, key, yTitle) {
  const sweeps = [...new Set(points.map((p) => p.sweep))];
  const shapes = lossBands(points);
  return {
    type: "plot",
    id,
    title: `${title}${shapes.length ? " — shaded: total contact loss" : ""}`,
    data: sweeps.map((sweep) => {
      const chosen = points.filter((p) => p.sweep === sweep).sort((a, b) => a.mesh_frequency_Hz - b.mesh_frequency_Hz);
      const style = SWEEP_STYLE[sweep] ?? { color: "#000", dash: "solid", name: sweep };
      return { type: "scatter", mode: "lines+markers", name: style.name, x: chosen.map((p) => p.mesh_frequency_Hz), y: chosen.map((p) => p[key]), line: { color: style.color, dash: style.dash }, marker: { size: 4, color: style.color } };
    }),
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis: axis(yTitle, { rangemode: "tozero" }), shapes },
  };
}

function detailPanels(detail, points) {
  const tag = `${detail.sweep} ${detail.mesh_frequency_Hz.toFixed(0)} Hz`;
  const id = `detail-${detail.sweep}-${Math.round(detail.mesh_frequency_Hz)}`;
  const out = [];
  const history = (key, title, yTitle) => ({
    type: "plot",
    id: `${id}-${key}`,
    title: `${title} over the mesh cycle (${tag})`,
    data: [
      { type: "scatter", mode: "lines", name: "static", x: detail.static.phase, y: detail.static[key], line: { color: COLORS.linear, dash: "dash" } },
      { type: "scatter", mode: "lines", name: "dynamic", x: detail.dynamic.phase, y: detail.dynamic[key], line: { color: SWEEP_STYLE[detail.sweep]?.color ?? COLORS.nonlinear } },
    ],
    layout: { xaxis: axis("mesh phase [mesh periods]"), yaxis: axis(yTitle) },
  });
  if (detail.static && detail.dynamic) {
    out.push(history("F_N", "Mesh force", "mesh force F [N]"));
    out.push(history("k_m_N_per_m", "Mesh stiffness", "k_m [N/m]"));
    out.push(history("k_t_Nm_per_rad", "Twist stiffness", "k_t [N·m/rad]"));
  } else out.push(missing(`${id}-history`, `Time histories (${tag})`, "the detail has no static/dynamic histories"));
  const point = points.filter((p) => p.sweep === detail.sweep).sort((a, b) => Math.abs(a.mesh_frequency_Hz - detail.mesh_frequency_Hz) - Math.abs(b.mesh_frequency_Hz - detail.mesh_frequency_Hz))[0];
  if (point?.spectrum?.orders) {
    out.push({
      type: "plot",
      id: `${id}-spectrum`,
      title: `Spectrum (${tag}): DTE above, relative twist below`,
      tall: true,
      data: [
        { type: "bar", name: "DTE", x: point.spectrum.orders, y: point.spectrum.dte_um, marker: { color: COLORS.up } },
        { type: "bar", name: "twist", x: point.spectrum.orders, y: point.spectrum.twist_deg, xaxis: "x2", yaxis: "y2", marker: { color: COLORS.down } },
      ],
      layout: {
        grid: { rows: 2, columns: 1, pattern: "independent", roworder: "top to bottom" },
        showlegend: false,
        xaxis: axis("order of the mesh frequency [–]", { dtick: 1, matches: "x2" }),
        yaxis: axis("DTE amplitude [µm]", { rangemode: "tozero" }),
        xaxis2: axis("order of the mesh frequency [–]", { dtick: 1 }),
        yaxis2: axis("twist amplitude [deg]", { rangemode: "tozero" }),
      },
    });
  } else out.push(missing(`${id}-spectrum`, `Spectrum (${tag})`, "no spectrum at this frequency"));
  out.push(...contactPatternPanels(detail.contact_pattern, `${id}-`).map((panel) => ({ ...panel, title: `Dynamic ${panel.title.toLowerCase()} (${tag})` })));
  return out;
}

export function panels(result) {
  const absent = need(result, ["points"]);
  if (absent) return [missing("rms-dte", "Frequency response", absent)];
  if (Array.isArray(result.branches)) return continuationPanels(result);
  const points = result.points;
  const out = [
    rmsPlot(points, "rms-dte", "RMS dynamic transmission error", "rms_dte_um", "RMS DTE [µm]"),
    rmsPlot(points, "rms-twist", "RMS relative twist", "rms_twist_deg", "RMS twist [deg]"),
  ];
  if (Array.isArray(result.details) && result.details.length) for (const detail of result.details) out.push(...detailPanels(detail, points));
  else out.push(missing("details", "Time histories", "no detail frequencies in this result (option detail_frequencies_Hz)"));
  return out;
}
