// Motions, loads and detail frequencies of the nonlinear planetary sweep (``nonlinear_points`` and
// ``nonlinear_details`` of ``planetary-response``). Against mesh frequency, per sweep (linear
// dashed, up solid, down dotted): the RMS motions of every body (radial and axial translation,
// tilt, rotation), the alternating RMS radial force of every bearing, the alternating RMS and the
// largest force of every mesh, and the first mesh harmonics of DTE and mesh force of the first
// planet's two meshes. Per detail frequency: each mesh's DTE and force over the recorded cycles,
// the six coordinates of sun, ring and carrier (each about its window mean: the static part is
// thousands of times the vibration), and the dynamic contact pattern of every mesh
// (largest line load per cell over the window) in one grid, sun-planet meshes on top.

import { COLORS, axis } from "../plot_helpers.js";
import { meshNames, sweepSeries } from "./planetary_nonlinear_traces.js";

const MOTIONS = [
  ["rms_translation_um", "radial translation √(σx² + σy²) [µm]"],
  ["rms_axial_um", "axial translation σz [µm]"],
  ["rms_tilt_urad", "tilt √(σφ² + σθ²) [µrad]"],
  ["rms_rotation_urad", "rotation σβ [µrad]"],
];

/** A panel of ``series`` ([name, value(point)]) against mesh frequency, every sweep. */
function sweepPanel(result, id, title, yTitle, series) {
  return {
    type: "plot", id, title, data: sweepSeries(result, series, "motions"),
    layout: { xaxis: axis("mesh frequency [Hz]"), yaxis: axis(yTitle, { rangemode: "tozero" }), legend: { orientation: "h", y: -0.3, font: { size: 10 } } },
  };
}

function motionPanels(result, first) {
  const bodies = Object.keys(first.motions);
  return MOTIONS.map(([field, label]) => sweepPanel(
    result, `nonlinear-motion-${field.replace("rms_", "").split("_")[0]}`,
    `Nonlinear sweep: RMS ${label.split(" [")[0]} of every body about its mean`,
    `RMS ${label}`,
    bodies.map((body) => [body, (p) => p.motions[body][field]]),
  ));
}

function loadPanels(result, first) {
  const meshes = meshNames(first.rms_dte_um.length);
  const bearings = first.bearing_loads.map((b) => b.bearing);
  const perMesh = (field) => meshes.map((name, i) => [name, (p) => p.mesh_loads[field][i]]);
  const spectrum = (field) => [0, meshes.length / 2].flatMap((mesh) => first.spectrum.harmonics.map((h, k) => [`${meshes[mesh]}, p = ${h}`, (p) => p.spectrum[field][mesh][k]]));
  return [
    sweepPanel(result, "nonlinear-bearing-loads", "Nonlinear sweep: RMS alternating radial force of every bearing (stiffness × deflection)", "RMS radial force [N]",
      bearings.map((name, i) => [name, (p) => p.bearing_loads[i].rms_radial_force_N])),
    sweepPanel(result, "nonlinear-mesh-rms-force", "Nonlinear sweep: RMS alternating mesh force of every mesh", "RMS mesh force [N]", perMesh("rms_force_N")),
    sweepPanel(result, "nonlinear-mesh-max-force", "Nonlinear sweep: largest mesh force of every mesh (static load included)", "max mesh force [N]", perMesh("max_force_N")),
    sweepPanel(result, "nonlinear-spectrum-dte", "Nonlinear sweep: DTE amplitude at mesh harmonics p, first planet's sun-planet and ring-planet meshes", "DTE amplitude [µm]", spectrum("dte_um")),
    sweepPanel(result, "nonlinear-spectrum-force", "Nonlinear sweep: mesh-force amplitude at mesh harmonics p, first planet's sun-planet and ring-planet meshes", "mesh-force amplitude [N]", spectrum("mesh_force_N")),
  ];
}

/** ``values`` about their mean: the static part would hide the vibration. */
function aboutMean(values) {
  const mean = values.reduce((sum, v) => sum + v, 0) / values.length;
  return values.map((v) => v - mean);
}

function historyPanel(id, title, yTitle, x, series) {
  return {
    type: "plot", id, title: `${title}, about the window mean`,
    data: series.map(([name, y], i) => ({ type: "scatter", mode: "lines", name, x, y: aboutMean(y), line: { color: COLORS.series[i % COLORS.series.length], dash: "solid", width: 1.4 } })),
    layout: { xaxis: axis("mesh position [mesh cycles]"), yaxis: axis(yTitle), legend: { orientation: "h", y: -0.3, font: { size: 10 } } },
  };
}

/** [roll][face] grid → Plotly's z[face][roll]. */
const transpose = (grid) => grid[0].map((_, j) => grid.map((row) => row[j]));

function patternPanel(id, tag, detail) {
  const meshes = meshNames(detail.contact_patterns.length);
  const planets = meshes.length / 2;
  const peak = Math.max(...detail.contact_patterns.flatMap((p) => p.load_N_per_mm.flat()), 1e-12);
  const layout = { grid: { rows: 2, columns: planets, pattern: "independent" }, annotations: [] };
  const data = detail.contact_patterns.map((pattern, i) => {
    const suffix = i === 0 ? "" : String(i + 1);
    const bottom = i >= planets;
    layout[`xaxis${suffix}`] = axis(bottom || i === 0 ? "pinion roll angle [deg]" : "");
    layout[`yaxis${suffix}`] = axis(i % planets === 0 ? "face [mm]" : "");
    layout.annotations.push({ text: meshes[i], xref: `x${suffix} domain`, yref: `y${suffix} domain`, x: 0.5, y: 1.1, showarrow: false, font: { size: 10 } });
    return {
      type: "heatmap", name: meshes[i], x: pattern.roll_angle_pinion_deg, y: pattern.face_mm, z: transpose(pattern.load_N_per_mm),
      xaxis: `x${suffix}`, yaxis: `y${suffix}`, zmin: 0, zmax: peak, colorscale: "YlOrRd", reversescale: true, showscale: i === 0,
      colorbar: { title: { text: "N/mm" } },
    };
  });
  return { type: "plot", id, title: `Dynamic contact patterns (${tag}): largest line load per cell over the recorded cycles, pinion roll angle × face; top sun-planet, bottom ring-planet meshes`, tall: true, compare: false, data, layout };
}

function detailPanels(detail, index) {
  const id = `nonlinear-detail-${index}`;
  const tag = `${detail.sweep} sweep at ${detail.mesh_frequency_Hz.toFixed(1)} Hz (asked ${detail.requested_frequency_Hz} Hz)${detail.steady_state ? "" : ", not steady"}`;
  const meshes = meshNames(detail.dte_um.length);
  const x = detail.phase_cycles;
  const coordinates = (fields) => Object.entries(detail.members).flatMap(([member, h]) => fields.map((f) => [`${member} ${f.split("_")[0]}`, h[f]]));
  return [
    historyPanel(`${id}-dte`, `DTE per mesh over the recorded cycles (${tag})`, "DTE [µm]", x, meshes.map((name, i) => [name, detail.dte_um[i]])),
    historyPanel(`${id}-force`, `Mesh force per mesh (${tag})`, "mesh force [N]", x, meshes.map((name, i) => [name, detail.mesh_force_N[i]])),
    historyPanel(`${id}-translations`, `Central-member translations (${tag}), basis {E}`, "translation [µm]", x, coordinates(["x_um", "y_um", "z_um"])),
    historyPanel(`${id}-rotations`, `Central-member tilts and rotations (${tag}), basis {E}`, "rotation [µrad]", x, coordinates(["phi_urad", "theta_urad", "beta_urad"])),
    patternPanel(`${id}-patterns`, tag, detail),
  ];
}

export function dynamicsPanels(result) {
  const first = result.nonlinear_points.find((p) => p.motions);
  const out = first ? [...motionPanels(result, first), ...loadPanels(result, first)] : [];
  (result.nonlinear_details ?? []).forEach((detail, i) => out.push(...detailPanels(detail, i)));
  return out;
}
